// gl/context.h — one GL context: the state GL 1.5 chapter 6 lists for the fragment pipeline and
// everything that feeds it, as value types, and the few operations every entry point shares
// (error recording, the current draw state, executing draws). gl/ adds no arithmetic of its own:
// a draw becomes a raster::DrawState and a call of ffr::draw(); matrices are glm's double
// products in GL's order (gl/README.md, "Matrices").
// In: GL calls (gl/api_*.cpp), OSMesa calls (gl/osmesa.cpp). Out: draws into a Framebuffer that
// mirrors the caller's colour buffer (copied in and out at GL's synchronisation points).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>

#include "gl/entry_points.h"
#include "raster/accum.h"
#include "raster/draw.h"
#include "raster/evaluators.h"
#include "raster/frame.h"
#include "raster/pixels.h"

namespace ffr::gl {

inline constexpr int kUnits = kMaxTextureUnits;  // GL_MAX_TEXTURE_UNITS
inline constexpr int kModelviewStackDepth = 32;  // GL_MAX_MODELVIEW_STACK_DEPTH (GL: at least 32)
inline constexpr int kProjectionStackDepth = 4;  // GL_MAX_PROJECTION_STACK_DEPTH (at least 2)
inline constexpr int kTextureStackDepth = 4;     // GL_MAX_TEXTURE_STACK_DEPTH (at least 2)
inline constexpr int kAttribStackDepth = 16;     // GL_MAX_ATTRIB_STACK_DEPTH (at least 16)
inline constexpr int kMaxTextureLevels = 15;     // levels 0..14: 16384 = 2^14 (kMaxTextureSize)
inline constexpr int kMax3DTextureLevels = 12;   // levels 0..11: 2048 = 2^11 (kMax3DTextureSize)

// One mipmap level of one face as the application specified it.
// A depth level (a DEPTH_COMPONENT internal format) holds image.depth_texels, 32 bits per texel
// whatever size was asked for, and format Luminance as a placeholder.
struct Level {
  TexImage image;
  BaseFormat format = BaseFormat::Rgba;
  GLint internal_format = GL_RGBA;  // as given (GL_TEXTURE_INTERNAL_FORMAT)
  bool depth = false;
};

struct TextureObject {
  GLenum target = 0;  // GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D or GL_TEXTURE_CUBE_MAP once bound
  std::array<std::array<std::optional<Level>, kMaxTextureLevels>, 6> faces{};
  SamplerState sampler{};  // the object's parameters; lod_bias is TEXTURE_LOD_BIAS of the object
  std::array<float, 4> border_color{0, 0, 0, 0};
  bool generate_mipmap = false;
  float priority = 1.0f;
  // The raster texture built from the levels, shared with draws that use it; rebuilt after a
  // change (a recorded draw keeps the one it was recorded with).
  std::shared_ptr<const Texture> built;
  bool built_valid = false;
};

struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;  // an offset when buffer != 0
  GLuint buffer = 0;              // GL_ARRAY_BUFFER_BINDING when the pointer was set
};

struct BufferObject {
  std::vector<std::uint8_t> data;
  GLenum usage = GL_STATIC_DRAW;
  GLenum access = GL_READ_WRITE;
  bool mapped = false;
};

// The texture-unit state of GL 1.5 table 6.19-6.21 beside raster's TexEnv.
struct UnitState {
  bool enable_1d = false, enable_2d = false, enable_3d = false, enable_cube = false;
  GLuint binding_1d = 0, binding_2d = 0, binding_3d = 0, binding_cube = 0;
  TexEnv env{};
  std::array<float, 4> env_color{0, 0, 0, 0};
  float lod_bias = 0.0f;  // TEXTURE_FILTER_CONTROL's TEXTURE_LOD_BIAS
  std::vector<glm::dmat4> matrix{glm::dmat4(1.0)};
  glm::vec4 current_texcoord{0, 0, 0, 1};
  // Texture coordinate generation (table 6.17): per coordinate s, t, r, q the enable, the mode
  // and the planes (the eye plane in eye coordinates).
  std::array<bool, 4> texgen_enable{};
  std::array<GLenum, 4> texgen_mode{GL_EYE_LINEAR, GL_EYE_LINEAR, GL_EYE_LINEAR, GL_EYE_LINEAR};
  TexGenState texgen_planes{};
  // Whether some coordinate is generated.
  bool texgen_any() const { return texgen_enable[0] || texgen_enable[1] || texgen_enable[2] || texgen_enable[3]; }
};

