// gl/api_get.cpp — state queries (GL 1.5 §6.1: glGet* with the type conversions of §6.1.2),
// glGetString, and glReadPixels (§4.3.2).
// In: a pname. Out: the state as GL returns it; an unknown pname is GL_INVALID_ENUM and writes
// nothing.
#include <cmath>
#include <cstdio>
#include <string>

#include "gl/api.h"
#include "combiners/isa.h"
#include "raster/fixed.h"
#include "raster/smooth.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

// How a value converts to integers (§6.1.2): colours and normals map [-1, 1] to the full range,
// everything else rounds to the nearest integer.
enum class Kind { Number, Color, Boolean };

struct Values {
  double v[16];
  int n = 0;
  Kind kind = Kind::Number;
  void add(double x) { v[n++] = x; }
};

const char* kExtensions =
    "GL_ARB_multitexture GL_ARB_texture_env_add GL_ARB_texture_env_combine GL_ARB_texture_env_crossbar "
    "GL_ARB_texture_env_dot3 GL_ARB_texture_cube_map GL_ARB_texture_border_clamp GL_ARB_texture_mirrored_repeat "
    "GL_ARB_texture_non_power_of_two GL_ARB_transpose_matrix GL_ARB_vertex_buffer_object GL_ARB_texture_compression "
    "GL_EXT_texture_env_add GL_EXT_texture_env_combine GL_EXT_texture_env_dot3 GL_EXT_blend_color GL_EXT_blend_minmax "
    "GL_EXT_blend_subtract GL_EXT_blend_func_separate GL_EXT_blend_equation_separate GL_EXT_secondary_color "
    "GL_EXT_fog_coord GL_EXT_texture_object GL_EXT_bgra GL_EXT_packed_pixels GL_EXT_draw_range_elements "
    "GL_EXT_multi_draw_arrays GL_EXT_texture_lod_bias GL_EXT_texture_edge_clamp GL_SGIS_texture_edge_clamp "
    "GL_SGIS_texture_lod GL_SGIS_generate_mipmap GL_EXT_rescale_normal GL_EXT_separate_specular_color "
    "GL_EXT_copy_texture GL_EXT_subtexture GL_EXT_abgr GL_IBM_texture_mirrored_repeat GL_NV_blend_square "
    "GL_EXT_provoking_vertex GL_ARB_occlusion_query GL_EXT_stencil_wrap GL_ARB_point_parameters GL_EXT_point_parameters "
    "GL_ARB_window_pos GL_EXT_vertex_array GL_EXT_texture3D GL_ARB_depth_texture GL_ARB_shadow GL_EXT_shadow_funcs";

