// gl/api_vertex.cpp — vertices: current attributes (GL 1.5 §2.7), glBegin/glEnd (§2.6), client
// arrays and the draw calls (§2.8), buffer objects (§2.9), primitive assembly into independent
// triangles for raster (§2.6.1 with the provoking vertices of table 2.12 kept last).
// In: attribute calls and arrays. Out: PendingDraws (Context::submit) whose vertex data are
// copies, so later changes to client memory do not reach a recorded draw.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <new>

#include "gl/api.h"
#include "gl/debug.h"
#include "raster/convert.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

// ---- primitive assembly ----------------------------------------------------------------------
// Independent triangles over vertices 0..n-1 whose last vertex is GL's provoking vertex (raster's
// flat shading takes the last), in GL's winding: strips alternate, quads split along the
// diagonal that ends in their provoking vertex.
bool is_triangle_mode(GLenum m) {
  return m == GL_TRIANGLES || m == GL_TRIANGLE_STRIP || m == GL_TRIANGLE_FAN || m == GL_QUADS || m == GL_QUAD_STRIP || m == GL_POLYGON;
}
bool is_mode(GLenum m) { return is_triangle_mode(m) || m == GL_POINTS || m == GL_LINES || m == GL_LINE_STRIP || m == GL_LINE_LOOP; }

void assemble(GLenum mode, std::uint32_t n, bool first_vertex, std::vector<std::uint32_t>& out) {
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    out.push_back(a);
    out.push_back(b);
    out.push_back(c);
  };
  if (first_vertex && mode != GL_POLYGON) {
    // GL_EXT_provoking_vertex's FIRST_VERTEX_CONVENTION: each triangle rotated (the winding
    // kept) so that its provoking vertex is last: a triangle's, strip triangle i's vertex i, a
    // fan triangle's second, a quad's and a strip quad's first (quads follow the convention).
    out.reserve(out.size() + 3 * static_cast<std::size_t>(n));
    switch (mode) {
      case GL_TRIANGLES:
        for (std::uint32_t i = 0; i + 2 < n; i += 3) tri(i + 1, i + 2, i);
        break;
      case GL_TRIANGLE_STRIP:
        for (std::uint32_t i = 0; i + 2 < n; ++i) (i % 2 == 0) ? tri(i + 1, i + 2, i) : tri(i + 2, i + 1, i);
        break;
      case GL_TRIANGLE_FAN:
        for (std::uint32_t i = 1; i + 1 < n; ++i) tri(i + 1, 0, i);
        break;
      case GL_QUADS:
        for (std::uint32_t i = 0; i + 3 < n; i += 4) tri(i + 1, i + 2, i), tri(i + 2, i + 3, i);
        break;
      case GL_QUAD_STRIP:
        for (std::uint32_t i = 0; i + 3 < n; i += 2) tri(i + 1, i + 3, i), tri(i + 3, i + 2, i);
        break;
      default:
        break;
    }
    return;
  }
  const std::size_t m = n;
  std::size_t count = 0;  // the indices the loops below append
  switch (mode) {
    case GL_TRIANGLES: count = m / 3 * 3; break;
    case GL_QUADS: count = m / 4 * 6; break;
    case GL_QUAD_STRIP: count = m >= 4 ? (m - 2) / 2 * 6 : 0; break;
    default: count = m >= 3 ? 3 * (m - 2) : 0; break;  // strips, fans, polygons
  }
  out.reserve(out.size() + count);
  switch (mode) {
    case GL_TRIANGLES:
      for (std::uint32_t i = 0; i + 2 < n; i += 3) tri(i, i + 1, i + 2);
      break;
    case GL_TRIANGLE_STRIP:
      for (std::uint32_t i = 0; i + 2 < n; ++i) (i % 2 == 0) ? tri(i, i + 1, i + 2) : tri(i + 1, i, i + 2);
      break;
    case GL_TRIANGLE_FAN:
      for (std::uint32_t i = 1; i + 1 < n; ++i) tri(0, i, i + 1);
      break;
    case GL_QUADS:
      for (std::uint32_t i = 0; i + 3 < n; i += 4) tri(i, i + 1, i + 3), tri(i + 1, i + 2, i + 3);
      break;
    case GL_QUAD_STRIP:
      for (std::uint32_t i = 0; i + 3 < n; i += 2) tri(i, i + 1, i + 3), tri(i + 2, i, i + 3);
      break;
    case GL_POLYGON:  // provoking vertex: the first (table 2.12)
      for (std::uint32_t i = 1; i + 1 < n; ++i) tri(i, i + 1, 0);
      break;
    default:
      break;
  }
}

// The edge masks (raster's VertexArrays::edge_masks) of assemble()'s triangles, in its order,
// from the vertices' edge flags: the flags of independent triangles and quads and of polygons;
// strips' and fans' edges are all boundary (GL 1.5 §2.6.2), and the diagonals that split quads
// and polygons are none.
void assemble_edges(GLenum mode, std::uint32_t n, bool first_vertex, const std::uint8_t* f, std::vector<std::uint8_t>& out) {
  const auto bits = [](unsigned a, unsigned b, unsigned c) { return static_cast<std::uint8_t>((a ? 1 : 0) | (b ? 2 : 0) | (c ? 4 : 0)); };
  const bool first = first_vertex && mode != GL_POLYGON;
  switch (mode) {
    case GL_TRIANGLES:
      for (std::uint32_t i = 0; i + 2 < n; i += 3) out.push_back(first ? bits(f[i + 1], f[i + 2], f[i]) : bits(f[i], f[i + 1], f[i + 2]));
      break;
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN:
      for (std::uint32_t i = 0; i + 2 < n; ++i) out.push_back(7);
      break;
    case GL_QUADS:
      for (std::uint32_t i = 0; i + 3 < n; i += 4) {
        if (first) out.push_back(bits(f[i + 1], 0, f[i])), out.push_back(bits(f[i + 2], f[i + 3], 0));
        else out.push_back(bits(f[i], 0, f[i + 3])), out.push_back(bits(f[i + 1], f[i + 2], 0));
      }
      break;
    case GL_QUAD_STRIP:
      for (std::uint32_t i = 0; i + 3 < n; i += 2) {
        if (first) out.push_back(bits(1, 0, 1)), out.push_back(bits(1, 1, 0));
        else out.push_back(bits(1, 1, 0)), out.push_back(bits(1, 0, 1));
      }
      break;
    case GL_POLYGON:
      for (std::uint32_t i = 1; i + 1 < n; ++i) out.push_back(bits(f[i], i + 2 == n ? f[n - 1] : 0, i == 1 ? f[0] : 0));
      break;
    default:
      break;
  }
}

// Which attributes a draw issued now reads per vertex (the rest take their current values).
struct Layout {
  std::array<bool, kUnits> units{};
  bool secondary = false, fog = false;
  bool normal = false;  // lighting reads a normal per vertex
  bool edges = false;   // a polygon mode reads the edge flags
};
Layout layout_now(const Context& c) {
  Layout l;
  for (int u = 0; u < kUnits; ++u) {
    const UnitState& us = c.s.units[u];
    l.units[u] = us.enable_1d || us.enable_2d || us.enable_3d || us.enable_cube;
  }
  l.units[0] = l.units[0] || c.render_mode == GL_FEEDBACK;  // feedback reports unit 0's coordinates
  l.secondary = c.s.color_sum;
  l.fog = c.s.fog && c.s.fog_coord_src == GL_FOG_COORD;
  // Lighting and texgen read normals: every vertex carries one.
  l.normal = c.s.lighting;
  for (int u = 0; u < kUnits; ++u) l.normal = l.normal || (l.units[u] && c.s.units[u].texgen_any());
  l.edges = c.s.outlines();
  return l;
}

// A point or line draw at GL's defaults for what only polygons read, so that it keeps no draws
// apart.
void polygons_only(DrawState& s) {
  s.polygon_offset_fill = s.polygon_offset_line = s.polygon_offset_point = false;
  s.polygon_offset_factor = 0, s.polygon_offset_units = 0;
  s.polygon_mode = {PolygonMode::Fill, PolygonMode::Fill};
  s.polygon_stipple = false, s.stipple = {};
  s.polygon_smooth = false;
}