// The texture targets a unit binds, and its binding of one.
inline constexpr GLenum kTextureTargets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
inline GLuint unit_binding(const UnitState& u, GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: return u.binding_1d;
    case GL_TEXTURE_3D: return u.binding_3d;
    case GL_TEXTURE_CUBE_MAP: return u.binding_cube;
    default: return u.binding_2d;
  }
}

// Everything glPushAttrib can save that this layer implements, as one value.
struct ServerState {
  // enables
  bool alpha_test = false, blend = false, cull = false, depth_test = false, fog = false, scissor_test = false;
  bool color_sum = false, dither = true, normalize = false, rescale_normal = false, lighting = false;
  bool color_logic_op = false, stencil_test = false, multisample = true, polygon_offset_fill = false;
  GLenum logic_op = GL_COPY;  // glLogicOp (GL_COLOR_BUFFER_BIT)
  bool polygon_offset_line = false, polygon_offset_point = false;
  GLenum polygon_mode[2] = {GL_FILL, GL_FILL};  // front, back (GL_POLYGON_BIT)
  bool polygon_stipple = false;                  // GL_POLYGON_STIPPLE
  bool polygon_smooth = false;                   // GL_POLYGON_SMOOTH (GL_POLYGON_BIT, GL_ENABLE_BIT)
  bool index_logic_op = false;  // GL_INDEX_LOGIC_OP: state of every context, no effect in RGBA mode
  std::array<std::uint32_t, 32> stipple = [] {   // GL_POLYGON_STIPPLE_BIT: bit x of row y; all ones at first
    std::array<std::uint32_t, 32> r{};
    r.fill(0xFFFFFFFFu);
    return r;
  }();
  bool outlines() const { return polygon_mode[0] != GL_FILL || polygon_mode[1] != GL_FILL; }
  float polygon_offset_factor = 0.0f, polygon_offset_units = 0.0f;
  // points (GL_POINT_BIT): raster's PointState, its `smooth` the GL_POINT_SMOOTH enable
  PointState point{};
  // lines (GL_LINE_BIT): raster's LineState, its stipple's `enabled` GL_LINE_STIPPLE and its
  // `smooth` GL_LINE_SMOOTH (first_vertex_provokes is set per draw from provoking_first)
  LineState line{};
  // fragment
  GLenum alpha_func = GL_ALWAYS;
  float alpha_ref = 0.0f;
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO, blend_src_alpha = GL_ONE, blend_dst_alpha = GL_ZERO;
  GLenum blend_eq_rgb = GL_FUNC_ADD, blend_eq_alpha = GL_FUNC_ADD;
  std::array<float, 4> blend_color{0, 0, 0, 0};
  GLenum depth_func = GL_LESS;
  bool depth_mask = true;
  double depth_near = 0.0, depth_far = 1.0;
  std::array<bool, 4> color_mask{true, true, true, true};
  GLenum fog_mode = GL_EXP, fog_coord_src = GL_FRAGMENT_DEPTH;
  float fog_density = 1.0f, fog_start = 0.0f, fog_end = 1.0f, fog_index = 0.0f;
  std::array<float, 4> fog_color{0, 0, 0, 0};
  // clears
  std::array<float, 4> clear_color{0, 0, 0, 0};
  double clear_depth = 1.0;
  GLint clear_stencil = 0;
  std::array<float, 4> clear_accum{0, 0, 0, 0};  // glClearAccum, clamped to [-1, 1] (GL_ACCUM_BUFFER_BIT)
  float clear_index = 0.0f;
  GLuint index_mask = ~0u;
  GLuint stencil_writemask = ~0u;
  // glStencilFunc, glStencilOp (GL_STENCIL_BUFFER_BIT)
  GLenum stencil_func = GL_ALWAYS, stencil_fail = GL_KEEP, stencil_zfail = GL_KEEP, stencil_zpass = GL_KEEP;
  GLint stencil_ref = 0;
  GLuint stencil_value_mask = ~0u;
  // geometry
  GLint viewport[4] = {0, 0, 0, 0};
  GLint scissor[4] = {0, 0, 0, 0};
  GLenum shade_model = GL_SMOOTH, cull_face = GL_BACK, front_face = GL_CCW;
  bool provoking_first = false;  // GL_EXT_provoking_vertex: FIRST_VERTEX_CONVENTION
  GLenum draw_buffer = GL_FRONT, read_buffer = GL_FRONT;
  // hints
  GLenum hint_perspective = GL_DONT_CARE, hint_point = GL_DONT_CARE, hint_line = GL_DONT_CARE,
         hint_polygon = GL_DONT_CARE, hint_fog = GL_DONT_CARE, hint_mipmap = GL_DONT_CARE,
         hint_compression = GL_DONT_CARE;
  float sample_coverage = 1.0f;
  bool sample_coverage_invert = false;
  bool sample_alpha_to_coverage = false, sample_alpha_to_one = false, sample_coverage_enable = false;
  // texture units
  GLint active_unit = 0;
  std::array<UnitState, kUnits> units{};
  // lighting (GL_LIGHTING_BIT): lights in eye coordinates, light model, materials, colour
  // material and its enable, each light's enable. `lighting`, `normalize` and `rescale_normal`
  // above are the enables a draw copies into it.
  LightingState light{};
  // user clip planes (GL_TRANSFORM_BIT), in eye coordinates, and their enables
  std::array<ClipPlaneState, kMaxClipPlanes> clip_planes{};
  std::array<GLint, 3> material_indexes[2] = {{0, 1, 1}, {0, 1, 1}};  // COLOR_INDEXES, front and back
  GLuint list_base = 0;  // glListBase (GL_LIST_BIT)
  std::array<float, 2> pixel_zoom{1, 1};  // glPixelZoom (GL_PIXEL_MODE_BIT)
  // glPixelTransfer (GL_PIXEL_MODE_BIT) and glPixelMap (the maps are not in any attribute group).
  pixels::PixelTransfer transfer{};
  // Evaluators (GL_EVAL_BIT; the maps themselves are the Context's): the MAP1_* and MAP2_*
  // enables in GL's order (COLOR_4, INDEX, NORMAL, TEXTURE_COORD_1..4, VERTEX_3, VERTEX_4),
  // AUTO_NORMAL, the grids.
  std::array<bool, 9> map1_on{}, map2_on{};
  bool auto_normal = false;
  int grid1_n = 1, grid2_un = 1, grid2_vn = 1;
  double grid1_u1 = 0, grid1_u2 = 1, grid2_u1 = 0, grid2_u2 = 1, grid2_v1 = 0, grid2_v2 = 1;
};