bool fill(Context* ctx, GLenum pname, Values& out) {
  const ServerState& s = ctx->s;
  const ClientState& c = ctx->c;
  auto b = [&](bool x) { out.kind = Kind::Boolean; out.add(x ? 1 : 0); };
  auto color4 = [&](const auto& col) { out.kind = Kind::Color; for (int i = 0; i < 4; ++i) out.add(col[i]); };
  auto matrix = [&](const glm::dmat4& m, bool transpose) {
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row) out.add(static_cast<float>(transpose ? m[row][col] : m[col][row]));
  };
  auto array = [&](const ClientArray& a, int what) {  // 0 size, 1 type, 2 stride, 3 buffer
    out.add(what == 0 ? a.size : what == 1 ? static_cast<double>(a.type) : what == 2 ? a.stride : a.buffer);
  };
  const ClientArray& tca = c.texcoord[c.client_active_unit];
  const UnitState& u = s.units[s.active_unit];
  switch (pname) {
    // enables
    case GL_ALPHA_TEST: b(s.alpha_test); return true;
    case GL_BLEND: b(s.blend); return true;
    case GL_CULL_FACE: b(s.cull); return true;
    case GL_DEPTH_TEST: b(s.depth_test); return true;
    case GL_FOG: b(s.fog); return true;
    case GL_SCISSOR_TEST: b(s.scissor_test); return true;
    case GL_COLOR_SUM: b(s.color_sum); return true;
    case GL_DITHER: b(s.dither); return true;
    case GL_NORMALIZE: b(s.normalize); return true;
    case GL_AUTO_NORMAL: b(s.auto_normal); return true;
    case GL_RESCALE_NORMAL: b(s.rescale_normal); return true;
    case GL_LIGHTING: b(s.lighting); return true;
    case GL_COLOR_LOGIC_OP: b(s.color_logic_op); return true;
    case GL_STENCIL_TEST: b(s.stencil_test); return true;
    case GL_MULTISAMPLE: b(s.multisample); return true;
    case GL_POLYGON_OFFSET_FILL: b(s.polygon_offset_fill); return true;
    case GL_POLYGON_OFFSET_LINE: b(s.polygon_offset_line); return true;
    case GL_POLYGON_OFFSET_POINT: b(s.polygon_offset_point); return true;
    case GL_POINT_SMOOTH: b(s.point.smooth); return true;
    case GL_LINE_SMOOTH: b(s.line.smooth); return true;
    case GL_LINE_STIPPLE: b(s.line.stipple.enabled); return true;
    case GL_POLYGON_STIPPLE: b(s.polygon_stipple); return true;
    case GL_POLYGON_SMOOTH: b(s.polygon_smooth); return true;
    case GL_INDEX_LOGIC_OP: b(s.index_logic_op); return true;
    case GL_LINE_WIDTH: out.add(s.line.width); return true;
    case GL_LINE_STIPPLE_PATTERN: out.add(s.line.stipple.pattern); return true;
    case GL_LINE_STIPPLE_REPEAT: out.add(s.line.stipple.factor); return true;
    case GL_ALIASED_LINE_WIDTH_RANGE: out.add(1.0); out.add(kMaxLineWidth); return true;
    case GL_SMOOTH_LINE_WIDTH_RANGE: out.add(kMinSmoothWidth); out.add(kMaxSmoothWidth); return true;
    case GL_SMOOTH_LINE_WIDTH_GRANULARITY: out.add(kSmoothGranularity); return true;
    case GL_POINT_SIZE: out.add(s.point.size); return true;
    case GL_POINT_SIZE_MIN: out.add(s.point.min_size); return true;
    case GL_POINT_SIZE_MAX: out.add(s.point.max_size); return true;
    case GL_POINT_FADE_THRESHOLD_SIZE: out.add(s.point.fade_threshold); return true;
    case GL_POINT_DISTANCE_ATTENUATION: for (float a : s.point.attenuation) out.add(a); return true;
    case GL_ALIASED_POINT_SIZE_RANGE: out.add(1.0); out.add(kMaxPointSize); return true;
    case GL_SMOOTH_POINT_SIZE_RANGE: out.add(kMinSmoothWidth); out.add(kMaxSmoothWidth); return true;
    case GL_SMOOTH_POINT_SIZE_GRANULARITY: out.add(kSmoothGranularity); return true;
    case GL_POLYGON_OFFSET_FACTOR: out.add(s.polygon_offset_factor); return true;
    case GL_POLYGON_MODE: out.add(s.polygon_mode[0]); out.add(s.polygon_mode[1]); return true;
    case GL_POLYGON_OFFSET_UNITS: out.add(s.polygon_offset_units); return true;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: b(s.sample_alpha_to_coverage); return true;
    case GL_SAMPLE_ALPHA_TO_ONE: b(s.sample_alpha_to_one); return true;
    case GL_SAMPLE_COVERAGE: b(s.sample_coverage_enable); return true;
    case GL_TEXTURE_2D: b(u.enable_2d); return true;
    case GL_TEXTURE_GEN_S: b(u.texgen_enable[0]); return true;
    case GL_TEXTURE_GEN_T: b(u.texgen_enable[1]); return true;
    case GL_TEXTURE_GEN_R: b(u.texgen_enable[2]); return true;
    case GL_TEXTURE_GEN_Q: b(u.texgen_enable[3]); return true;
    case GL_TEXTURE_CUBE_MAP: b(u.enable_cube); return true;
    case GL_TEXTURE_1D: b(u.enable_1d); return true;
    case GL_TEXTURE_3D: b(u.enable_3d); return true;
    case GL_VERTEX_ARRAY: b(c.vertex.enabled); return true;
    case GL_COLOR_ARRAY: b(c.color.enabled); return true;
    case GL_SECONDARY_COLOR_ARRAY: b(c.secondary_color.enabled); return true;
    case GL_NORMAL_ARRAY: b(c.normal.enabled); return true;
    case GL_FOG_COORD_ARRAY: b(c.fog_coord.enabled); return true;
    case GL_INDEX_ARRAY: b(c.index.enabled); return true;
    case GL_EDGE_FLAG_ARRAY: b(c.edge_flag.enabled); return true;
    case GL_TEXTURE_COORD_ARRAY: b(tca.enabled); return true;
    // current values
    case GL_CURRENT_COLOR: color4(ctx->current_color); return true;
    case GL_CURRENT_SECONDARY_COLOR: color4(ctx->current_secondary); return true;
    case GL_CURRENT_TEXTURE_COORDS: for (int i = 0; i < 4; ++i) out.add(u.current_texcoord[i]); return true;
    case GL_CURRENT_NORMAL: out.kind = Kind::Color; for (int i = 0; i < 3; ++i) out.add(ctx->current_normal[i]); return true;
    case GL_CURRENT_FOG_COORD: out.add(ctx->current_fog_coord); return true;
    case GL_CURRENT_INDEX: out.add(ctx->current_index); return true;
    case GL_EDGE_FLAG: b(ctx->current_edge_flag); return true;
    // the raster position
    case GL_CURRENT_RASTER_POSITION: for (int i = 0; i < 4; ++i) out.add(ctx->raster_pos.window[i]); return true;
    case GL_CURRENT_RASTER_POSITION_VALID: b(ctx->raster_pos.valid); return true;
    case GL_CURRENT_RASTER_DISTANCE: out.add(ctx->raster_pos.distance); return true;
    case GL_CURRENT_RASTER_COLOR: color4(ctx->raster_pos.color); return true;
    case GL_CURRENT_RASTER_SECONDARY_COLOR: color4(ctx->raster_pos.secondary); return true;
    case GL_CURRENT_RASTER_INDEX: out.add(ctx->raster_pos.index); return true;
    case GL_CURRENT_RASTER_TEXTURE_COORDS: for (int i = 0; i < 4; ++i) out.add(ctx->raster_pos.texcoord[s.active_unit][i]); return true;
    // transformation
    case GL_MATRIX_MODE: out.add(ctx->matrix_mode); return true;
    case GL_MODELVIEW_MATRIX: matrix(ctx->modelview.back(), false); return true;
    case GL_PROJECTION_MATRIX: matrix(ctx->projection.back(), false); return true;
    case GL_TEXTURE_MATRIX: matrix(u.matrix.back(), false); return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX: matrix(ctx->modelview.back(), true); return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX: matrix(ctx->projection.back(), true); return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX: matrix(u.matrix.back(), true); return true;
    case GL_MODELVIEW_STACK_DEPTH: out.add(static_cast<double>(ctx->modelview.size())); return true;
    case GL_PROJECTION_STACK_DEPTH: out.add(static_cast<double>(ctx->projection.size())); return true;
    case GL_TEXTURE_STACK_DEPTH: out.add(static_cast<double>(u.matrix.size())); return true;
    case GL_VIEWPORT: for (int i = 0; i < 4; ++i) out.add(s.viewport[i]); return true;
    case GL_DEPTH_RANGE: out.kind = Kind::Color; out.add(s.depth_near); out.add(s.depth_far); return true;
    case GL_SCISSOR_BOX: for (int i = 0; i < 4; ++i) out.add(s.scissor[i]); return true;
    case GL_SHADE_MODEL: out.add(s.shade_model); return true;
    // lighting
    case GL_COLOR_MATERIAL: b(s.light.color_material); return true;
    case GL_COLOR_MATERIAL_FACE: {
      const MaterialFace f = s.light.color_material_face;
      out.add(f == MaterialFace::Front ? GL_FRONT : f == MaterialFace::Back ? GL_BACK : GL_FRONT_AND_BACK);
      return true;
    }
    case GL_COLOR_MATERIAL_PARAMETER: {
      static constexpr GLenum kModes[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
      out.add(kModes[static_cast<int>(s.light.color_material_mode)]);
      return true;
    }
    case GL_LIGHT_MODEL_AMBIENT: color4(s.light.model_ambient); return true;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: b(s.light.local_viewer); return true;
    case GL_LIGHT_MODEL_TWO_SIDE: b(s.light.two_side); return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL: out.add(s.light.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR); return true;
    case GL_MAX_LIGHTS: out.add(kMaxLights); return true;
    case GL_MAX_CLIP_PLANES: out.add(kMaxClipPlanes); return true;
    case GL_CLIP_PLANE0: case GL_CLIP_PLANE1: case GL_CLIP_PLANE2: case GL_CLIP_PLANE3: case GL_CLIP_PLANE4: case GL_CLIP_PLANE5:
      b(s.clip_planes[pname - GL_CLIP_PLANE0].enabled);
      return true;
    case GL_PROVOKING_VERTEX: out.add(s.provoking_first ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION); return true;
    case GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION: b(true); return true;
    case GL_CULL_FACE_MODE: out.add(s.cull_face); return true;
    case GL_FRONT_FACE: out.add(s.front_face); return true;
    // framebuffer control
    case GL_COLOR_WRITEMASK: out.kind = Kind::Boolean; for (bool m : s.color_mask) out.add(m); return true;
    case GL_DEPTH_WRITEMASK: b(s.depth_mask); return true;
    case GL_STENCIL_WRITEMASK: out.add(s.stencil_writemask & 0xff); return true;
    case GL_INDEX_WRITEMASK: out.add(s.index_mask); return true;
    case GL_COLOR_CLEAR_VALUE: color4(s.clear_color); return true;
    case GL_ACCUM_CLEAR_VALUE: color4(s.clear_accum); return true;
    case GL_DEPTH_CLEAR_VALUE: out.kind = Kind::Color; out.add(s.clear_depth); return true;
    case GL_STENCIL_CLEAR_VALUE: out.add(s.clear_stencil); return true;
    case GL_STENCIL_FUNC: out.add(s.stencil_func); return true;
    case GL_LOGIC_OP_MODE: out.add(s.logic_op); return true;
    case GL_STENCIL_REF: out.add(s.stencil_ref); return true;
    case GL_STENCIL_VALUE_MASK: out.add(s.stencil_value_mask & 0xff); return true;
    case GL_STENCIL_FAIL: out.add(s.stencil_fail); return true;
    case GL_STENCIL_PASS_DEPTH_FAIL: out.add(s.stencil_zfail); return true;
    case GL_STENCIL_PASS_DEPTH_PASS: out.add(s.stencil_zpass); return true;
    case GL_INDEX_CLEAR_VALUE: out.add(s.clear_index); return true;
    case GL_DRAW_BUFFER: out.add(s.draw_buffer); return true;
    case GL_READ_BUFFER: out.add(s.read_buffer); return true;
    // per-fragment
    case GL_ALPHA_TEST_FUNC: out.add(s.alpha_func); return true;
    case GL_ALPHA_TEST_REF: out.kind = Kind::Color; out.add(s.alpha_ref); return true;
    case GL_BLEND_SRC_RGB: out.add(s.blend_src_rgb); return true;  // == GL_BLEND_SRC
    case GL_BLEND_DST_RGB: out.add(s.blend_dst_rgb); return true;  // == GL_BLEND_DST
    case GL_BLEND_SRC_ALPHA: out.add(s.blend_src_alpha); return true;
    case GL_BLEND_DST_ALPHA: out.add(s.blend_dst_alpha); return true;
    case GL_BLEND_EQUATION_RGB: out.add(s.blend_eq_rgb); return true;  // == GL_BLEND_EQUATION
    case GL_BLEND_EQUATION_ALPHA_EXT: out.add(s.blend_eq_alpha); return true;
    case GL_BLEND_COLOR: color4(s.blend_color); return true;
    case GL_DEPTH_FUNC: out.add(s.depth_func); return true;
    case GL_FOG_MODE: out.add(s.fog_mode); return true;
    case GL_FOG_DENSITY: out.add(s.fog_density); return true;
    case GL_FOG_START: out.add(s.fog_start); return true;
    case GL_FOG_END: out.add(s.fog_end); return true;
    case GL_FOG_INDEX: out.add(s.fog_index); return true;
    case GL_FOG_COLOR: color4(s.fog_color); return true;
    case GL_FOG_COORD_SRC: out.add(s.fog_coord_src); return true;
    // hints
    case GL_PERSPECTIVE_CORRECTION_HINT: out.add(s.hint_perspective); return true;
    case GL_POINT_SMOOTH_HINT: out.add(s.hint_point); return true;
    case GL_LINE_SMOOTH_HINT: out.add(s.hint_line); return true;
    case GL_POLYGON_SMOOTH_HINT: out.add(s.hint_polygon); return true;
    case GL_FOG_HINT: out.add(s.hint_fog); return true;
    case GL_GENERATE_MIPMAP_HINT: out.add(s.hint_mipmap); return true;
    case GL_TEXTURE_COMPRESSION_HINT: out.add(s.hint_compression); return true;
    // multisample
    case GL_SAMPLE_BUFFERS: case GL_SAMPLES: out.add(0); return true;
    case GL_SAMPLE_COVERAGE_VALUE: out.add(s.sample_coverage); return true;
    case GL_SAMPLE_COVERAGE_INVERT: b(s.sample_coverage_invert); return true;
    // texturing
    case GL_ACTIVE_TEXTURE: out.add(GL_TEXTURE0 + s.active_unit); return true;
    case GL_CLIENT_ACTIVE_TEXTURE: out.add(GL_TEXTURE0 + c.client_active_unit); return true;
    case GL_TEXTURE_BINDING_2D: out.add(u.binding_2d); return true;
    case GL_TEXTURE_BINDING_CUBE_MAP: out.add(u.binding_cube); return true;
    case GL_TEXTURE_BINDING_1D: out.add(u.binding_1d); return true;
    case GL_TEXTURE_BINDING_3D: out.add(u.binding_3d); return true;
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS: out.add(0); return true;
    case GL_COMPRESSED_TEXTURE_FORMATS: return true;  // none
    // pixel store
    case GL_PACK_SWAP_BYTES: b(c.pack.swap_bytes); return true;
    case GL_PACK_LSB_FIRST: b(c.pack.lsb_first); return true;
    case GL_PACK_ROW_LENGTH: out.add(c.pack.row_length); return true;
    case GL_PACK_SKIP_ROWS: out.add(c.pack.skip_rows); return true;
    case GL_PACK_SKIP_PIXELS: out.add(c.pack.skip_pixels); return true;
    case GL_PACK_ALIGNMENT: out.add(c.pack.alignment); return true;
    case GL_PACK_IMAGE_HEIGHT: out.add(c.pack.image_height); return true;
    case GL_PACK_SKIP_IMAGES: out.add(c.pack.skip_images); return true;
    case GL_UNPACK_SWAP_BYTES: b(c.unpack.swap_bytes); return true;
    case GL_UNPACK_LSB_FIRST: b(c.unpack.lsb_first); return true;
    case GL_UNPACK_ROW_LENGTH: out.add(c.unpack.row_length); return true;
    case GL_UNPACK_SKIP_ROWS: out.add(c.unpack.skip_rows); return true;
    case GL_UNPACK_SKIP_PIXELS: out.add(c.unpack.skip_pixels); return true;
    case GL_UNPACK_ALIGNMENT: out.add(c.unpack.alignment); return true;
    case GL_UNPACK_IMAGE_HEIGHT: out.add(c.unpack.image_height); return true;
    case GL_UNPACK_SKIP_IMAGES: out.add(c.unpack.skip_images); return true;
    // vertex arrays
    case GL_VERTEX_ARRAY_SIZE: array(c.vertex, 0); return true;
    case GL_VERTEX_ARRAY_TYPE: array(c.vertex, 1); return true;
    case GL_VERTEX_ARRAY_STRIDE: array(c.vertex, 2); return true;
    case GL_VERTEX_ARRAY_BUFFER_BINDING: array(c.vertex, 3); return true;
    case GL_COLOR_ARRAY_SIZE: array(c.color, 0); return true;
    case GL_COLOR_ARRAY_TYPE: array(c.color, 1); return true;
    case GL_COLOR_ARRAY_STRIDE: array(c.color, 2); return true;
    case GL_COLOR_ARRAY_BUFFER_BINDING: array(c.color, 3); return true;
    case GL_SECONDARY_COLOR_ARRAY_SIZE: array(c.secondary_color, 0); return true;
    case GL_SECONDARY_COLOR_ARRAY_TYPE: array(c.secondary_color, 1); return true;
    case GL_SECONDARY_COLOR_ARRAY_STRIDE: array(c.secondary_color, 2); return true;
    case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: array(c.secondary_color, 3); return true;
    case GL_NORMAL_ARRAY_TYPE: array(c.normal, 1); return true;
    case GL_NORMAL_ARRAY_STRIDE: array(c.normal, 2); return true;
    case GL_NORMAL_ARRAY_BUFFER_BINDING: array(c.normal, 3); return true;
    case GL_FOG_COORD_ARRAY_TYPE: array(c.fog_coord, 1); return true;
    case GL_FOG_COORD_ARRAY_STRIDE: array(c.fog_coord, 2); return true;
    case GL_FOG_COORD_ARRAY_BUFFER_BINDING: array(c.fog_coord, 3); return true;
    case GL_INDEX_ARRAY_TYPE: array(c.index, 1); return true;
    case GL_INDEX_ARRAY_STRIDE: array(c.index, 2); return true;
    case GL_INDEX_ARRAY_BUFFER_BINDING: array(c.index, 3); return true;
    case GL_EDGE_FLAG_ARRAY_STRIDE: array(c.edge_flag, 2); return true;
    case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: array(c.edge_flag, 3); return true;
    case GL_TEXTURE_COORD_ARRAY_SIZE: array(tca, 0); return true;
    case GL_TEXTURE_COORD_ARRAY_TYPE: array(tca, 1); return true;
    case GL_TEXTURE_COORD_ARRAY_STRIDE: array(tca, 2); return true;
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: array(tca, 3); return true;
    case GL_ARRAY_BUFFER_BINDING: out.add(c.array_buffer); return true;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING: out.add(c.element_array_buffer); return true;
    // implementation limits and framebuffer
    case GL_MAX_TEXTURE_UNITS: out.add(kUnits); return true;
    case GL_MAX_TEXTURE_SIZE: case GL_MAX_CUBE_MAP_TEXTURE_SIZE: out.add(kMaxTextureSize); return true;
    case GL_MAX_3D_TEXTURE_SIZE: out.add(kMax3DTextureSize); return true;
    case GL_MAX_TEXTURE_LOD_BIAS: out.add(kMaxTextureLodBias); return true;
    case GL_MAX_VIEWPORT_DIMS: out.add(kMaxFramebufferSize); out.add(kMaxFramebufferSize); return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH: out.add(kModelviewStackDepth); return true;
    case GL_MAX_PROJECTION_STACK_DEPTH: out.add(kProjectionStackDepth); return true;
    case GL_MAX_TEXTURE_STACK_DEPTH: out.add(kTextureStackDepth); return true;
    case GL_MAX_ATTRIB_STACK_DEPTH: case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: out.add(kAttribStackDepth); return true;
    case GL_ATTRIB_STACK_DEPTH: out.add(static_cast<double>(ctx->attrib_stack.size())); return true;
    case GL_MAX_LIST_NESTING: out.add(kMaxListNesting); return true;
    case GL_LIST_BASE: out.add(s.list_base); return true;
    case GL_ZOOM_X: out.add(s.pixel_zoom[0]); return true;
    case GL_MAP_COLOR: b(s.transfer.map_color); return true;
    case GL_MAP_STENCIL: b(s.transfer.map_stencil); return true;
    case GL_INDEX_SHIFT: out.add(s.transfer.index_shift); return true;
    case GL_INDEX_OFFSET: out.add(s.transfer.index_offset); return true;
    case GL_RED_SCALE: out.add(s.transfer.scale[0]); return true;
    case GL_GREEN_SCALE: out.add(s.transfer.scale[1]); return true;
    case GL_BLUE_SCALE: out.add(s.transfer.scale[2]); return true;
    case GL_ALPHA_SCALE: out.add(s.transfer.scale[3]); return true;
    case GL_RED_BIAS: out.add(s.transfer.bias[0]); return true;
    case GL_GREEN_BIAS: out.add(s.transfer.bias[1]); return true;
    case GL_BLUE_BIAS: out.add(s.transfer.bias[2]); return true;
    case GL_ALPHA_BIAS: out.add(s.transfer.bias[3]); return true;
    case GL_DEPTH_SCALE: out.add(s.transfer.depth_scale); return true;
    case GL_DEPTH_BIAS: out.add(s.transfer.depth_bias); return true;
    case GL_MAX_PIXEL_MAP_TABLE: out.add(pixels::kMaxPixelMapTable); return true;
    case GL_PIXEL_MAP_I_TO_I_SIZE: out.add(static_cast<double>(ctx->index_to_index_map.size())); return true;
    case GL_PIXEL_MAP_S_TO_S_SIZE: out.add(static_cast<double>(s.transfer.stencil_map.size())); return true;
    case GL_PIXEL_MAP_I_TO_R_SIZE: case GL_PIXEL_MAP_I_TO_G_SIZE: case GL_PIXEL_MAP_I_TO_B_SIZE: case GL_PIXEL_MAP_I_TO_A_SIZE:
      out.add(static_cast<double>(s.transfer.index_maps[pname - GL_PIXEL_MAP_I_TO_R_SIZE].size()));
      return true;
    case GL_PIXEL_MAP_R_TO_R_SIZE: case GL_PIXEL_MAP_G_TO_G_SIZE: case GL_PIXEL_MAP_B_TO_B_SIZE: case GL_PIXEL_MAP_A_TO_A_SIZE:
      out.add(static_cast<double>(s.transfer.rgba_maps[pname - GL_PIXEL_MAP_R_TO_R_SIZE].size()));
      return true;
    case GL_MAX_EVAL_ORDER: out.add(kMaxEvalOrder); return true;
    case GL_RENDER_MODE: out.add(ctx->render_mode); return true;
    case GL_NAME_STACK_DEPTH: out.add(static_cast<double>(ctx->name_stack.size())); return true;
    case GL_MAX_NAME_STACK_DEPTH: out.add(64); return true;
    case GL_SELECTION_BUFFER_SIZE: out.add(ctx->select_size); return true;
    case GL_FEEDBACK_BUFFER_SIZE: out.add(ctx->feedback_size); return true;
    case GL_FEEDBACK_BUFFER_TYPE: out.add(ctx->feedback_type); return true;
    case GL_MAP1_GRID_DOMAIN: out.add(s.grid1_u1); out.add(s.grid1_u2); return true;
    case GL_MAP1_GRID_SEGMENTS: out.add(s.grid1_n); return true;
    case GL_MAP2_GRID_DOMAIN: out.add(s.grid2_u1); out.add(s.grid2_u2); out.add(s.grid2_v1); out.add(s.grid2_v2); return true;
    case GL_MAP2_GRID_SEGMENTS: out.add(s.grid2_un); out.add(s.grid2_vn); return true;
    case GL_ZOOM_Y: out.add(s.pixel_zoom[1]); return true;
    case GL_LIST_INDEX: out.add(ctx->list_index); return true;
    case GL_LIST_MODE: out.add(ctx->list_mode); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: out.add(static_cast<double>(ctx->client_attrib_stack.size())); return true;
    case GL_MAX_ELEMENTS_VERTICES: case GL_MAX_ELEMENTS_INDICES: out.add(1 << 20); return true;
    case GL_SUBPIXEL_BITS: out.add(8); return true;
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: out.add(8); return true;
    case GL_ALPHA_BITS: out.add((ctx->format == GL_RGB || ctx->format == 0x4) ? 0 : 8); return true;
    case GL_DEPTH_BITS: out.add(ctx->depth_bits > 0 ? 32 : 0); return true;
    case GL_STENCIL_BITS: out.add(ctx->stencil_bits > 0 ? 8 : 0); return true;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS: out.add(ctx->accum_bits > 0 ? 16 : 0); return true;
    case GL_INDEX_BITS: out.add(0); return true;
    case GL_RGBA_MODE: b(true); return true;
    case GL_INDEX_MODE: case GL_DOUBLEBUFFER: case GL_STEREO: b(false); return true;
    case GL_AUX_BUFFERS: out.add(0); return true;
    default:
      if (pname >= GL_LIGHT0 && pname < GL_LIGHT0 + kMaxLights) {
        b(s.light.lights[pname - GL_LIGHT0].enabled);
        return true;
      }
      if (pname >= GL_MAP1_COLOR_4 && pname <= GL_MAP1_VERTEX_4) {
        b(s.map1_on[pname - GL_MAP1_COLOR_4]);
        return true;
      }
      if (pname >= GL_MAP2_COLOR_4 && pname <= GL_MAP2_VERTEX_4) {
        b(s.map2_on[pname - GL_MAP2_COLOR_4]);
        return true;
      }
      return false;
  }
}

