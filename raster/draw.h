// raster/draw.h — the public C++ API of the rasterizer: a framebuffer, vertex arrays, a draw
// state (value type) and draw(). This is what scenes/, the tests and the benchmarks call.
// In: vertex arrays in object space, an index list (independent triangles), the GL state.
// Out: the framebuffer's colour and depth, updated as GL 1.5 chapters 2-4 prescribe, with the
// choices of docs/datapath.md (8-bit datapath, coverage rule §8) and raster/README.md.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "combiners/state.h"
#include "raster/framebuffer.h"
#include "raster/geometry.h"
#include "raster/lighting.h"
#include "raster/texture.h"
#include "raster/span_kernels.h"
#include "raster/stencil.h"
#include "raster/trace.h"

namespace ffr {

// Structure-of-arrays vertex data. Empty optional arrays take the current value of DrawState;
// a non-empty one must have at least positions.size() entries.
struct VertexArrays {
  std::vector<glm::vec4> positions;                           // object space (x, y, z, w)
  std::vector<glm::vec4> colors;                              // primary colour, floats in [0,1]
  std::vector<glm::vec4> secondary_colors;                    // for colour sum
  std::array<std::vector<glm::vec4>, kMaxTextureUnits> texcoords{};  // (s, t, r, q) per unit
  std::vector<glm::vec3> normals;                             // object space, for lighting
  std::vector<float> fog_coords;                              // FOG_COORD, when fog uses it
  // Per triangle, not per vertex: bit k set when the edge from the triangle's vertex k to vertex
  // k + 1 (mod 3) is a boundary edge of its polygon (GL's edge flags, for polygon modes LINE and
  // POINT). Empty: every edge is one. A non-empty one has an entry per triangle.
  std::vector<std::uint8_t> edge_masks;
  // Per vertex, when the material changes within a primitive (glMaterial between glBegin and
  // glEnd): the front and back materials lighting uses at that vertex in place of the state's.
  std::vector<std::array<Material, 2>> materials;
};

enum class ShadeModel : std::uint8_t { Smooth, Flat };
enum class FrontFace : std::uint8_t { Ccw, Cw };
enum class CullFace : std::uint8_t { Front, Back, FrontAndBack };
enum class FogMode : std::uint8_t { Linear, Exp, Exp2 };
enum class FogSource : std::uint8_t { FragmentDepth, FogCoord };

struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // width and height 0 = the whole framebuffer
  friend bool operator==(const Viewport&, const Viewport&) = default;
};

struct DepthState {
  bool test = false;
  CompareFunc func = CompareFunc::Less;
  bool mask = true;
  double range_near = 0.0, range_far = 1.0;  // glDepthRange, clamped to [0, 1]
  friend bool operator==(const DepthState&, const DepthState&) = default;
};

struct FogState {
  FogMode mode = FogMode::Exp;
  FogSource source = FogSource::FragmentDepth;
  float density = 1.0f, start = 0.0f, end = 1.0f;
  // The colour and the enable live in FragmentState (fragment.fog, fragment.fog_color).
  friend bool operator==(const FogState&, const FogState&) = default;
};

// glScissor + GL_SCISSOR_TEST (GL 1.5 §4.1.2): fragments outside the rectangle are discarded.
struct ScissorState {
  bool enabled = false;
  int x = 0, y = 0, width = 0, height = 0;  // GL window coordinates; sizes >= 0
  friend bool operator==(const ScissorState&, const ScissorState&) = default;
};

struct CullState {
  bool enabled = false;
  CullFace mode = CullFace::Back;
  FrontFace front = FrontFace::Ccw;
  friend bool operator==(const CullState&, const CullState&) = default;
};

