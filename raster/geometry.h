// raster/geometry.h — the vertex stage: object -> eye (modelview) -> clip (projection),
// clipping in clip space, perspective divide, viewport and depth range, snapping, facing and
// culling, flat shading (GL 1.5 §2.10-2.14; §2.14.7 table 2.12 for the provoking vertex).
// In: vertex arrays, indices, a GeometryState built once per draw. Out: ScreenTriangles —
// snapped, counter-clockwise in GL window coordinates, with their vertex attributes — in
// submission order. The fast path and the reference rasterize the same snapped vertices: each
// from its own statement of the stage, which agree bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "raster/fixed.h"
#include "raster/interpolate.h"
#include "raster/lighting.h"
#include "raster/lines.h"

namespace ffr {

struct VertexArrays;
struct DrawState;

// The pixels a draw may touch: the viewport intersected with the framebuffer, half-open.
struct Scissor {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

enum class Cull : std::uint8_t { None, Front, Back, Both };

// What a draw's index list holds: independent triangles (three indices each), points (one),
// independent line segments (two), or line strips (each index after the first of a strip ends
// a segment that starts at the one before; kPrimitiveRestart between two strips).
enum class Primitive : std::uint8_t { Triangles, Points, Lines, LineStrip };
inline constexpr std::uint32_t kPrimitiveRestart = 0xFFFFFFFFu;

// Lines (GL 1.5 §3.4, raster/lines.h; smooth ones raster/smooth.h), aliased: the width rounded
// to the nearest integer (halves up) and clamped to [1, kMaxLineWidth]; the stipple's counter
// restarts with each independent segment and each strip. With flat shading a segment takes the colours of its
// second vertex, or of its first with first_vertex_provokes (GL_EXT_provoking_vertex).
struct LineState {
  float width = 1.0f;
  LineStipple stipple{};
  bool smooth = false;  // GL_LINE_SMOOTH: antialiased (raster/smooth.h), of the unrounded width
  bool first_vertex_provokes = false;
  friend bool operator==(const LineState&, const LineState&) = default;
};

// Points (GL 1.5 §3.3 with GL 1.4's point parameters; smooth ones raster/smooth.h), aliased:
// the derived size is size · sqrt(1 / (a + b·d + c·d²)) (d the vertex's distance from the eye,
// (a, b, c) the distance attenuation; skipped when it is (1, 0, 0)), clamped to [min_size, max_size] and to
// [1, kMaxPointSize]; the width w is that rounded to the nearest integer (halves up). With the
// window position snapped to the sub-pixel grid like a triangle's vertices, odd w covers the
// pixels x_f in ⌊x_w⌋ ± (w − 1)/2, even w the w pixels centred on ⌊x_w + 1/2⌋; y alike.
// Without multisample buffers the fade threshold has no effect (GL 1.5 §3.3.1).
inline constexpr double kMaxPointSize = 256.0;
struct PointState {
  float size = 1.0f;
  float min_size = 0.0f, max_size = 256.0f;
  std::array<float, 3> attenuation{1.0f, 0.0f, 0.0f};
  float fade_threshold = 1.0f;
  bool smooth = false;  // GL_POINT_SMOOTH: antialiased discs of the unrounded size (raster/smooth.h)
  friend bool operator==(const PointState&, const PointState&) = default;
};

// glPolygonMode (GL 1.5 §3.5.4): a polygon facing front (back) is filled, or its boundary edges
// are drawn as lines, or the vertices that start a boundary edge as points, with the line and
// point state. The mode is applied after clipping and culling; edges that clipping makes along a
// clip plane are not boundary edges.
enum class PolygonMode : std::uint8_t { Fill, Line, Point };

// A user clip plane (GL 1.5 §2.12): inside where plane·(x_e, y_e, z_e, w_e) >= 0, the plane
// already in eye coordinates (eye_clip_plane() of the modelview at the glClipPlane call).
inline constexpr int kMaxClipPlanes = 6;
struct ClipPlaneState {
  bool enabled = false;
  glm::dvec4 plane{0.0};
  friend bool operator==(const ClipPlaneState&, const ClipPlaneState&) = default;
};

struct GeometryState {
  glm::dmat4 modelview{1.0}, projection{1.0};
  // Viewport transform x_w = ox + sx·x_ndc, y_w = oy + sy·y_ndc, z_w = oz + sz·z_ndc.
  double ox = 0, oy = 0, sx = 1, sy = 1, oz = 0.5, sz = 0.5;
  // Clip planes, inside where dot(plane, clip position) >= 0: near, far, then the four guard
  // band planes (window x, y within ±kGuardBand; raster/fixed.h).
  std::array<glm::dvec4, 6> planes{};
  bool flat = false;
  bool front_ccw = true;
  Cull cull = Cull::None;
  bool fog_from_coord = false;  // fog coordinate from FOG_COORD, else |z_eye|
  AttributeLayout layout{};
  // Current values (GL's current colour etc.) for empty arrays.
  glm::dvec4 color{1.0}, secondary{0, 0, 0, 1};
  std::array<glm::dvec4, kMaxTextureUnits> texcoord{};
  double fog_coord = 0.0;
  bool modelview_identity = true, projection_identity = true;  // the float matrices equal the identity
  std::array<glm::dmat4, kMaxTextureUnits> texture_matrix{};
  std::array<bool, kMaxTextureUnits> texture_identity{true, true, true, true, true, true, true, true};
  // Lighting (raster/lighting.h): lit colours replace the primary (and secondary) colour of
  // every vertex. With two-sided lighting the back colours ride along as attributes at
  // back_primary (and back_secondary) past layout.count through clipping, and replace the
  // front ones of a polygon that faces back.
  bool lit = false;
  bool needs_normal = false;  // lighting, or a unit's texgen reads the eye normal
  LightingPlan lighting;      // also the normal transform of texgen
  std::array<TexGenState, kMaxTextureUnits> texgen{};
  std::array<bool, kMaxTextureUnits> texgen_on{};
  glm::dvec3 normal{0, 0, 1};  // the current normal, for an empty normal array
  int back_primary = -1, back_secondary = -1;
  int clip_count = 4;  // attributes carried through clipping: layout.count, the back colours, the eye position
  DepthOffset depth_offset{};  // polygon offset, applied by the set-up
  Primitive primitive = Primitive::Triangles;
  bool polygon_smooth = false;  // filled triangles become LineKind::SmoothPolygon (raster/smooth.h)
  PointState point{};
  LineState line{};
  // Polygon modes (front, back) and GL_POLYGON_OFFSET_LINE / _POINT's offsets of their lines and
  // points (the polygon's factor·m + units, added to their vertices' depths).
  std::array<PolygonMode, 2> polygon_mode{PolygonMode::Fill, PolygonMode::Fill};
  DepthOffset offset_line{}, offset_point{};
  const std::uint8_t* edge_masks = nullptr;  // VertexArrays::edge_masks, or nullptr: every edge a boundary
  // The enabled user clip planes (eye coordinates), and where the eye position rides along
  // through clipping as four attributes when there is one (their distances are taken from it).
  int user_planes = 0;
  std::array<glm::dvec4, kMaxClipPlanes> user_plane{};
  int eye_slot = -1;
};

// The current raster position (GL 1.5 §2.13) of an object-space point under the state's
// matrices, viewport and depth range, by the vertex stage's own arithmetic: valid when its clip
// coordinates lie in the view volume (−w ≤ x, y, z ≤ w, w > 0); window x, y, z as the viewport
// transform gives them and w the clip w; distance the eye-space distance to the eye; each unit's
// texture coordinate its current one (or generated, texgen) times its texture matrix (in double,
// rounded to float); with lighting enabled, the lit front colours of the current colour and
// normal (lit = true; otherwise the caller's current colours apply).
struct RasterPosition {
  bool valid = false;
  glm::dvec4 window{0, 0, 0, 1};
  double distance = 0;
  std::array<glm::vec4, kMaxTextureUnits> texcoord{};
  bool lit = false;
  glm::vec4 color{1.0f}, secondary{0.0f};
};
RasterPosition raster_position(const DrawState& state, int fb_width, int fb_height, const glm::vec4& object);

// Builds the viewport transform and the clip planes. vx, vy, vw, vh: the viewport (vw, vh > 0).
void set_viewport(GeometryState& g, int vx, int vy, int vw, int vh, double near, double far);

// One triangle after the vertex stage.
struct ScreenTriangle {
  std::array<Fx24_8, 3> x{}, y{};     // snapped window coordinates; (v1 - v0) × (v2 - v0) > 0
  std::array<double, 3> z{};          // depth in 32-bit units, integers in [0, 2^32 - 1]
  std::array<double, 3> inv_w{};      // (1/w_clip) / max over the three, in [2^-960, 1]
  std::uint32_t source = 0;           // index of the triangle in the draw (first index / 3)
  std::uint32_t attr = 0;             // offset of 3 · layout.count doubles (vertex-major) in the pool
  // A line segment's pixels (kind != None): the segment runs from vertex 0 to vertex 1, and the
  // triangle, whose vertex 2 is vertex 0 moved off the segment with vertex 0's values, carries
  // its attributes: its planes give every pixel GL's interpolation along the segment.
  LineCoverage line{};
  // Part of a filled polygon: GL_POLYGON_OFFSET_FILL applies (not to the lines and points of
  // polygon modes, whose offsets the vertex stage has added to their depths).
  bool filled = true;
  ScreenTriangle() = default;
  // Every member, so that emplace_back() builds the triangle in the vector: a copy of one built
  // beside it was a rep movs per triangle.
  ScreenTriangle(const std::array<Fx24_8, 3>& x_, const std::array<Fx24_8, 3>& y_, const std::array<double, 3>& z_,
                 const std::array<double, 3>& inv_w_, std::uint32_t source_, std::uint32_t attr_)
      : x(x_), y(y_), z(z_), inv_w(inv_w_), source(source_), attr(attr_) {}
};

// std::allocator, except that value-initialisation (resize()) leaves the element
// default-initialised: the fast vertex stage grows the attribute pool by a triangle and writes
// every new element itself (geometry.cpp).
template <class T>
struct UninitAllocator : std::allocator<T> {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = UninitAllocator<U>;
  };
  UninitAllocator() = default;
  template <class U>
  UninitAllocator(const UninitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};

struct GeometryChunk {
  std::vector<ScreenTriangle> tris;
  std::vector<double, UninitAllocator<double>> attrs;
};

// Runs the vertex stage on triangles [first, last) of the index list (triangle i uses indices
// 3i..3i+2), appending to out; for Primitive::Points on points [first, last) (point i is index
// i), each kept point becoming the two triangles of its square; for lines on segments [first,
// last) (independent segment i: indices 2i, 2i+1; strip segment i: indices i, i+1, skipped
// when either is kPrimitiveRestart), each kept segment becoming one line triangle per dash of
// its stipple (ScreenTriangle::line). Both statements run the one point and line stages,
// process_points() and process_lines(); a stippled strip's counter starts from 0 at `first`,
// which the caller makes a strip's start (plan.h per_chunk). Indices must be in range (checked by the caller).
// Triangles with a non-finite clip coordinate are dropped; clipped polygons are fan
// triangulated from their first vertex; zero-area and culled triangles produce nothing.
// process_triangles_reference() is the plain statement of it (draw_reference() runs it):
// every matrix product, every attribute slot tested, six plane distances per vertex.
// process_triangles() (draw()) gives the same bits, triangle for triangle: it skips an identity
// matrix where the product is exactly its input, fetches only the layout's units and tests the
// planes without their zero coefficients (raster_geometry_test compares the two).
void process_triangles_reference(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices,
                                 std::size_t first, std::size_t last, GeometryChunk& out);
void process_triangles(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices, std::size_t first,
                       std::size_t last, GeometryChunk& out);

// Feedback (GL 1.5 §5.3): what the vertex stage passes to rasterization, in GL's terms. Each
// record is a token and the vertices after it (records[i].count of them, following those of
// the records before): a point, a line segment (LineReset where the stipple counter restarts), a
// polygon. A vertex carries its window x, y, z as the viewport and depth range make them (before
// the snap to the sub-pixel grid; z in [0, 1]) and its clip w; the primary colour rasterization
// would interpolate (lit, clamped, of the face, flat shading's); and unit 0's (s, t, r, q) after
// texgen and the texture matrix (GL reports that unit only). Primitives are clipped to the view
// volume and the user planes, culled and given their polygon modes as draw() does them (a
// polygon without area is reported as a front face, unless culling is on).
enum class FeedbackToken : std::uint8_t { Point, Line, LineReset, Polygon };
struct FeedbackVertex {
  glm::dvec4 window{0, 0, 0, 1};
  glm::dvec4 color{1.0};
  glm::dvec4 texcoord{0, 0, 0, 1};
};
struct FeedbackRecord {
  FeedbackToken token = FeedbackToken::Point;
  std::uint32_t count = 0;
};
struct FeedbackRecords {
  std::vector<FeedbackRecord> records;
  std::vector<FeedbackVertex> vertices;
};
// The vertex stage for feedback. `g` must clip to the view volume (planes 2..5 the planes
// −w <= x, y <= w, not the guard band) and carry unit 0's coordinates in its layout (prepare()
// with PrepareFor::Feedback and raster/feedback.cpp arrange both).
void process_feedback(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices, FeedbackRecords& out);

}  // namespace ffr