void draw_vertices_unguarded(Context* ctx, GLenum mode, VertexArrays v, const char* entry, std::uint64_t call) {
  const auto n = static_cast<std::uint32_t>(v.positions.size());
  if (mode == GL_POINTS) {
    if (n == 0) return;
    std::vector<std::uint32_t> indices(n);
    for (std::uint32_t i = 0; i < n; ++i) indices[i] = i;
    std::vector<std::shared_ptr<const Texture>> used;
    DrawState state = ctx->draw_state(used);
    state.primitive = Primitive::Points;
    state.point = ctx->s.point;
    state.line = {};
    polygons_only(state);
    ctx->submit(std::move(state), std::move(used), std::move(v), std::move(indices), call, entry);
    return;
  }
  if (!is_triangle_mode(mode)) {
    // Lines: independent segments in pairs; a strip in order, a loop as a strip closed by its
    // first vertex (GL 1.5 §2.6.1).
    if (n < 2) return;
    std::vector<std::uint32_t> indices;
    const std::uint32_t pairs = mode == GL_LINES ? n / 2 * 2 : n;
    indices.reserve(pairs + 1);
    for (std::uint32_t i = 0; i < pairs; ++i) indices.push_back(i);
    if (mode == GL_LINE_LOOP) indices.push_back(0);
    std::vector<std::shared_ptr<const Texture>> used;
    DrawState state = ctx->draw_state(used);
    state.primitive = mode == GL_LINES ? Primitive::Lines : Primitive::LineStrip;
    state.line = ctx->s.line;
    state.line.first_vertex_provokes = ctx->s.provoking_first;
    state.point = {};
    polygons_only(state);
    ctx->submit(std::move(state), std::move(used), std::move(v), std::move(indices), call, entry);
    return;
  }
  // The index list of an earlier executed draw, emptied: its memory is reused.
  std::vector<std::uint32_t> indices = std::move(ctx->spare_indices);
  ctx->spare_indices = {};
  indices.clear();
  assemble(mode, n, ctx->s.provoking_first, indices);
  if (indices.empty()) return;
  if (ctx->s.outlines() && ctx->vertex_edges.size() == n) {
    v.edge_masks.reserve(indices.size() / 3);
    assemble_edges(mode, n, ctx->s.provoking_first, ctx->vertex_edges.data(), v.edge_masks);
  }
  std::vector<std::shared_ptr<const Texture>> used;
  DrawState state = ctx->draw_state(used);
  ctx->submit(std::move(state), std::move(used), std::move(v), std::move(indices), call, entry);
}

// GL leaves the state undefined after GL_OUT_OF_MEMORY; ffraster records it and draws nothing.
void draw_vertices(Context* ctx, GLenum mode, VertexArrays v, const char* entry, std::uint64_t call) {
  try {
    draw_vertices_unguarded(ctx, mode, std::move(v), entry, call);
  } catch (const std::bad_alloc&) {
    ctx->set_error(GL_OUT_OF_MEMORY, "out of memory recording the draw");
  }
}

// ---- immediate mode ----------------------------------------------------------------------------

void emit_vertex_unguarded(Context* ctx, glm::vec4 p) {
  VertexArrays& v = ctx->immediate;
  v.positions.push_back(p);
  v.colors.push_back(ctx->current_color);
  if (ctx->immediate_secondary) v.secondary_colors.push_back(ctx->current_secondary);
  if (ctx->immediate_fog) v.fog_coords.push_back(ctx->current_fog_coord);
  if (ctx->immediate_normal) v.normals.push_back(ctx->current_normal);
  if (ctx->immediate_edges) ctx->vertex_edges.push_back(ctx->current_edge_flag ? 1 : 0);
  if (ctx->immediate_materials) v.materials.push_back(ctx->s.light.material);
  for (int j = 0; j < ctx->immediate_unit_count; ++j) {
    const int u = ctx->immediate_unit_list[j];
    v.texcoords[u].push_back(ctx->s.units[u].current_texcoord);
  }
}

void emit_vertex(Context* ctx, glm::vec4 p) {
  try {
    emit_vertex_unguarded(ctx, p);
  } catch (const std::bad_alloc&) {
    ctx->set_error(GL_OUT_OF_MEMORY, "out of memory storing the vertex");
  }
}

void vertex(Context* ctx, float x, float y, float z, float w) {
  if (ctx->in_begin) emit_vertex(ctx, {x, y, z, w});
  // Outside glBegin/glEnd GL leaves glVertex undefined; ffraster ignores it.
}

void color(Context* ctx, float r, float g, float b, float a) {
  ctx->current_color = {r, g, b, a};
  if (ctx->s.light.color_material) ctx->track_color_material();
}
void secondary(Context* ctx, float r, float g, float b) {
  ctx->current_secondary = {r, g, b, 1.0f};  // EXT_secondary_color: alpha is 1 (GL 1.5 §2.7)
}
void texcoord(Context* ctx, GLenum target, float s, float t, float r, float q) {
  int unit = ctx->s.active_unit;
  if (target != 0) {
    if (target < GL_TEXTURE0 || target >= GL_TEXTURE0 + kUnits)
      return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not GL_TEXTUREi for i < 8");
    unit = static_cast<int>(target - GL_TEXTURE0);
  } else {
    unit = 0;  // glTexCoord sets unit 0's (GL 1.5 §2.7)
  }
  ctx->s.units[unit].current_texcoord = {s, t, r, q};
}
void normal(Context* ctx, float x, float y, float z) {
  ctx->current_normal = {x, y, z};
}
void fog_coord(Context* ctx, float f) {
  ctx->current_fog_coord = f;
}
void index_value(Context* ctx, float i) {
  ctx->current_index = i;
}

// Integer colour components as GL table 2.9 maps them.
template <class T>
float ncolor(T v);
template <> float ncolor(GLbyte v) { return convert::color_from_signed(v, 8); }
template <> float ncolor(GLubyte v) { return convert::color_from_unsigned(v, 8); }
template <> float ncolor(GLshort v) { return convert::color_from_signed(v, 16); }
template <> float ncolor(GLushort v) { return convert::color_from_unsigned(v, 16); }
template <> float ncolor(GLint v) { return convert::color_from_signed(v, 32); }
template <> float ncolor(GLuint v) { return convert::color_from_unsigned(v, 32); }
template <> float ncolor(GLfloat v) { return v; }
template <> float ncolor(GLdouble v) { return static_cast<float>(v); }

// ---- client arrays -----------------------------------------------------------------------------