struct PixelStore {
  bool swap_bytes = false, lsb_first = false;
  GLint row_length = 0, skip_rows = 0, skip_pixels = 0, alignment = 4, image_height = 0, skip_images = 0;
};

struct ClientState {
  PixelStore pack{}, unpack{};
  ClientArray vertex{}, color{}, secondary_color{false, 3}, normal{}, fog_coord{}, index{}, edge_flag{};
  std::array<ClientArray, kUnits> texcoord{};
  GLint client_active_unit = 0;
  GLuint array_buffer = 0, element_array_buffer = 0;
};

// What GL_TEXTURE_BIT saves of a texture object besides the bindings (GL 1.5 table 6.20's
// texture group: filters, wraps, border colour, LOD range and levels, bias, priority, mipmap
// generation), for the object a unit had bound to a target at the push.
struct SavedTextureParams {
  GLenum target = 0;
  GLuint name = 0;
  SamplerState sampler{};
  std::array<float, 4> border_color{};
  bool generate_mipmap = false;
  float priority = 1.0f;
};
struct AttribFrame {
  GLbitfield mask = 0;
  ServerState state;
  std::vector<SavedTextureParams> textures;  // with GL_TEXTURE_BIT
};
struct ClientAttribFrame {
  GLbitfield mask = 0;
  ClientState state;
};

// A draw recorded for later execution: its state, its vertex data (copied at the call) and the
// textures it reads (kept alive even if the application changes or deletes them).
struct PendingDraw {
  DrawState state;
  VertexArrays vertices;
  std::vector<std::uint32_t> indices;
  std::vector<std::shared_ptr<const Texture>> textures;
  std::uint64_t call = 0;  // the GL call number of the first draw (traces)
  const char* entry = "";  // and its entry point
  std::shared_ptr<SampleCounter> samples;  // the occlusion query active at the draw, if any
};