// The values as T, with §6.1.2's conversions.
template <class T>
void store(const Values& v, T* params) {
  for (int i = 0; i < v.n; ++i) {
    const double x = v.v[i];
    if constexpr (std::is_same_v<T, GLboolean>) {
      params[i] = x != 0.0 ? GL_TRUE : GL_FALSE;
    } else if constexpr (std::is_same_v<T, GLint>) {
      if (v.kind == Kind::Color) {
        // [-1, 1] -> [-2^31 + 1, 2^31 - 1] linearly (GL 1.5 §6.1.2).
        params[i] = static_cast<GLint>(std::llround(std::fmax(-1.0, std::fmin(1.0, x)) * 2147483647.0));
      } else {
        // Rounded and saturated (a huge float state is INT_MAX, NaN 0).
        params[i] = !(x == x) ? 0 : x >= 2147483647.0 ? 2147483647 : x <= -2147483648.0 ? -2147483647 - 1 : static_cast<GLint>(std::llround(x));
      }
    } else {
      params[i] = static_cast<T>(x);
    }
  }
}

template <class T>
void get(Context* ctx, GLenum pname, T* params) {
  Values v;
  if (!fill(ctx, pname, v)) return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a state ffraster can query");
  store(v, params);
}

// glGetLight (GL 1.5 §6.1.3): the position and spot direction in eye coordinates, as stored.
template <class T>
void get_light(Context* ctx, GLenum light, GLenum pname, T* params) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) return ctx->set_error(GL_INVALID_ENUM, token_name(light) + " is not a light");
  const LightSource& l = ctx->s.light.lights[light - GL_LIGHT0];
  Values v;
  auto vec = [&](const auto& x, int n, Kind k) { v.kind = k; for (int i = 0; i < n; ++i) v.add(x[i]); };
  switch (pname) {
    case GL_AMBIENT: vec(l.ambient, 4, Kind::Color); break;
    case GL_DIFFUSE: vec(l.diffuse, 4, Kind::Color); break;
    case GL_SPECULAR: vec(l.specular, 4, Kind::Color); break;
    case GL_POSITION: vec(l.position, 4, Kind::Number); break;
    case GL_SPOT_DIRECTION: vec(l.spot_direction, 3, Kind::Number); break;
    case GL_SPOT_EXPONENT: v.add(l.spot_exponent); break;
    case GL_SPOT_CUTOFF: v.add(l.spot_cutoff); break;
    case GL_CONSTANT_ATTENUATION: v.add(l.constant_attenuation); break;
    case GL_LINEAR_ATTENUATION: v.add(l.linear_attenuation); break;
    case GL_QUADRATIC_ATTENUATION: v.add(l.quadratic_attenuation); break;
    default: return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a light parameter");
  }
  store(v, params);
}