int type_size(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

double read_raw(const std::uint8_t* p, GLenum type) {
  switch (type) {
    case GL_BYTE: { GLbyte v; std::memcpy(&v, p, 1); return v; }
    case GL_UNSIGNED_BYTE: return *p;
    case GL_SHORT: { GLshort v; std::memcpy(&v, p, 2); return v; }
    case GL_UNSIGNED_SHORT: { GLushort v; std::memcpy(&v, p, 2); return v; }
    case GL_INT: { GLint v; std::memcpy(&v, p, 4); return v; }
    case GL_UNSIGNED_INT: { GLuint v; std::memcpy(&v, p, 4); return v; }
    case GL_FLOAT: { GLfloat v; std::memcpy(&v, p, 4); return v; }
    case GL_DOUBLE: { GLdouble v; std::memcpy(&v, p, 8); return v; }
    default: return 0;
  }
}

float read_color(const std::uint8_t* p, GLenum type) {
  switch (type) {
    case GL_BYTE: { GLbyte v; std::memcpy(&v, p, 1); return ncolor(v); }
    case GL_UNSIGNED_BYTE: return ncolor(GLubyte{*p});
    case GL_SHORT: { GLshort v; std::memcpy(&v, p, 2); return ncolor(v); }
    case GL_UNSIGNED_SHORT: { GLushort v; std::memcpy(&v, p, 2); return ncolor(v); }
    case GL_INT: { GLint v; std::memcpy(&v, p, 4); return ncolor(v); }
    case GL_UNSIGNED_INT: { GLuint v; std::memcpy(&v, p, 4); return ncolor(v); }
    default: return static_cast<float>(read_raw(p, type));
  }
}

// The bytes of an array, or nullptr (with an error) when its buffer range is out of bounds.
struct ArrayView {
  const std::uint8_t* base = nullptr;
  std::size_t stride = 0, elem = 0, limit = 0;  // limit: bytes available (SIZE_MAX for client memory)
  GLenum type = GL_FLOAT;
  int size = 4;
  bool ok(std::size_t i) const { return base && (limit == SIZE_MAX || (i * stride + elem <= limit && i * stride / stride == i)); }
  const std::uint8_t* at(std::size_t i) const { return base + i * stride; }
};

ArrayView view(Context* ctx, const ClientArray& a) {
  ArrayView v;
  v.type = a.type;
  v.size = a.size;
  v.elem = static_cast<std::size_t>(type_size(a.type) * a.size);
  v.stride = a.stride ? static_cast<std::size_t>(a.stride) : v.elem;
  if (a.buffer) {
    auto it = ctx->buffers.find(a.buffer);
    const auto off = reinterpret_cast<std::uintptr_t>(a.pointer);
    if (it == ctx->buffers.end() || off > it->second.data.size()) return {};
    v.base = it->second.data.data() + off;
    v.limit = it->second.data.size() - off;
  } else {
    v.base = static_cast<const std::uint8_t*>(a.pointer);
    v.limit = SIZE_MAX;
  }
  return v;
}

// Appends array element i (GL 1.5 §2.8, glArrayElement's order: attributes, then the vertex).
// False when a buffer-object array does not hold element i.
bool fetch_element(Context* ctx, std::size_t i, const Layout& l, VertexArrays& out) {
  ClientState& c = ctx->c;
  if (c.vertex.enabled) {
    const ArrayView pv = view(ctx, c.vertex);
    if (!pv.ok(i)) return false;
  }
  auto read4 = [&](const ClientArray& a, glm::vec4 def, bool colour, glm::vec4& out4) -> bool {
    if (!a.enabled) {
      out4 = def;
      return true;
    }
    const ArrayView av = view(ctx, a);
    if (!av.ok(i)) return false;
    const std::uint8_t* p = av.at(i);
    const int ts = type_size(a.type);
    glm::vec4 r = colour ? glm::vec4(0, 0, 0, 1) : glm::vec4(0, 0, 0, 1);
    for (int k = 0; k < a.size && k < 4; ++k) r[k] = colour ? read_color(p + k * ts, a.type) : static_cast<float>(read_raw(p + k * ts, a.type));
    out4 = r;
    return true;
  };
  glm::vec4 col, sec, tc;
  if (!read4(c.color, ctx->current_color, true, col)) return false;
  if (l.secondary) {
    if (!read4(c.secondary_color, ctx->current_secondary, true, sec)) return false;
    if (c.secondary_color.enabled) sec.a = 1.0f;
  }
  float fogc = ctx->current_fog_coord;
  if (l.fog && c.fog_coord.enabled) {
    const ArrayView av = view(ctx, c.fog_coord);
    if (!av.ok(i)) return false;
    fogc = static_cast<float>(read_raw(av.at(i), c.fog_coord.type));
  }
  glm::vec3 nrm = ctx->current_normal;
  if (l.normal && c.normal.enabled) {
    const ArrayView av = view(ctx, c.normal);
    if (!av.ok(i)) return false;
    const int ts = type_size(c.normal.type);
    for (int k = 0; k < 3; ++k) nrm[k] = read_color(av.at(i) + k * ts, c.normal.type);  // signed normalised (table 2.9)
  }
  std::array<glm::vec4, kUnits> tcs{};
  for (int u = 0; u < kUnits; ++u) {
    if (!l.units[u]) continue;
    if (!read4(c.texcoord[u], ctx->s.units[u].current_texcoord, false, tc)) return false;
    tcs[u] = tc;
  }
  // The array values become the current values, as glArrayElement's calls would make them.
  if (c.color.enabled) ctx->current_color = col;
  if (l.secondary && c.secondary_color.enabled) ctx->current_secondary = sec;
  if (l.fog && c.fog_coord.enabled) ctx->current_fog_coord = fogc;
  if (l.normal && c.normal.enabled) ctx->current_normal = nrm;
  if (c.color.enabled && ctx->s.light.color_material) ctx->track_color_material();
  if (c.edge_flag.enabled) {
    const ArrayView ev = view(ctx, c.edge_flag);
    if (!ev.ok(i)) return false;
    ctx->current_edge_flag = *ev.at(i) != 0;
  }
  for (int u = 0; u < kUnits; ++u)
    if (l.units[u] && c.texcoord[u].enabled) ctx->s.units[u].current_texcoord = tcs[u];
  if (!c.vertex.enabled) return true;
  if (l.edges) ctx->vertex_edges.push_back(ctx->current_edge_flag ? 1 : 0);
  glm::vec4 pos;
  read4(c.vertex, {0, 0, 0, 1}, false, pos);
  out.positions.push_back(pos);
  out.colors.push_back(col);
  if (l.secondary) out.secondary_colors.push_back(sec);
  if (l.fog) out.fog_coords.push_back(fogc);
  if (l.normal) out.normals.push_back(nrm);
  for (int u = 0; u < kUnits; ++u)
    if (l.units[u]) out.texcoords[u].push_back(tcs[u]);
  return true;
}

bool index_type_ok(GLenum t) { return t == GL_UNSIGNED_BYTE || t == GL_UNSIGNED_SHORT || t == GL_UNSIGNED_INT; }

// Reads `count` indices of `type` from `indices` (an offset into the element array buffer when
// one is bound). False when the buffer does not hold them.
bool read_indices(Context* ctx, GLsizei count, GLenum type, const void* indices, std::vector<std::uint32_t>& out) {
  const std::size_t ts = static_cast<std::size_t>(type_size(type));
  const std::uint8_t* base = static_cast<const std::uint8_t*>(indices);
  if (ctx->c.element_array_buffer) {
    auto it = ctx->buffers.find(ctx->c.element_array_buffer);
    const auto off = reinterpret_cast<std::uintptr_t>(indices);
    if (it == ctx->buffers.end() || off > it->second.data.size() || (it->second.data.size() - off) / ts < static_cast<std::size_t>(count))
      return false;
    base = it->second.data.data() + off;
  }
  if (!base && count > 0) return false;
  try {
    out.resize(static_cast<std::size_t>(count));
  } catch (const std::bad_alloc&) {
    return false;
  }
  for (GLsizei k = 0; k < count; ++k) out[k] = static_cast<std::uint32_t>(read_raw(base + k * ts, type));
  return true;
}

bool buffer_mapped(Context* ctx) {
  auto mapped = [&](GLuint b) {
    if (!b) return false;
    auto it = ctx->buffers.find(b);
    return it != ctx->buffers.end() && it->second.mapped;
  };
  const ClientState& c = ctx->c;
  if (mapped(c.element_array_buffer) || mapped(c.vertex.buffer) || mapped(c.color.buffer) || mapped(c.secondary_color.buffer) ||
      mapped(c.fog_coord.buffer) || mapped(c.normal.buffer))
    return true;
  for (const auto& t : c.texcoord)
    if (mapped(t.buffer)) return true;
  return false;
}

// The draw calls' shared body: vertex k of the primitive is array element elements[k].
void draw_elements_list_unguarded(Context* ctx, GLenum mode, const std::vector<std::uint32_t>& elements, const char* entry) {
  if (buffer_mapped(ctx)) return ctx->set_error(GL_INVALID_OPERATION, "a buffer object the draw reads is mapped");
  if (!ctx->c.vertex.enabled) return;  // no vertex array: nothing is drawn (§2.8)
  const Layout l = layout_now(*ctx);
  VertexArrays v;
  v.positions.reserve(elements.size());
  ctx->vertex_edges.clear();
  for (const std::uint32_t e : elements)
    if (!fetch_element(ctx, e, l, v))
      return ctx->set_error(GL_INVALID_OPERATION, "an array element lies outside its buffer object");
  draw_vertices(ctx, mode, std::move(v), entry, ctx->call_count);
}

void draw_elements_list(Context* ctx, GLenum mode, const std::vector<std::uint32_t>& elements, const char* entry) {
  try {
    draw_elements_list_unguarded(ctx, mode, elements, entry);
  } catch (const std::bad_alloc&) {
    ctx->set_error(GL_OUT_OF_MEMORY, "out of memory fetching the arrays");
  }
}

// glDrawElements' checks (GL 1.5 §2.8) and draw, shared with glDrawRangeElements.
void draw_elements(Context* ctx, GLenum mode, GLsizei count, GLenum type, const GLvoid* indices, const char* entry) {
  if (!is_mode(mode)) return ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not a primitive mode");
  if (count < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  if (!index_type_ok(type)) return ctx->set_error(GL_INVALID_ENUM, "index type must be UNSIGNED_BYTE, _SHORT or _INT");
  if (!ctx->c.vertex.enabled) return;
  std::vector<std::uint32_t> e;
  if (!read_indices(ctx, count, type, indices, e)) return ctx->set_error(GL_INVALID_OPERATION, "the indices lie outside the element array buffer");
  draw_elements_list(ctx, mode, e, entry);
}

void set_array(Context* ctx, ClientArray& (*pick)(Context&), GLint size, GLenum type, GLsizei stride, const void* ptr,
               std::initializer_list<GLint> sizes, std::initializer_list<GLenum> types) {
  if (std::find(sizes.begin(), sizes.end(), size) == sizes.end()) return ctx->set_error(GL_INVALID_VALUE, "array size not allowed");
  if (stride < 0) return ctx->set_error(GL_INVALID_VALUE, "negative stride");
  if (std::find(types.begin(), types.end(), type) == types.end())
    return ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not a type of this array");
  ClientArray& a = pick(*ctx);
  a.size = size, a.type = type, a.stride = stride, a.pointer = ptr, a.buffer = ctx->c.array_buffer;
}

ClientArray* client_array(Context& c, GLenum cap) {
  switch (cap) {
    case GL_VERTEX_ARRAY: return &c.c.vertex;
    case GL_COLOR_ARRAY: return &c.c.color;
    case GL_SECONDARY_COLOR_ARRAY: return &c.c.secondary_color;
    case GL_NORMAL_ARRAY: return &c.c.normal;
    case GL_FOG_COORD_ARRAY: return &c.c.fog_coord;
    case GL_INDEX_ARRAY: return &c.c.index;
    case GL_EDGE_FLAG_ARRAY: return &c.c.edge_flag;
    case GL_TEXTURE_COORD_ARRAY: return &c.c.texcoord[c.c.client_active_unit];
    default: return nullptr;
  }
}

void client_state(Context* ctx, GLenum cap, bool on) {
  ClientArray* a = client_array(*ctx, cap);
  if (!a) return ctx->set_error(GL_INVALID_ENUM, token_name(cap) + " is not a client array");
  a->enabled = on;
}

// ---- buffer objects ----------------------------------------------------------------------------

GLuint* buffer_binding(Context& c, GLenum target) {
  switch (target) {
    case GL_ARRAY_BUFFER: return &c.c.array_buffer;
    case GL_ELEMENT_ARRAY_BUFFER: return &c.c.element_array_buffer;
    default: return nullptr;
  }
}

BufferObject* bound_buffer(Context* ctx, GLenum target, const char* what) {
  GLuint* b = buffer_binding(*ctx, target);
  if (!b) {
    ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a buffer target");
    return nullptr;
  }
  if (*b == 0) {
    ctx->set_error(GL_INVALID_OPERATION, std::string(what) + " with buffer object 0 bound");
    return nullptr;
  }
  return &ctx->buffers[*b];
}

// ---- display lists: array draws as the vertices they make ---------------------------------------
// What an array draw compiled into a list keeps (§5.4: the arrays are dereferenced at compile
// time): which arrays were enabled and each element's values in the order glArrayElement gives
// them (§2.8): edge flag, texture coordinates, colour, secondary colour, fog coordinate, normal,
// vertex.
struct CompiledElements {
  bool edge = false, color = false, secondary = false, fog = false, normal = false, vertex = false;
  std::array<bool, kUnits> units{};
  std::size_t count = 0;
  std::vector<float> values;
};

CompiledElements compiled_layout(const ClientState& c) {
  CompiledElements e;
  e.edge = c.edge_flag.enabled, e.color = c.color.enabled, e.secondary = c.secondary_color.enabled;
  e.fog = c.fog_coord.enabled, e.normal = c.normal.enabled, e.vertex = c.vertex.enabled;
  for (int u = 0; u < kUnits; ++u) e.units[u] = c.texcoord[u].enabled;
  return e;
}

// Appends element i's values of the enabled arrays; false when a buffer-object array does not
// hold it. The current values are not touched: compiling draws nothing.
bool read_element(Context* ctx, std::size_t i, CompiledElements& out) {
  const ClientState& c = ctx->c;
  auto read = [&](const ClientArray& a, int n, bool colour, glm::vec4 def) -> bool {
    const ArrayView av = view(ctx, a);
    if (!av.ok(i)) return false;
    const int ts = type_size(a.type);
    for (int k = 0; k < a.size && k < 4; ++k)
      def[k] = colour ? read_color(av.at(i) + k * ts, a.type) : static_cast<float>(read_raw(av.at(i) + k * ts, a.type));
    for (int k = 0; k < n; ++k) out.values.push_back(def[k]);
    return true;
  };
  if (out.edge) {
    const ArrayView ev = view(ctx, c.edge_flag);
    if (!ev.ok(i)) return false;
    out.values.push_back(*ev.at(i) != 0 ? 1.0f : 0.0f);
  }
  for (int u = 0; u < kUnits; ++u)
    if (out.units[u] && !read(c.texcoord[u], 4, false, {0, 0, 0, 1})) return false;
  if (out.color && !read(c.color, 4, true, {0, 0, 0, 1})) return false;
  if (out.secondary && !read(c.secondary_color, 3, true, {0, 0, 0, 1})) return false;
  if (out.fog && !read(c.fog_coord, 1, false, {0, 0, 0, 1})) return false;
  if (out.normal) {
    ClientArray n = c.normal;
    n.size = 3;  // signed normalised for integer types (table 2.9), as colours
    if (!read(n, 3, true, {0, 0, 0, 1})) return false;
  }
  if (out.vertex && !read(c.vertex, 4, false, {0, 0, 0, 1})) return false;
  ++out.count;
  return true;
}

// The commands an element stands for, made again through the entry points.
void replay_element(const CompiledElements& e, const float*& p) {
  if (e.edge) glEdgeFlag(*p++ != 0.0f ? GL_TRUE : GL_FALSE);
  for (int u = 0; u < kUnits; ++u)
    if (e.units[u]) glMultiTexCoord4f(GL_TEXTURE0 + static_cast<GLenum>(u), p[0], p[1], p[2], p[3]), p += 4;
  if (e.color) glColor4f(p[0], p[1], p[2], p[3]), p += 4;
  if (e.secondary) glSecondaryColor3f(p[0], p[1], p[2]), p += 3;
  if (e.fog) glFogCoordf(*p++);
  if (e.normal) glNormal3f(p[0], p[1], p[2]), p += 3;
  if (e.vertex) glVertex4f(p[0], p[1], p[2], p[3]), p += 4;
}

ListCommand error_command(GLenum e, std::string why) {
  return [e, why = std::move(why)]() {
    if (Context* c = current()) c->set_error(e, why);
  };
}

// A compiled draw call (begin_end) or glArrayElement: glBegin(mode), the elements, glEnd; or the
// element alone. A draw executed between glBegin and glEnd fails as the call would; e is null
// when the call draws nothing (no vertex array).
ListCommand elements_command(GLenum mode, bool begin_end, std::shared_ptr<const CompiledElements> e) {
  return [mode, begin_end, e = std::move(e)]() {
    if (begin_end) {
      Context* c = current();
      if (!c) return;
      if (c->in_begin) return c->set_error(GL_INVALID_OPERATION, "an array draw of a display list between glBegin and glEnd");
      if (!e) return;
      glBegin(mode);
    }
    const float* p = e->values.data();
    for (std::size_t k = 0; k < e->count; ++k) replay_element(*e, p);
    if (begin_end) glEnd();
  };
}

ListCommand compile_elements(Context* ctx, GLenum mode, bool begin_end, const std::vector<std::uint32_t>& elements) {
  if (buffer_mapped(ctx)) return error_command(GL_INVALID_OPERATION, "a buffer object the draw reads is mapped");
  if (begin_end && !ctx->c.vertex.enabled) return elements_command(mode, true, nullptr);  // nothing is drawn (§2.8)
  auto e = std::make_shared<CompiledElements>(compiled_layout(ctx->c));
  for (const std::uint32_t i : elements)
    if (!read_element(ctx, i, *e)) return error_command(GL_INVALID_OPERATION, "an array element lies outside its buffer object");
  e->values.shrink_to_fit();
  return elements_command(mode, begin_end, std::move(e));
}

}  // namespace

ClientArray* ffr::gl::client_array_of(Context& c, GLenum cap) { return client_array(c, cap); }

std::optional<ListCommand> ffr::gl::record_array_element(Context* ctx, GLint i) {
  if (i < 0) return [] {};
  return compile_elements(ctx, 0, false, {static_cast<std::uint32_t>(i)});
}

std::optional<ListCommand> ffr::gl::record_draw_arrays(Context* ctx, GLenum mode, GLint first, GLsizei count) {
  // A call that fails is kept as it is: it fails again on execution.
  if (!is_mode(mode) || first < 0 || count < 0) return [=] { glDrawArrays(mode, first, count); };
  std::vector<std::uint32_t> e(static_cast<std::size_t>(count));
  for (GLsizei k = 0; k < count; ++k) e[k] = static_cast<std::uint32_t>(first) + static_cast<std::uint32_t>(k);
  return compile_elements(ctx, mode, true, e);
}

std::optional<ListCommand> ffr::gl::record_draw_elements(Context* ctx, GLenum mode, GLsizei count, GLenum type, const void* indices) {
  if (!is_mode(mode) || count < 0 || !index_type_ok(type)) return [=] { glDrawElements(mode, count, type, nullptr); };
  if (!ctx->c.vertex.enabled) return elements_command(mode, true, nullptr);
  std::vector<std::uint32_t> e;
  if (!read_indices(ctx, count, type, indices, e))
    return error_command(GL_INVALID_OPERATION, "the indices lie outside the element array buffer");
  return compile_elements(ctx, mode, true, e);
}

std::optional<ListCommand> ffr::gl::record_multi_draw_arrays(Context* ctx, GLenum mode, const GLint* first, const GLsizei* count,
                                                             GLsizei n) {
  if (n < 0) return [=] { glMultiDrawArrays(mode, nullptr, nullptr, n); };
  std::vector<ListCommand> draws;
  for (GLsizei k = 0; k < n; ++k) draws.push_back(*record_draw_arrays(ctx, mode, first[k], count[k]));
  return [draws = std::move(draws)]() {
    for (const ListCommand& d : draws) d();
  };
}

std::optional<ListCommand> ffr::gl::record_multi_draw_elements(Context* ctx, GLenum mode, const GLsizei* count, GLenum type,
                                                               const void* const* indices, GLsizei n) {
  if (n < 0) return [=] { glMultiDrawElements(mode, nullptr, type, nullptr, n); };
  std::vector<ListCommand> draws;
  for (GLsizei k = 0; k < n; ++k) draws.push_back(*record_draw_elements(ctx, mode, count[k], type, indices[k]));
  return [draws = std::move(draws)]() {
    for (const ListCommand& d : draws) d();
  };
}

// ---- entry points --------------------------------------------------------------------------------

// The attribute calls' forms, each entering as itself (FFR_ENTER with its own parameters) and
// then storing through the helpers above.
#define FFR_VERTEX_FORMS(T, suffix)                                                                \
  void glVertex2##suffix(T x, T y) {                                                               \
    FFR_ENTER(glVertex2##suffix, x, y);                                                            \
    vertex(ctx, static_cast<float>(x), static_cast<float>(y), 0.f, 1.f);                           \
  }                                                                                                \
  void glVertex3##suffix(T x, T y, T z) {                                                          \
    FFR_ENTER(glVertex3##suffix, x, y, z);                                                         \
    vertex(ctx, static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 1.f);         \
  }                                                                                                \
  void glVertex4##suffix(T x, T y, T z, T w) {                                                     \
    FFR_ENTER(glVertex4##suffix, x, y, z, w);                                                      \
    vertex(ctx, static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), static_cast<float>(w)); \
  }                                                                                                \
  void glVertex2##suffix##v(const T* v) {                                                          \
    FFR_ENTER(glVertex2##suffix##v, v);                                                            \
    vertex(ctx, static_cast<float>(v[0]), static_cast<float>(v[1]), 0.f, 1.f);                     \
  }                                                                                                \
  void glVertex3##suffix##v(const T* v) {                                                          \
    FFR_ENTER(glVertex3##suffix##v, v);                                                            \
    vertex(ctx, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), 1.f); \
  }                                                                                                \
  void glVertex4##suffix##v(const T* v) {                                                          \
    FFR_ENTER(glVertex4##suffix##v, v);                                                            \
    vertex(ctx, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3])); \
  }