// An occlusion query object (GL 1.5 §4.1.6A): the samples of the draws made while it was last
// active, added by raster when they execute.
struct QueryObject {
  bool used = false;  // begun at least once (glGenQueries only reserves the name)
  std::shared_ptr<SampleCounter> samples;
};

class Capture;

// The components of each evaluator map (GL's order, as ServerState::map1_on) and its initial
// single control point (GL 1.5 table 5.1 defaults: the current values' initial ones).
inline constexpr int kMapComponents[9] = {4, 1, 3, 1, 2, 3, 4, 3, 4};
template <class M>
std::array<M, 9> default_maps() {
  static constexpr double kInitial[9][4] = {{1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0},
                                            {0, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1}};
  std::array<M, 9> maps;
  for (int i = 0; i < 9; ++i) {
    maps[i].k = kMapComponents[i];
    maps[i].points.assign(kInitial[i], kInitial[i] + kMapComponents[i]);
  }
  return maps;
}

// A display list (GL 1.5 §5.4, gl/lists.h): its commands, each the call it was compiled from with
// copies of what that call read from client memory.
using ListCommand = std::function<void()>;
struct DisplayList {
  std::vector<ListCommand> commands;
};
inline constexpr int kMaxListNesting = 64;  // GL_MAX_LIST_NESTING (GL: at least 64)

// The arguments of the GL call being made, as api.h enter() keeps them while FFRASTER_GL_DEBUG
// is set (entry_points.h ffr_gl_arg: the value and whether it is a signed or unsigned integer,
// a float, a double or a pointer). gl/debug.h prints them.
struct CallArguments {
  static constexpr int kMax = 16;  // more than any GL 1.5 entry point has (glTexSubImage3D: 11)
  int count = 0;
  std::array<ffr_gl_arg, kMax> values{};

  template <class... A>
  void set(const A&... a) {
    count = 0;
    (add(a), ...);
  }
  template <class T>
  void add(const T& a) {
    if (count >= kMax) return;
    ffr_gl_arg& v = values[static_cast<std::size_t>(count++)];
    if constexpr (std::is_pointer_v<T>) {
      v.kind = 'p';
      v.v.p = static_cast<const void*>(a);
    } else if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
      v.kind = std::is_same_v<T, float> ? 'f' : 'd';
      v.v.d = a;  // a float widens exactly
    } else if constexpr (std::is_signed_v<T>) {
      v.kind = 'i';
      v.v.i = a;
    } else {
      v.kind = 'u';
      v.v.u = a;
    }
  }
};

// One glClear of colour and/or depth, as raster's Framebuffer clears take it.
struct ClearOp {
  bool color = false, depth = false, stencil = false;
  std::uint8_t clear_stencil = 0, stencil_mask = 0xFF;
  Rgba8 clear_color{};
  std::array<bool, 4> color_mask{true, true, true, true};
  double clear_depth = 1.0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the scissored rectangle, half-open
};

class Context {
 public:
  Context(GLenum format, int depth_bits, int stencil_bits, int accum_bits);
  ~Context();
  Context(Context&&) noexcept;

  // ---- OSMesa binding ------------------------------------------------------------------------
  GLenum format;  // OSMESA_RGBA, BGRA, ARGB, RGB, BGR
  int depth_bits, stencil_bits, accum_bits;
  void* buffer = nullptr;  // the caller's colour buffer
  int width = 0, height = 0;
  GLint row_length = 0;  // OSMESA_ROW_LENGTH (0 = width)
  bool y_up = true;      // OSMESA_Y_UP
  bool clamp_colors = true;  // OSMesaColorClamp
  bool ever_current = false;