// glGetTexGen of the active unit.
template <class T>
void get_tex_gen(Context* ctx, GLenum coord, GLenum pname, T* params) {
  const int k = coord == GL_S ? 0 : coord == GL_T ? 1 : coord == GL_R ? 2 : coord == GL_Q ? 3 : -1;
  if (k < 0) return ctx->set_error(GL_INVALID_ENUM, token_name(coord) + " is not a texture coordinate");
  const UnitState& u = ctx->active();
  const std::size_t i = static_cast<std::size_t>(k);
  Values v;
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: v.add(u.texgen_mode[i]); break;
    case GL_OBJECT_PLANE: for (int c = 0; c < 4; ++c) v.add(u.texgen_planes.object_plane[i][c]); break;
    case GL_EYE_PLANE: for (int c = 0; c < 4; ++c) v.add(u.texgen_planes.eye_plane[i][c]); break;
    default: return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a texture generation parameter");
  }
  store(v, params);
}

// glGetMaterial: FRONT or BACK (one face's values).
template <class T>
void get_material(Context* ctx, GLenum face, GLenum pname, T* params) {
  if (face != GL_FRONT && face != GL_BACK) return ctx->set_error(GL_INVALID_ENUM, token_name(face) + " is not FRONT or BACK");
  const int f = face == GL_FRONT ? 0 : 1;
  const Material& m = ctx->s.light.material[static_cast<std::size_t>(f)];
  Values v;
  auto vec = [&](const glm::vec4& x) { v.kind = Kind::Color; for (int i = 0; i < 4; ++i) v.add(x[i]); };
  switch (pname) {
    case GL_AMBIENT: vec(m.ambient); break;
    case GL_DIFFUSE: vec(m.diffuse); break;
    case GL_SPECULAR: vec(m.specular); break;
    case GL_EMISSION: vec(m.emission); break;
    case GL_SHININESS: v.add(m.shininess); break;
    case GL_COLOR_INDEXES: for (GLint i : ctx->s.material_indexes[f]) v.add(i); break;
    default: return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a material parameter");
  }
  store(v, params);
}

}  // namespace