#define FFR_TEXCOORD_FORMS(T, suffix)                                                              \
  void glTexCoord1##suffix(T s) {                                                                  \
    FFR_ENTER(glTexCoord1##suffix, s);                                                             \
    texcoord(ctx, 0, static_cast<float>(s), 0.f, 0.f, 1.f);                                       \
  }                                                                                                \
  void glTexCoord2##suffix(T s, T t) {                                                             \
    FFR_ENTER(glTexCoord2##suffix, s, t);                                                          \
    texcoord(ctx, 0, static_cast<float>(s), static_cast<float>(t), 0.f, 1.f);                      \
  }                                                                                                \
  void glTexCoord3##suffix(T s, T t, T r) {                                                        \
    FFR_ENTER(glTexCoord3##suffix, s, t, r);                                                       \
    texcoord(ctx, 0, static_cast<float>(s), static_cast<float>(t), static_cast<float>(r), 1.f);    \
  }                                                                                                \
  void glTexCoord4##suffix(T s, T t, T r, T q) {                                                   \
    FFR_ENTER(glTexCoord4##suffix, s, t, r, q);                                                    \
    texcoord(ctx, 0, static_cast<float>(s), static_cast<float>(t), static_cast<float>(r), static_cast<float>(q)); \
  }                                                                                                \
  void glTexCoord1##suffix##v(const T* v) {                                                        \
    FFR_ENTER(glTexCoord1##suffix##v, v);                                                          \
    texcoord(ctx, 0, static_cast<float>(v[0]), 0.f, 0.f, 1.f);                                     \
  }                                                                                                \
  void glTexCoord2##suffix##v(const T* v) {                                                        \
    FFR_ENTER(glTexCoord2##suffix##v, v);                                                          \
    texcoord(ctx, 0, static_cast<float>(v[0]), static_cast<float>(v[1]), 0.f, 1.f);               \
  }                                                                                                \
  void glTexCoord3##suffix##v(const T* v) {                                                        \
    FFR_ENTER(glTexCoord3##suffix##v, v);                                                          \
    texcoord(ctx, 0, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), 1.f); \
  }                                                                                                \
  void glTexCoord4##suffix##v(const T* v) {                                                        \
    FFR_ENTER(glTexCoord4##suffix##v, v);                                                          \
    texcoord(ctx, 0, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3])); \
  }                                                                                                \
  void glMultiTexCoord1##suffix(GLenum u, T s) {                                                   \
    FFR_ENTER(glMultiTexCoord1##suffix, u, s);                                                     \
    texcoord(ctx, u, static_cast<float>(s), 0.f, 0.f, 1.f);                                        \
  }                                                                                                \
  void glMultiTexCoord2##suffix(GLenum u, T s, T t) {                                              \
    FFR_ENTER(glMultiTexCoord2##suffix, u, s, t);                                                  \
    texcoord(ctx, u, static_cast<float>(s), static_cast<float>(t), 0.f, 1.f);                      \
  }                                                                                                \
  void glMultiTexCoord3##suffix(GLenum u, T s, T t, T r) {                                         \
    FFR_ENTER(glMultiTexCoord3##suffix, u, s, t, r);                                               \
    texcoord(ctx, u, static_cast<float>(s), static_cast<float>(t), static_cast<float>(r), 1.f);    \
  }                                                                                                \
  void glMultiTexCoord4##suffix(GLenum u, T s, T t, T r, T q) {                                    \
    FFR_ENTER(glMultiTexCoord4##suffix, u, s, t, r, q);                                            \
    texcoord(ctx, u, static_cast<float>(s), static_cast<float>(t), static_cast<float>(r), static_cast<float>(q)); \
  }                                                                                                \
  void glMultiTexCoord1##suffix##v(GLenum u, const T* v) {                                         \
    FFR_ENTER(glMultiTexCoord1##suffix##v, u, v);                                                  \
    texcoord(ctx, u, static_cast<float>(v[0]), 0.f, 0.f, 1.f);                                     \
  }                                                                                                \
  void glMultiTexCoord2##suffix##v(GLenum u, const T* v) {                                         \
    FFR_ENTER(glMultiTexCoord2##suffix##v, u, v);                                                  \
    texcoord(ctx, u, static_cast<float>(v[0]), static_cast<float>(v[1]), 0.f, 1.f);               \
  }                                                                                                \
  void glMultiTexCoord3##suffix##v(GLenum u, const T* v) {                                         \
    FFR_ENTER(glMultiTexCoord3##suffix##v, u, v);                                                  \
    texcoord(ctx, u, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), 1.f); \
  }                                                                                                \
  void glMultiTexCoord4##suffix##v(GLenum u, const T* v) {                                         \
    FFR_ENTER(glMultiTexCoord4##suffix##v, u, v);                                                  \
    texcoord(ctx, u, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3])); \
  }