// Everything one draw call depends on.
struct DrawState {
  glm::mat4 modelview{1.0f};
  glm::mat4 projection{1.0f};
  Viewport viewport{};
  ScissorState scissor{};
  // The texture matrix of each unit (GL 1.5 §2.10.2), applied to (s, t, r, q) in double in the
  // vertex stage; an identity matrix is skipped, so it changes no byte.
  std::array<glm::mat4, kMaxTextureUnits> texture_matrix{};
  // Texture coordinate generation per unit (GL 1.5 §2.11.4), before the texture matrix. Its
  // normals (sphere, reflection and normal maps) are transformed as lighting's are, with
  // lighting.normalize and lighting.rescale_normal.
  std::array<TexGenState, kMaxTextureUnits> texgen{};
  ShadeModel shade_model = ShadeModel::Smooth;
  CullState cull{};
  glm::vec4 current_color{1, 1, 1, 1};            // used when VertexArrays::colors is empty
  glm::vec4 current_secondary_color{0, 0, 0, 1};
  std::array<glm::vec4, kMaxTextureUnits> current_texcoord{};  // default (0,0,0,1) each
  float current_fog_coord = 0.0f;                 // used when VertexArrays::fog_coords is empty
  glm::vec3 current_normal{0, 0, 1};              // used when VertexArrays::normals is empty
  // Independent triangles, points (one index each) of point.size etc., or lines (geometry.h).
  Primitive primitive = Primitive::Triangles;
  PointState point{};
  LineState line{};  // lines: width, stipple, the provoking vertex of flat shading
  // GL_POLYGON_STIPPLE (GL 1.5 §3.5.6): a filled polygon's fragment at window (x, y) is kept
  // when bit x mod 32 of stipple[y mod 32] is set (not the lines and points of polygon modes).
  bool polygon_stipple = false;
  std::array<std::uint32_t, 32> stipple{};
  // GL_POLYGON_SMOOTH (GL 1.5 §3.5.3): filled polygons are antialiased (raster/smooth.h).
  bool polygon_smooth = false;
  // glPolygonMode per face (front, back; geometry.h PolygonMode).
  std::array<PolygonMode, 2> polygon_mode{PolygonMode::Fill, PolygonMode::Fill};
  // glPolygonOffset with GL_POLYGON_OFFSET_FILL, _LINE, _POINT (GL 1.5 §3.5.5; interpolate.h
  // DepthOffset): filled polygons, and the lines and points of polygon modes.
  bool polygon_offset_line = false, polygon_offset_point = false;
  bool polygon_offset_fill = false;
  float polygon_offset_factor = 0.0f, polygon_offset_units = 0.0f;
  // User clip planes, applied after the near and far planes, in plane order.
  std::array<ClipPlaneState, kMaxClipPlanes> clip_planes{};
  // Vertex lighting (GL 1.5 §2.14.1). While enabled, colour sum is applied exactly when the
  // light model's colour control is SEPARATE_SPECULAR_COLOR (fragment.color_sum is not read),
  // and the vertex colour reaches only colour material.
  LightingState lighting{};
  // Texture per unit (non-owning) and its sampler. A unit is enabled when
  // fragment.units[u].enabled is set and its texture is bound and complete for its sampler;
  // the unit's base format is taken from the texture (fragment.units[u].format is ignored).
  std::array<const Texture*, kMaxTextureUnits> textures{};
  std::array<SamplerState, kMaxTextureUnits> samplers{};
  FragmentState fragment{};  // texture environments, colour sum, fog colour, alpha test, blend, mask
  FogState fog{};
  DepthState depth{};
  StencilState stencil{};  // raster/stencil.h
  DrawState() {
    for (auto& t : current_texcoord) t = {0, 0, 0, 1};
    for (auto& m : texture_matrix) m = glm::mat4(1.0f);
  }
  friend bool operator==(const DrawState&, const DrawState&) = default;
};

// How more than one thread shares a draw: Bands records the set-ups and shades them band by
// band with the frame's other draws (a band's rows stay in cache across the passes of a frame);
// Owners executes the draw at once, each thread running the vertex stage itself and setting
// up and shading the triangles in its own stripes of rows (nothing crosses between the cores:
// for many small triangles that is cheaper than the set-ups' trip through memory); Auto takes
// Owners for a draw of at least 256 triangles whose first 256 average a bounding box of at
// most 1536 pixels, else Bands. One thread runs every draw at once. The bytes are the same.
enum class Schedule : std::uint8_t { Auto, Bands, Owners };

// How to run a draw; none of it changes the output bytes.
struct DrawOptions {
  // Threads for the bands of rows: 0 = OpenMP's default (OMP_NUM_THREADS or the core count),
  // 1 = serial. Ignored without OpenMP. The output is byte-identical for every value.
  int threads = 0;
  // The pixel trace (raster/trace.h): when both are set, one record per fragment that reaches
  // trace_pixel (window x, y) is appended to *trace, in submission order.
  std::optional<std::array<int, 2>> trace_pixel;
  std::vector<FragmentTrace>* trace = nullptr;
  // The instruction set of the span kernels (raster/span_kernels.h): Auto = the best this CPU
  // runs (or FFRASTER_ISA). Every one gives the same bytes; one the CPU lacks throws
  // std::invalid_argument.
  Isa isa = Isa::Auto;
  Schedule schedule = Schedule::Auto;
  // Occlusion queries: when set, the samples the draw's fragments pass (through the alpha,
  // stencil and depth tests; GL's SAMPLES_PASSED) are added to *samples_passed.
  std::uint64_t* samples_passed = nullptr;
};

// Draws independent triangles (indices taken three at a time; a trailing incomplete triangle
// is ignored) into fb. The fast scanline path, parallel over bands of rows; byte-identical
// output for any thread count. Throws std::invalid_argument when the state is not one GL
// accepts (combiners' validate(), a negative viewport size or fog density) or an index or
// array size does not fit the vertex arrays; nothing is drawn then.
void draw(Framebuffer& fb, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
          const DrawOptions& options = {});

// The slow per-pixel reference: an exact integer edge test at every pixel centre of each
// triangle's bounding box, attributes evaluated per pixel with the same declared formulas, the
// combiners' rational reference (ref::run). Produces the same bytes as draw(). Serial.
// samples_passed, when set, has the passed samples added, as DrawOptions::samples_passed.
void draw_reference(Framebuffer& fb, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
                    std::uint64_t* samples_passed = nullptr);

}  // namespace ffr