  // ---- GL state -----------------------------------------------------------------------------
  ServerState s;
  ClientState c;
  GLenum matrix_mode = GL_MODELVIEW;
  std::vector<glm::dmat4> modelview{glm::dmat4(1.0)}, projection{glm::dmat4(1.0)};
  std::vector<AttribFrame> attrib_stack;
  std::vector<ClientAttribFrame> client_attrib_stack;
  std::map<GLuint, TextureObject> textures;  // name 0 of each target: the default textures
  TextureObject default_1d, default_2d, default_3d, default_cube;
  TextureObject proxy_1d, proxy_2d, proxy_3d, proxy_cube;  // PROXY_TEXTURE_*: level sizes and formats only
  std::map<GLuint, BufferObject> buffers;
  GLuint next_texture_name = 1, next_buffer_name = 1;
  // current vertex attributes
  glm::vec4 current_color{1, 1, 1, 1}, current_secondary{0, 0, 0, 1};
  glm::vec3 current_normal{0, 0, 1};
  float current_fog_coord = 0.0f, current_index = 1.0f;
  bool current_edge_flag = true;
  // The edge flag of each vertex of the primitive being assembled, kept while a polygon mode is
  // not FILL (immediate_edges inside glBegin/glEnd).
  std::vector<std::uint8_t> vertex_edges;
  bool immediate_edges = false;
  // The current raster position (GL 1.5 §2.13, table 6.5).
  struct RasterPos {
    bool valid = true;
    glm::dvec4 window{0, 0, 0, 1};
    double distance = 0;
    glm::vec4 color{1, 1, 1, 1}, secondary{0, 0, 0, 1};
    std::array<glm::vec4, kUnits> texcoord{};
    float index = 1;
  } raster_pos;
  GLenum error = GL_NO_ERROR;

  // ---- glBegin/glEnd -------------------------------------------------------------------------
  bool in_begin = false;
  GLenum begin_mode = 0;
  std::uint64_t begin_call = 0;  // the glBegin's call number (traces name a draw by it)
  VertexArrays immediate;  // the vertices since glBegin, every used attribute per vertex
  VertexArrays spare;      // an executed draw's arrays, emptied: glBegin reuses their memory
  std::vector<std::uint32_t> spare_indices;  // and its index list, for the next draw's
  std::array<bool, kUnits> immediate_units{};
  std::array<std::uint8_t, kUnits> immediate_unit_list{};  // the units set in immediate_units
  int immediate_unit_count = 0;
  bool immediate_secondary = false, immediate_fog = false, immediate_normal = false;
  // glMaterial between glBegin and glEnd: from the first such call every vertex carries the
  // materials of its glVertex (VertexArrays::materials), the earlier ones those of glBegin.
  bool immediate_materials = false;
  std::array<Material, 2> begin_materials{};

  // ---- display lists ------------------------------------------------------------------------
  // The lists by name; shared so that a list being executed lives until it ends. Names glGenLists
  // reserved that hold no list yet are runs [first, end) in reserved_lists (a run of a billion
  // names costs one entry).
  std::map<GLuint, std::shared_ptr<const DisplayList>> lists;
  std::map<std::uint64_t, std::uint64_t> reserved_lists;
  std::shared_ptr<DisplayList> list_new;  // the list glNewList began, until glEndList
  GLuint list_index = 0;                  // its name (GL_LIST_INDEX)
  GLenum list_mode = 0;                   // GL_COMPILE or GL_COMPILE_AND_EXECUTE (GL_LIST_MODE)
  bool recording = false;                 // calls are being compiled into list_new now
  int list_depth = 0;                     // glCallList nesting

  // PIXEL_MAP_I_TO_I: kept for glGetPixelMap (colour-index mode only, which ffraster has not).
  std::vector<float> index_to_index_map{0};

  // ---- evaluators: the nine maps of each dimension, GL_MAP1_COLOR_4 + i and GL_MAP2_COLOR_4 + i
  std::array<Map1, 9> map1 = default_maps<Map1>();
  std::array<Map2, 9> map2 = default_maps<Map2>();

  // ---- selection (GL 1.5 §5.2): the render mode, the buffer, the name stack, the pending hit
  GLenum render_mode = GL_RENDER;
  GLuint* select_buffer = nullptr;
  GLsizei select_size = 0;
  std::vector<GLuint> name_stack;
  bool hit = false;
  double hit_min = 1.0, hit_max = 0.0;
  GLsizei select_used = 0;  // words written
  GLint hit_records = 0;
  bool select_overflow = false;
  // Records a hit at window depths [lo, hi] (selection mode); writes the pending hit record.
  void record_hit(double lo, double hi);
  void write_hit_record();

  // ---- feedback (GL 1.5 §5.3): the buffer, what each vertex reports, the values written
  GLfloat* feedback_buffer = nullptr;
  GLsizei feedback_size = 0;
  GLenum feedback_type = GL_2D;
  bool feedback_given = false;  // glFeedbackBuffer was called (GL_FEEDBACK needs it)
  GLsizei feedback_used = 0;  // values written
  bool feedback_overflow = false;
  // Writes one value, one vertex by feedback_type (window x, y, then z, w, colour, texture
  // coordinates as the type asks), a draw's records, or a pixel token and the raster position.
  void feedback_value(GLfloat v);
  void feedback_vertex(const glm::dvec4& window, const glm::dvec4& color, const glm::dvec4& texcoord);
  void feedback_records(const FeedbackRecords& f);
  void feedback_raster_position(GLenum token);