extern "C" {

void glGetBooleanv(GLenum pname, GLboolean* params) {
  FFR_ENTER_OUTSIDE(glGetBooleanv, pname, params);
  get(ctx, pname, params);
}
void glGetIntegerv(GLenum pname, GLint* params) {
  FFR_ENTER_OUTSIDE(glGetIntegerv, pname, params);
  get(ctx, pname, params);
}
void glGetFloatv(GLenum pname, GLfloat* params) {
  FFR_ENTER_OUTSIDE(glGetFloatv, pname, params);
  get(ctx, pname, params);
}
void glGetDoublev(GLenum pname, GLdouble* params) {
  FFR_ENTER_OUTSIDE(glGetDoublev, pname, params);
  get(ctx, pname, params);
}

void glGetClipPlane(GLenum plane, GLdouble* equation) {
  FFR_ENTER_OUTSIDE(glGetClipPlane, plane, equation);
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return ctx->set_error(GL_INVALID_ENUM, token_name(plane) + " is not a clip plane");
  const glm::dvec4& p = ctx->s.clip_planes[plane - GL_CLIP_PLANE0].plane;
  for (int i = 0; i < 4; ++i) equation[i] = p[i];
}

void glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  FFR_ENTER_OUTSIDE(glGetTexGendv, coord, pname, params);
  get_tex_gen(ctx, coord, pname, params);
}
void glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  FFR_ENTER_OUTSIDE(glGetTexGenfv, coord, pname, params);
  get_tex_gen(ctx, coord, pname, params);
}
void glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  FFR_ENTER_OUTSIDE(glGetTexGeniv, coord, pname, params);
  get_tex_gen(ctx, coord, pname, params);
}

void glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  FFR_ENTER_OUTSIDE(glGetLightfv, light, pname, params);
  get_light(ctx, light, pname, params);
}
void glGetLightiv(GLenum light, GLenum pname, GLint* params) {
  FFR_ENTER_OUTSIDE(glGetLightiv, light, pname, params);
  get_light(ctx, light, pname, params);
}
void glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  FFR_ENTER_OUTSIDE(glGetMaterialfv, face, pname, params);
  get_material(ctx, face, pname, params);
}
void glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  FFR_ENTER_OUTSIDE(glGetMaterialiv, face, pname, params);
  get_material(ctx, face, pname, params);
}

const GLubyte* glGetString(GLenum name) {
  FFR_ENTER_OUTSIDE_R(nullptr, glGetString, name);
  static thread_local std::string renderer;
  switch (name) {
    case GL_VENDOR: return reinterpret_cast<const GLubyte*>("ffraster");
    case GL_RENDERER:
      renderer = std::string("ffraster (") + ffr::name(resolve(Isa::Auto)) + ", 8-bit exact datapath)";
      return reinterpret_cast<const GLubyte*>(renderer.c_str());
    case GL_VERSION: return reinterpret_cast<const GLubyte*>("1.5 ffraster 0.1");
    case GL_EXTENSIONS: return reinterpret_cast<const GLubyte*>(kExtensions);
    default: ctx->set_error(GL_INVALID_ENUM, token_name(name) + " is not a string name"); return nullptr;
  }
}

void glReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid* data) {
  FFR_ENTER_OUTSIDE(glReadPixels, x, y, w, h, format, type, data);
  if (w < 0 || h < 0) return ctx->set_error(GL_INVALID_VALUE, "negative size");
  pixels::Type pt;
  if (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX) {
    if (!pixel_type(type, pt) || pixels::is_packed(pt)) return ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not a type for this format");
    if (format == GL_DEPTH_COMPONENT && ctx->depth_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no depth buffer");
    if (format == GL_STENCIL_INDEX && ctx->stencil_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no stencil buffer");
  } else {
    pixels::Format pf;
    if (!color_transfer(ctx, format, type, pf, pt)) return;
  }
  if (!data || w == 0 || h == 0 || !ctx->buffer) return;
  ctx->flush_pending();
  ctx->ensure_fb();
  ctx->end_frame();
  const pixels::Store st = store_of(ctx->c.pack);
  // Pixels outside the framebuffer are undefined in GL; ffraster leaves those bytes untouched by
  // reading only the part inside, one packed sub-rectangle per source row.
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = static_cast<int>(std::min<long long>(static_cast<long long>(x) + w, ctx->width));
  const int y1 = static_cast<int>(std::min<long long>(static_cast<long long>(y) + h, ctx->height));
  if (x0 >= x1 || y0 >= y1) return;
  const int cw = x1 - x0;
  // Pixel transfer (§4.3.2) on a copy of each row, when it changes anything.
  const pixels::PixelTransfer& tr = ctx->s.transfer;
  std::vector<Rgba8> colours;
  std::vector<std::uint32_t> depths;
  std::vector<std::uint8_t> stencils;
  std::vector<long long> indices;
  try {
    colours.resize(static_cast<std::size_t>(cw));
    depths.resize(static_cast<std::size_t>(cw));
    stencils.resize(static_cast<std::size_t>(cw));
    indices.resize(static_cast<std::size_t>(cw));
  } catch (const std::bad_alloc&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for the read");
  }
  const bool stencil_same = tr.index_shift == 0 && tr.index_offset == 0 && !tr.map_stencil;
  for (int yy = y0; yy < y1; ++yy) {
    pixels::Store row = st;
    row.skip_rows += yy - y;
    row.skip_pixels += x0 - x;
    row.row_length = st.row_length > 0 ? st.row_length : w;
    if (format == GL_DEPTH_COMPONENT) {
      std::copy_n(ctx->fb.depth_row(yy) + x0, cw, depths.begin());
      pixels::transfer_depths(tr, depths);
      pixels::pack_depth(pt, cw, 1, depths.data(), row, data);
    } else if (format == GL_STENCIL_INDEX) {
      const std::uint8_t* src = ctx->fb.stencil_row(yy) + x0;
      if (!stencil_same) {
        std::copy_n(src, cw, indices.begin());
        pixels::transfer_stencil(tr, indices, stencils.data());
        src = stencils.data();
      }
      pixels::pack_stencil(pt, cw, 1, src, row, data);
    } else {
      pixels::Format pf;
      color_transfer(ctx, format, type, pf, pt);
      std::copy_n(ctx->fb.color_row(yy) + x0, cw, colours.begin());
      pixels::transfer_colors(tr, colours);
      pixels::pack(pf, pt, cw, 1, colours.data(), row, data);
    }
  }
}

}  // extern "C"