#define FFR_COLOR_FORMS(T, suffix)                                                                 \
  void glColor3##suffix(T r, T g, T b) {                                                           \
    FFR_ENTER(glColor3##suffix, r, g, b);                                                          \
    color(ctx, ncolor(r), ncolor(g), ncolor(b), 1.f);                                              \
  }                                                                                                \
  void glColor4##suffix(T r, T g, T b, T a) {                                                      \
    FFR_ENTER(glColor4##suffix, r, g, b, a);                                                       \
    color(ctx, ncolor(r), ncolor(g), ncolor(b), ncolor(a));                                        \
  }                                                                                                \
  void glColor3##suffix##v(const T* v) {                                                           \
    FFR_ENTER(glColor3##suffix##v, v);                                                             \
    color(ctx, ncolor(v[0]), ncolor(v[1]), ncolor(v[2]), 1.f);                                     \
  }                                                                                                \
  void glColor4##suffix##v(const T* v) {                                                           \
    FFR_ENTER(glColor4##suffix##v, v);                                                             \
    color(ctx, ncolor(v[0]), ncolor(v[1]), ncolor(v[2]), ncolor(v[3]));                            \
  }                                                                                                \
  void glSecondaryColor3##suffix(T r, T g, T b) {                                                  \
    FFR_ENTER(glSecondaryColor3##suffix, r, g, b);                                                 \
    secondary(ctx, ncolor(r), ncolor(g), ncolor(b));                                               \
  }                                                                                                \
  void glSecondaryColor3##suffix##v(const T* v) {                                                  \
    FFR_ENTER(glSecondaryColor3##suffix##v, v);                                                    \
    secondary(ctx, ncolor(v[0]), ncolor(v[1]), ncolor(v[2]));                                      \
  }