  // ---- occlusion queries ----------------------------------------------------------------------
  std::map<GLuint, QueryObject> queries;  // every name in use, reserved or begun
  GLuint next_query_name = 1;
  GLuint active_query = 0;                       // GL_CURRENT_QUERY
  std::shared_ptr<SampleCounter> query_samples;  // the active query's counter, for the draws made now

  // ---- the framebuffer -------------------------------------------------------------------------
  Framebuffer fb;
  std::optional<AccumBuffer> accum;  // when the context asked for accumulation bits: 16 per component
  bool fb_valid = false;  // fb holds the caller's buffer (copied in since the last copy out)
  // Draws are merged while their state is equal (pending), then recorded into the frame, which
  // executes them band by band when the program reads the framebuffer (flush_pending()).
  std::optional<PendingDraw> pending;
  std::unique_ptr<Frame> frame;                                  // nullptr when nothing is recorded
  std::vector<std::shared_ptr<const Texture>> frame_textures;    // what the recorded draws read
  std::vector<std::shared_ptr<SampleCounter>> frame_samples;     // and the query counters they add to

  // ---- tools ---------------------------------------------------------------------------------
  // The first three are read or written by every call (api.h enter()): side by side, in one line.
  std::uint64_t call_count = 0;  // GL calls made (for traces)
  const char* current_entry = "";
  bool debug = false;       // FFRASTER_GL_DEBUG
  CallArguments arguments;  // the current call's, kept only while `debug` is set
  std::optional<std::array<int, 2>> trace_pixel;  // FFRASTER_TRACE_PIXEL
  std::unique_ptr<Capture> capture;               // FFRASTER_CAPTURE

  // Records `e` unless an error is already pending (GL keeps the first until glGetError).
  void set_error(GLenum e, const std::string& why);
  // The matrix stack glMatrixMode selects.
  std::vector<glm::dmat4>& matrix_stack();
  TextureObject* bound_texture(GLenum target);  // nullptr for a target that is not one
  TextureObject* texture_object(GLenum target, GLuint name);
  UnitState& active() { return s.units[static_cast<std::size_t>(s.active_unit)]; }

  // The raster state of a draw issued now, and the textures it reads.
  DrawState draw_state(std::vector<std::shared_ptr<const Texture>>& textures);
  // Records (or appends to the recorded) draw; executes the recorded one when the state differs.
  void submit(DrawState state, std::vector<std::shared_ptr<const Texture>> textures, VertexArrays v,
              std::vector<std::uint32_t> indices, std::uint64_t call, const char* entry);
  // COLOR_MATERIAL (GL 1.5 §2.14.3): the material colours it tracks take the current colour.
  void track_color_material();
  // Moves the merged draw, if any, into the frame (its vertex stage and set-up run now).
  void record_pending();
  // Executes everything recorded.
  void flush_pending();
  // Records the clear after what is recorded.
  void clear(const ClearOp& op);
  // Makes fb hold the caller's buffer (before anything reads or writes it).
  void ensure_fb();
  // Executes what is recorded and writes fb into the caller's buffer (GL's finish).
  void finish();
  // A point where the program reads the framebuffer (glFinish, glReadPixels,
  // OSMesaGetColorBuffer, destruction): the end of a captured frame.
  void end_frame();
  // Rebuilds a texture object's raster texture if its levels changed.
  const std::shared_ptr<const Texture>& built(TextureObject& t);
};

// The calling thread's current context (OSMesaMakeCurrent), or nullptr. Every GL call reads it,
// so it is a plain __thread variable with the initial-exec model: one load relative to the
// thread pointer, where a C++ thread_local of a shared library costs a __tls_get_addr call
// (Mesa's libGL does the same; a dlopen()ed library takes it from glibc's static TLS surplus).
extern __thread Context* current_context __attribute__((tls_model("initial-exec")));
inline Context* current() { return current_context; }
void make_current(Context* ctx);

}  // namespace ffr::gl