#define FFR_NORMAL_FORMS(T, suffix)                                                                \
  void glNormal3##suffix(T x, T y, T z) {                                                          \
    FFR_ENTER(glNormal3##suffix, x, y, z);                                                         \
    normal(ctx, nnormal(x), nnormal(y), nnormal(z));                                               \
  }                                                                                                \
  void glNormal3##suffix##v(const T* v) {                                                          \
    FFR_ENTER(glNormal3##suffix##v, v);                                                            \
    normal(ctx, nnormal(v[0]), nnormal(v[1]), nnormal(v[2]));                                      \
  }

namespace {
template <class T>
float nnormal(T v) {
  if constexpr (std::is_same_v<T, GLfloat> || std::is_same_v<T, GLdouble>) return static_cast<float>(v);
  else return ncolor(v);  // signed normalised, table 2.9
}
}  // namespace

extern "C" {

FFR_VERTEX_FORMS(GLshort, s)
FFR_VERTEX_FORMS(GLint, i)
FFR_VERTEX_FORMS(GLfloat, f)
FFR_VERTEX_FORMS(GLdouble, d)
FFR_TEXCOORD_FORMS(GLshort, s)
FFR_TEXCOORD_FORMS(GLint, i)
FFR_TEXCOORD_FORMS(GLfloat, f)
FFR_TEXCOORD_FORMS(GLdouble, d)
FFR_COLOR_FORMS(GLbyte, b)
FFR_COLOR_FORMS(GLubyte, ub)
FFR_COLOR_FORMS(GLshort, s)
FFR_COLOR_FORMS(GLushort, us)
FFR_COLOR_FORMS(GLint, i)
FFR_COLOR_FORMS(GLuint, ui)
FFR_COLOR_FORMS(GLfloat, f)
FFR_COLOR_FORMS(GLdouble, d)
FFR_NORMAL_FORMS(GLbyte, b)
FFR_NORMAL_FORMS(GLshort, s)
FFR_NORMAL_FORMS(GLint, i)
FFR_NORMAL_FORMS(GLfloat, f)
FFR_NORMAL_FORMS(GLdouble, d)

void glFogCoordf(GLfloat f) {
  FFR_ENTER(glFogCoordf, f);
  fog_coord(ctx, f);
}
void glFogCoordd(GLdouble f) {
  FFR_ENTER(glFogCoordd, f);
  fog_coord(ctx, static_cast<float>(f));
}
void glFogCoordfv(const GLfloat* f) {
  FFR_ENTER(glFogCoordfv, f);
  fog_coord(ctx, f[0]);
}
void glFogCoorddv(const GLdouble* f) {
  FFR_ENTER(glFogCoorddv, f);
  fog_coord(ctx, static_cast<float>(f[0]));
}
void glIndexs(GLshort c) {
  FFR_ENTER(glIndexs, c);
  index_value(ctx, c);
}
void glIndexi(GLint c) {
  FFR_ENTER(glIndexi, c);
  index_value(ctx, static_cast<float>(c));
}
void glIndexf(GLfloat c) {
  FFR_ENTER(glIndexf, c);
  index_value(ctx, c);
}
void glIndexd(GLdouble c) {
  FFR_ENTER(glIndexd, c);
  index_value(ctx, static_cast<float>(c));
}
void glIndexub(GLubyte c) {
  FFR_ENTER(glIndexub, c);
  index_value(ctx, c);
}
void glIndexsv(const GLshort* c) {
  FFR_ENTER(glIndexsv, c);
  index_value(ctx, c[0]);
}
void glIndexiv(const GLint* c) {
  FFR_ENTER(glIndexiv, c);
  index_value(ctx, static_cast<float>(c[0]));
}
void glIndexfv(const GLfloat* c) {
  FFR_ENTER(glIndexfv, c);
  index_value(ctx, c[0]);
}
void glIndexdv(const GLdouble* c) {
  FFR_ENTER(glIndexdv, c);
  index_value(ctx, static_cast<float>(c[0]));
}
void glIndexubv(const GLubyte* c) {
  FFR_ENTER(glIndexubv, c);
  index_value(ctx, c[0]);
}
void glEdgeFlag(GLboolean f) {
  FFR_ENTER(glEdgeFlag, f);
  ctx->current_edge_flag = f != 0;
}
void glEdgeFlagv(const GLboolean* f) {
  FFR_ENTER(glEdgeFlagv, f);
  ctx->current_edge_flag = f[0] != 0;
}

// Every glRect form comes here, and a display list compiles it as this call (executed between
// glBegin and glEnd it fails, as the call does, rather than adding its vertices there).
void glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  // GL 1.5 §2.10: glBegin(POLYGON) with (x1,y1), (x2,y1), (x2,y2), (x1,y2); not inside glBegin.
  FFR_ENTER(glRectf, x1, y1, x2, y2);
  if (ctx->in_begin) return ctx->set_error(GL_INVALID_OPERATION, "glRect between glBegin and glEnd");
  // The calls below are this one's: traces name the draw by the glRect call's number.
  const std::uint64_t call = ctx->call_count;
  glBegin(GL_POLYGON);
  ctx->begin_call = call;
  glVertex2f(x1, y1);
  glVertex2f(x2, y1);
  glVertex2f(x2, y2);
  glVertex2f(x1, y2);
  glEnd();
  ctx->call_count = call;
}
void glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) {
  glRectf(static_cast<float>(x1), static_cast<float>(y1), static_cast<float>(x2), static_cast<float>(y2));
}
void glRecti(GLint x1, GLint y1, GLint x2, GLint y2) {
  glRectf(static_cast<float>(x1), static_cast<float>(y1), static_cast<float>(x2), static_cast<float>(y2));
}
void glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) { glRectf(x1, y1, x2, y2); }
void glRectfv(const GLfloat* a, const GLfloat* b) { glRectf(a[0], a[1], b[0], b[1]); }
void glRectdv(const GLdouble* a, const GLdouble* b) { glRectd(a[0], a[1], b[0], b[1]); }
void glRectiv(const GLint* a, const GLint* b) { glRecti(a[0], a[1], b[0], b[1]); }
void glRectsv(const GLshort* a, const GLshort* b) { glRects(a[0], a[1], b[0], b[1]); }

void glBegin(GLenum mode) {
  FFR_ENTER(glBegin, mode);
  if (ctx->in_begin) return ctx->set_error(GL_INVALID_OPERATION, "glBegin inside glBegin/glEnd");
  if (!is_mode(mode)) return ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not a primitive mode");
  ctx->in_begin = true;
  ctx->begin_mode = mode;
  ctx->begin_call = ctx->call_count;
  const Layout l = layout_now(*ctx);
  ctx->immediate_units = l.units;
  ctx->immediate_unit_count = 0;
  for (int u = 0; u < kUnits; ++u)
    if (l.units[u]) ctx->immediate_unit_list[ctx->immediate_unit_count++] = static_cast<std::uint8_t>(u);
  ctx->immediate_secondary = l.secondary;
  ctx->immediate_fog = l.fog;
  ctx->immediate_normal = l.normal;
  ctx->immediate_edges = l.edges;
  ctx->immediate_materials = false;
  ctx->begin_materials = ctx->s.light.material;
  ctx->vertex_edges.clear();
  ctx->immediate = std::move(ctx->spare);  // empty vectors with the capacity of an earlier draw
  ctx->spare = VertexArrays{};
}

void glEnd() {
  FFR_ENTER(glEnd);
  if (!ctx->in_begin) return ctx->set_error(GL_INVALID_OPERATION, "glEnd without glBegin");
  ctx->in_begin = false;
  draw_vertices(ctx, ctx->begin_mode, std::move(ctx->immediate), "glBegin/glEnd", ctx->begin_call);
  ctx->immediate = VertexArrays{};
}

void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glVertexPointer, size, type, stride, ptr);
  set_array(ctx, [](Context& c) -> ClientArray& { return c.c.vertex; }, size, type, stride, ptr, {2, 3, 4},
            {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}
void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glColorPointer, size, type, stride, ptr);
  set_array(ctx, [](Context& c) -> ClientArray& { return c.c.color; }, size, type, stride, ptr, {3, 4},
            {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE});
}
void glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glSecondaryColorPointer, size, type, stride, ptr);
  set_array(ctx, [](Context& c) -> ClientArray& { return c.c.secondary_color; }, size, type, stride, ptr, {3},
            {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE});
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glTexCoordPointer, size, type, stride, ptr);
  set_array(ctx, [](Context& c) -> ClientArray& { return c.c.texcoord[c.c.client_active_unit]; }, size, type, stride,
            ptr, {1, 2, 3, 4}, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}
void glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glNormalPointer, type, stride, ptr);
  set_array(ctx, [](Context& c) -> ClientArray& { return c.c.normal; }, 3, type, stride, ptr, {3},
            {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}
void glFogCoordPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glFogCoordPointer, type, stride, ptr);
  set_array(ctx, [](Context& c) -> ClientArray& { return c.c.fog_coord; }, 1, type, stride, ptr, {1},
            {GL_FLOAT, GL_DOUBLE});
}
void glIndexPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glIndexPointer, type, stride, ptr);
  set_array(ctx, [](Context& c) -> ClientArray& { return c.c.index; }, 1, type, stride, ptr, {1},
            {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}
void glEdgeFlagPointer(GLsizei stride, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glEdgeFlagPointer, stride, ptr);
  set_array(ctx, [](Context& c) -> ClientArray& { return c.c.edge_flag; }, 1, GL_UNSIGNED_BYTE, stride, ptr, {1},
            {GL_UNSIGNED_BYTE});
}

// GL_EXT_vertex_array, the arrays before GL 1.1 made them core (Mesa offers it, and programs of
// the time ask for it): its count, which GL 1.1 dropped, is checked and otherwise unused. Its
// other entry points have the core ones' parameters and forward to them (gl/gen_entry_points.py).
void glVertexPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glVertexPointerEXT, size, type, stride, count, ptr);
  if (count < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  glVertexPointer(size, type, stride, ptr);
}
void glColorPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glColorPointerEXT, size, type, stride, count, ptr);
  if (count < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  glColorPointer(size, type, stride, ptr);
}
void glTexCoordPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glTexCoordPointerEXT, size, type, stride, count, ptr);
  if (count < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  glTexCoordPointer(size, type, stride, ptr);
}
void glNormalPointerEXT(GLenum type, GLsizei stride, GLsizei count, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glNormalPointerEXT, type, stride, count, ptr);
  if (count < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  glNormalPointer(type, stride, ptr);
}
void glIndexPointerEXT(GLenum type, GLsizei stride, GLsizei count, const GLvoid* ptr) {
  FFR_ENTER_OUTSIDE(glIndexPointerEXT, type, stride, count, ptr);
  if (count < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  glIndexPointer(type, stride, ptr);
}
void glEdgeFlagPointerEXT(GLsizei stride, GLsizei count, const GLboolean* ptr) {
  FFR_ENTER_OUTSIDE(glEdgeFlagPointerEXT, stride, count, ptr);
  if (count < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  glEdgeFlagPointer(stride, ptr);
}

void glEnableClientState(GLenum cap) {
  FFR_ENTER_OUTSIDE(glEnableClientState, cap);
  client_state(ctx, cap, true);
}
void glDisableClientState(GLenum cap) {
  FFR_ENTER_OUTSIDE(glDisableClientState, cap);
  client_state(ctx, cap, false);
}

void glClientActiveTexture(GLenum texture) {
  FFR_ENTER_OUTSIDE(glClientActiveTexture, texture);
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + kUnits)
    return ctx->set_error(GL_INVALID_ENUM, token_name(texture) + " is not GL_TEXTUREi for i < 8");
  ctx->c.client_active_unit = static_cast<GLint>(texture - GL_TEXTURE0);
}

void glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  FFR_ENTER_OUTSIDE(glInterleavedArrays, format, stride, pointer);
  // GL 1.5 table 2.5: (texcoord size, colour size and type, normal, vertex size) per format.
  struct Fmt { GLenum f; int t, c; GLenum ct; bool n; int v; };
  static constexpr Fmt kFormats[] = {
      {GL_V2F, 0, 0, 0, false, 2}, {GL_V3F, 0, 0, 0, false, 3}, {GL_C4UB_V2F, 0, 4, GL_UNSIGNED_BYTE, false, 2},
      {GL_C4UB_V3F, 0, 4, GL_UNSIGNED_BYTE, false, 3}, {GL_C3F_V3F, 0, 3, GL_FLOAT, false, 3}, {GL_N3F_V3F, 0, 0, 0, true, 3},
      {GL_C4F_N3F_V3F, 0, 4, GL_FLOAT, true, 3}, {GL_T2F_V3F, 2, 0, 0, false, 3}, {GL_T4F_V4F, 4, 0, 0, false, 4},
      {GL_T2F_C4UB_V3F, 2, 4, GL_UNSIGNED_BYTE, false, 3}, {GL_T2F_C3F_V3F, 2, 3, GL_FLOAT, false, 3},
      {GL_T2F_N3F_V3F, 2, 0, 0, true, 3}, {GL_T2F_C4F_N3F_V3F, 2, 4, GL_FLOAT, true, 3}, {GL_T4F_C4F_N3F_V4F, 4, 4, GL_FLOAT, true, 4},
  };
  const Fmt* f = nullptr;
  for (const auto& k : kFormats)
    if (k.f == format) f = &k;
  if (!f) return ctx->set_error(GL_INVALID_ENUM, token_name(format) + " is not an interleaved array format");
  if (stride < 0) return ctx->set_error(GL_INVALID_VALUE, "negative stride");
  const int csize = f->c == 0 ? 0 : (f->ct == GL_UNSIGNED_BYTE ? 4 : 4 * f->c);
  const int pc = 4 * f->t, pn = pc + csize, pv = pn + (f->n ? 12 : 0);
  const int s = stride ? stride : pv + 4 * f->v;
  // The pointer is an offset when a buffer object is bound (often 0): offsets are added as integers.
  const auto base = reinterpret_cast<std::uintptr_t>(pointer);
  auto at = [&](int off) { return reinterpret_cast<const void*>(base + static_cast<std::uintptr_t>(off)); };
  ClientState& c = ctx->c;
  ClientArray& tc = c.texcoord[c.client_active_unit];
  const GLuint buf = c.array_buffer;
  c.edge_flag.enabled = c.index.enabled = c.secondary_color.enabled = c.fog_coord.enabled = false;
  tc = {f->t > 0, f->t ? f->t : 4, GL_FLOAT, s, at(0), buf};
  c.color = {f->c > 0, f->c ? f->c : 4, f->c ? f->ct : GL_FLOAT, s, at(pc), buf};
  c.normal = {f->n, 3, GL_FLOAT, s, at(pn), buf};
  c.vertex = {true, f->v, GL_FLOAT, s, at(pv), buf};
}

void glArrayElement(GLint i) {
  FFR_ENTER(glArrayElement, i);
  if (i < 0) return;
  if (!ctx->in_begin) {
    // Outside glBegin/glEnd only the current values change (GL leaves the vertex undefined).
    VertexArrays scratch;
    fetch_element(ctx, static_cast<std::size_t>(i), layout_now(*ctx), scratch);
    return;
  }
  Layout l;
  l.units = ctx->immediate_units;
  l.secondary = ctx->immediate_secondary;
  l.fog = ctx->immediate_fog;
  l.normal = ctx->immediate_normal;
  if (!fetch_element(ctx, static_cast<std::size_t>(i), l, ctx->immediate))
    ctx->set_error(GL_INVALID_OPERATION, "an array element lies outside its buffer object");
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  FFR_ENTER_OUTSIDE(glDrawArrays, mode, first, count);
  if (!is_mode(mode)) return ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not a primitive mode");
  if (count < 0 || first < 0) return ctx->set_error(GL_INVALID_VALUE, "negative first or count");
  if (!ctx->c.vertex.enabled) return;  // nothing can be drawn: no element list is built
  std::vector<std::uint32_t> e;
  try {
    e.resize(static_cast<std::size_t>(count));
  } catch (const std::bad_alloc&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for the element list");
  }
  for (GLsizei k = 0; k < count; ++k) e[k] = static_cast<std::uint32_t>(first) + static_cast<std::uint32_t>(k);
  draw_elements_list(ctx, mode, e, "glDrawArrays");
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  FFR_ENTER_OUTSIDE(glDrawElements, mode, count, type, indices);
  draw_elements(ctx, mode, count, type, indices, "glDrawElements");
}

void glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const GLvoid* indices) {
  FFR_ENTER_OUTSIDE(glDrawRangeElements, mode, start, end, count, type, indices);
  if (end < start) return ctx->set_error(GL_INVALID_VALUE, "end < start");
  draw_elements(ctx, mode, count, type, indices, "glDrawRangeElements");
}

void glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount) {
  FFR_ENTER_OUTSIDE(glMultiDrawArrays, mode, first, count, primcount);
  if (primcount < 0) return ctx->set_error(GL_INVALID_VALUE, "negative primcount");
  for (GLsizei i = 0; i < primcount; ++i) glDrawArrays(mode, first[i], count[i]);
}

void glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const GLvoid* const* indices, GLsizei primcount) {
  FFR_ENTER_OUTSIDE(glMultiDrawElements, mode, count, type, indices, primcount);
  if (primcount < 0) return ctx->set_error(GL_INVALID_VALUE, "negative primcount");
  for (GLsizei i = 0; i < primcount; ++i) glDrawElements(mode, count[i], type, indices[i]);
}

void glGenBuffers(GLsizei n, GLuint* out) {
  FFR_ENTER_OUTSIDE(glGenBuffers, n, out);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->buffers.count(ctx->next_buffer_name) || ctx->next_buffer_name == 0) ++ctx->next_buffer_name;
    out[i] = ctx->next_buffer_name;
    ctx->buffers[out[i]];  // names are reserved at once
  }
}

void glDeleteBuffers(GLsizei n, const GLuint* names) {
  FFR_ENTER_OUTSIDE(glDeleteBuffers, n, names);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint b = names[i];
    if (b == 0 || !ctx->buffers.erase(b)) continue;
    ClientState& c = ctx->c;
    for (GLuint* binding : {&c.array_buffer, &c.element_array_buffer, &c.vertex.buffer, &c.color.buffer, &c.secondary_color.buffer,
                            &c.normal.buffer, &c.fog_coord.buffer, &c.index.buffer, &c.edge_flag.buffer})
      if (*binding == b) *binding = 0;
    for (auto& t : c.texcoord)
      if (t.buffer == b) t.buffer = 0;
  }
}

GLboolean glIsBuffer(GLuint b) {
  FFR_ENTER_OUTSIDE_R(GL_FALSE, glIsBuffer, b);
  return b != 0 && ctx->buffers.count(b) ? GL_TRUE : GL_FALSE;
}

void glBindBuffer(GLenum target, GLuint b) {
  FFR_ENTER_OUTSIDE(glBindBuffer, target, b);
  GLuint* binding = buffer_binding(*ctx, target);
  if (!binding) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a buffer target");
  if (b) ctx->buffers[b];
  *binding = b;
}

void glBufferData(GLenum target, GLsizeiptr size, const GLvoid* data, GLenum usage) {
  FFR_ENTER_OUTSIDE(glBufferData, target, size, data, usage);
  if (!buffer_binding(*ctx, target)) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a buffer target");
  if (size < 0) return ctx->set_error(GL_INVALID_VALUE, "negative size");
  switch (usage) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY: case GL_STATIC_DRAW: case GL_STATIC_READ:
    case GL_STATIC_COPY: case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY: break;
    default: return ctx->set_error(GL_INVALID_ENUM, token_name(usage) + " is not a buffer usage");
  }
  BufferObject* b = bound_buffer(ctx, target, "glBufferData");
  if (!b) return;
  std::vector<std::uint8_t> bytes;
  try {
    bytes.resize(static_cast<std::size_t>(size));
  } catch (const std::exception&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "cannot allocate the buffer's storage");
  }
  if (data && !bytes.empty()) std::memcpy(bytes.data(), data, bytes.size());
  b->data = std::move(bytes);
  b->usage = usage;
  b->mapped = false;
  b->access = GL_READ_WRITE;
}

void glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glBufferSubData, target, offset, size, data);
  BufferObject* b = bound_buffer(ctx, target, "glBufferSubData");
  if (!b) return;
  if (offset < 0 || size < 0 || static_cast<std::size_t>(offset) + static_cast<std::size_t>(size) > b->data.size())
    return ctx->set_error(GL_INVALID_VALUE, "the range lies outside the buffer");
  if (b->mapped) return ctx->set_error(GL_INVALID_OPERATION, "the buffer is mapped");
  if (size) std::memcpy(b->data.data() + offset, data, static_cast<std::size_t>(size));
}

void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, GLvoid* data) {
  FFR_ENTER_OUTSIDE(glGetBufferSubData, target, offset, size, data);
  BufferObject* b = bound_buffer(ctx, target, "glGetBufferSubData");
  if (!b) return;
  if (offset < 0 || size < 0 || static_cast<std::size_t>(offset) + static_cast<std::size_t>(size) > b->data.size())
    return ctx->set_error(GL_INVALID_VALUE, "the range lies outside the buffer");
  if (b->mapped) return ctx->set_error(GL_INVALID_OPERATION, "the buffer is mapped");
  if (size) std::memcpy(data, b->data.data() + offset, static_cast<std::size_t>(size));
}

GLvoid* glMapBuffer(GLenum target, GLenum access) {
  FFR_ENTER_OUTSIDE_R(nullptr, glMapBuffer, target, access);
  if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) {
    ctx->set_error(GL_INVALID_ENUM, token_name(access) + " is not a buffer access");
    return nullptr;
  }
  BufferObject* b = bound_buffer(ctx, target, "glMapBuffer");
  if (!b) return nullptr;
  if (b->mapped) {
    ctx->set_error(GL_INVALID_OPERATION, "the buffer is already mapped");
    return nullptr;
  }
  b->mapped = true;
  b->access = access;
  return b->data.empty() ? static_cast<void*>(b) : b->data.data();  // a zero-size map still returns non-null
}

GLboolean glUnmapBuffer(GLenum target) {
  FFR_ENTER_OUTSIDE_R(GL_FALSE, glUnmapBuffer, target);
  BufferObject* b = bound_buffer(ctx, target, "glUnmapBuffer");
  if (!b) return GL_FALSE;
  if (!b->mapped) {
    ctx->set_error(GL_INVALID_OPERATION, "the buffer is not mapped");
    return GL_FALSE;
  }
  b->mapped = false;
  return GL_TRUE;
}

void glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  FFR_ENTER_OUTSIDE(glGetBufferParameteriv, target, pname, params);
  BufferObject* b = bound_buffer(ctx, target, "glGetBufferParameteriv");
  if (!b) return;
  switch (pname) {
    case GL_BUFFER_SIZE: *params = static_cast<GLint>(b->data.size()); return;
    case GL_BUFFER_USAGE: *params = static_cast<GLint>(b->usage); return;
    case GL_BUFFER_ACCESS: *params = static_cast<GLint>(b->access); return;
    case GL_BUFFER_MAPPED: *params = b->mapped; return;
    default: ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a buffer parameter");
  }
}

void glGetBufferPointerv(GLenum target, GLenum pname, GLvoid** params) {
  FFR_ENTER_OUTSIDE(glGetBufferPointerv, target, pname, params);
  if (pname != GL_BUFFER_MAP_POINTER) return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not GL_BUFFER_MAP_POINTER");
  BufferObject* b = bound_buffer(ctx, target, "glGetBufferPointerv");
  if (!b) return;
  *params = b->mapped ? (b->data.empty() ? static_cast<void*>(b) : b->data.data()) : nullptr;
}

void glGetPointerv(GLenum pname, GLvoid** params) {
  FFR_ENTER_OUTSIDE(glGetPointerv, pname, params);
  const ClientState& c = ctx->c;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: *params = const_cast<void*>(c.vertex.pointer); return;
    case GL_COLOR_ARRAY_POINTER: *params = const_cast<void*>(c.color.pointer); return;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: *params = const_cast<void*>(c.secondary_color.pointer); return;
    case GL_NORMAL_ARRAY_POINTER: *params = const_cast<void*>(c.normal.pointer); return;
    case GL_FOG_COORD_ARRAY_POINTER: *params = const_cast<void*>(c.fog_coord.pointer); return;
    case GL_INDEX_ARRAY_POINTER: *params = const_cast<void*>(c.index.pointer); return;
    case GL_EDGE_FLAG_ARRAY_POINTER: *params = const_cast<void*>(c.edge_flag.pointer); return;
    case GL_TEXTURE_COORD_ARRAY_POINTER: *params = const_cast<void*>(c.texcoord[c.client_active_unit].pointer); return;
    case GL_FEEDBACK_BUFFER_POINTER: *params = ctx->feedback_buffer; return;
    case GL_SELECTION_BUFFER_POINTER: *params = ctx->select_buffer; return;
    default: ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a pointer");
  }
}

}  // extern "C"
