// scenes/scene_passes.cpp — the scene loader's passes section (scenes/README.md "passes"): raw
// GL state per draw call (texture units and environments, blending, depth, fog, alpha test,
// masks, scissor) and clear passes, each a complete DrawState validated by combiners/.
#include "scenes/scene_loader.h"

namespace ffr::scene_detail {

void Loader::passes(const Node& n) {
  const std::size_t count = n.expect_array(0, SIZE_MAX, "an array of passes");
  if (static_cast<std::int64_t>(count) > limits_.max_passes)
    n.fail("has " + std::to_string(count) + " passes, more than the limit of " + std::to_string(limits_.max_passes) +
           " (raise it with --limit passes=N)");
  for (std::size_t i = 0; i < count; ++i) scene_.passes.push_back(n[i].has("clear") ? clear_pass(n[i]) : pass(n[i]));
}

// {"clear": {"color": colour, "depth": number, "stencil": 0..255, "stencil_mask": 0..255,
// "color_mask": [4 booleans], "scissor": [x, y, w, h]}}: glClear of the buffers named (at least one
// of color, depth and stencil).
Pass Loader::clear_pass(const Node& n) {
  n.expect_object({"clear", "name", "description"}, "a clear pass");
  Pass p;
  p.label = n.pointer();
  if (auto v = n.find("name")) p.label += " (" + v->string() + ")";
  if (auto v = n.find("description")) v->string();
  const Node c = n.at("clear");
  c.expect_object({"color", "depth", "stencil", "stencil_mask", "color_mask", "scissor"}, "a clear");
  ClearPass cp;
  if (auto v = c.find("color")) cp.color = true, cp.color_value = read_rgba8(*v);
  if (auto v = c.find("depth")) cp.depth = true, cp.depth_value = v->number(0.0, 1.0);
  if (auto v = c.find("stencil")) cp.stencil = true, cp.stencil_value = static_cast<std::uint8_t>(v->integer(0, 255));
  if (auto v = c.find("stencil_mask")) cp.stencil_mask = static_cast<std::uint8_t>(v->integer(0, 255));
  if (!cp.color && !cp.depth && !cp.stencil) c.fail("a clear names \"color\", \"depth\", \"stencil\" or several");
  if (auto v = c.find("color_mask")) {
    v->expect_array(4, 4, "[red, green, blue, alpha] booleans");
    for (std::size_t i = 0; i < 4; ++i) cp.color_mask[i] = (*v)[i].boolean();
  }
  if (auto v = c.find("scissor")) cp.scissor = scissor(*v);
  p.clear = cp;
  return p;
}

std::array<int, 4> Loader::scissor(const Node& v) {
  v.expect_array(4, 4, "[x, y, width, height] in pixels (GL window coordinates, origin at the bottom left)");
  const std::int64_t side = limits_.max_framebuffer_side;
  return {v[0].int32(static_cast<int>(-side), static_cast<int>(side)), v[1].int32(static_cast<int>(-side), static_cast<int>(side)),
          v[2].int32(0, static_cast<int>(side)), v[3].int32(0, static_cast<int>(side))};
}

TexEnv Loader::env(const Node& n) {
  std::vector<std::string_view> keys = {"mode", "combine_rgb", "combine_alpha", "rgb_scale", "alpha_scale", "env_color"};
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 3; ++i) {
      keys.push_back(kSourceKeys[c][i]);
      keys.push_back(kSrcKeys[c][i]);
      keys.push_back(kOperandKeys[c][i]);
    }
  n.expect_object(keys, "a texture environment");
  TexEnv e;
  if (auto v = n.find("mode")) e.mode = read_name<TexEnvMode>(*v, "texture_env_mode");
  if (auto v = n.find("combine_rgb")) e.combine_rgb = read_name<CombineFunc>(*v, "combine_rgb");
  if (auto v = n.find("combine_alpha")) {
    e.combine_alpha = read_name<CombineFunc>(*v, "combine_alpha");
    if (is_dot3(e.combine_alpha))
      v->fail("combine_alpha cannot be \"" + v->string() + "\": DOT3 functions are for combine_rgb only (use dot3_rgba there to write alpha)");
  }
  for (int c = 0; c < 2; ++c) {
    for (int i = 0; i < 3; ++i) {
      auto a = n.find(kSourceKeys[c][i]);
      auto b = n.find(kSrcKeys[c][i]);
      if (a && b) b->fail(std::string(kSrcKeys[c][i]) + " and " + std::string(kSourceKeys[c][i]) + " are the same state; give one");
      if (auto v = a ? a : b) (c == 0 ? e.source_rgb : e.source_alpha)[i] = read_name<Source>(*v, kSourceKeys[c][i]);
      if (auto v = n.find(kOperandKeys[c][i])) {
        const Operand o = read_name<Operand>(*v, kOperandKeys[c][i]);
        if (c == 1 && o != Operand::SrcAlpha && o != Operand::OneMinusSrcAlpha)
          v->fail("an alpha operand must be src_alpha or one_minus_src_alpha, got \"" + v->string() + "\"");
        (c == 0 ? e.operand_rgb : e.operand_alpha)[i] = o;
      }
    }
  }
  auto scale = [&](const char* key, int& out) {
    if (auto v = n.find(key)) {
      if (!v->is_number()) v->fail("expected 1, 2 or 4, got " + v->describe());
      const double d = v->number();
      if (d != 1 && d != 2 && d != 4) v->fail(std::string(key) + " must be 1, 2 or 4, got " + v->json().dump());
      out = static_cast<int>(d);
    }
  };
  scale("rgb_scale", e.rgb_scale);
  scale("alpha_scale", e.alpha_scale);
  if (auto v = n.find("env_color")) e.env_color = read_rgba8(*v);
  return e;
}

BlendState Loader::blend(const Node& n) {
  n.expect_object({"src", "dst", "src_rgb", "dst_rgb", "src_alpha", "dst_alpha", "equation", "equation_rgb", "equation_alpha", "color"},
                  "blend state");
  BlendState b;
  b.enabled = true;
  auto factor = [&](std::string_view both, std::string_view rgb, std::string_view alpha, BlendFactor& out_rgb, BlendFactor& out_alpha, bool dst) {
    if (auto v = n.find(both)) {
      if (n.has(rgb) || n.has(alpha))
        v->fail(std::string(both) + " sets both " + std::string(rgb) + " and " + std::string(alpha) + "; give either it or them");
      out_rgb = out_alpha = read_name<BlendFactor>(*v, "blend factor");
      if (dst && out_rgb == BlendFactor::SrcAlphaSaturate) v->fail("src_alpha_saturate is a source factor only");
    }
    for (auto [key, out] : {std::pair{rgb, &out_rgb}, std::pair{alpha, &out_alpha}}) {
      if (auto v = n.find(key)) {
        *out = read_name<BlendFactor>(*v, "blend factor");
        if (dst && *out == BlendFactor::SrcAlphaSaturate) v->fail("src_alpha_saturate is a source factor only");
      }
    }
  };
  factor("src", "src_rgb", "src_alpha", b.src_rgb, b.src_alpha, false);
  factor("dst", "dst_rgb", "dst_alpha", b.dst_rgb, b.dst_alpha, true);
  if (auto v = n.find("equation")) {
    if (n.has("equation_rgb") || n.has("equation_alpha")) v->fail("equation sets both equation_rgb and equation_alpha; give either it or them");
    b.equation_rgb = b.equation_alpha = read_name<BlendEquation>(*v, "blend equation");
  }
  if (auto v = n.find("equation_rgb")) b.equation_rgb = read_name<BlendEquation>(*v, "blend equation");
  if (auto v = n.find("equation_alpha")) b.equation_alpha = read_name<BlendEquation>(*v, "blend equation");
  if (auto v = n.find("color")) b.color = read_rgba8(*v);
  return b;
}

DepthState Loader::depth(const Node& n) {
  n.expect_object({"test", "func", "mask", "range"}, "depth state");
  DepthState d;
  if (auto v = n.find("test")) d.test = v->boolean();
  if (auto v = n.find("func")) d.func = read_name<CompareFunc>(*v, "depth func");
  if (auto v = n.find("mask")) d.mask = v->boolean();
  if (auto v = n.find("range")) {
    const auto r = v->numbers(2, 0.0, 1.0);
    d.range_near = r[0];
    d.range_far = r[1];
  }
  return d;
}

namespace {

// Lighting colours are not clamped (GL keeps material and light colours as given).
glm::vec4 light_color(const Node& n) {
  const auto v = n.numbers_between(3, 4, -1e6, 1e6);
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), v.size() == 4 ? static_cast<float>(v[3]) : 1.0f};
}

Material material(const Node& n) {
  n.expect_object({"ambient", "diffuse", "specular", "emission", "shininess"}, "a material");
  Material m;
  if (auto v = n.find("ambient")) m.ambient = light_color(*v);
  if (auto v = n.find("diffuse")) m.diffuse = light_color(*v);
  if (auto v = n.find("specular")) m.specular = light_color(*v);
  if (auto v = n.find("emission")) m.emission = light_color(*v);
  if (auto v = n.find("shininess")) m.shininess = v->number_f(0.0, 128.0);
  return m;
}

LightSource light_source(const Node& n) {
  n.expect_object({"ambient", "diffuse", "specular", "position", "spot_direction", "spot_exponent", "spot_cutoff", "attenuation"},
                  "a light (position and spot direction in eye coordinates)");
  LightSource l;
  l.enabled = true;
  l.diffuse = l.specular = {0, 0, 0, 1};  // every light starts black here: no GL_LIGHT0 special case
  if (auto v = n.find("ambient")) l.ambient = light_color(*v);
  if (auto v = n.find("diffuse")) l.diffuse = light_color(*v);
  if (auto v = n.find("specular")) l.specular = light_color(*v);
  if (auto v = n.find("position")) {
    const auto p = v->numbers_between(4, 4, -1e30, 1e30);
    l.position = {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]), static_cast<float>(p[3])};
  }
  if (auto v = n.find("spot_direction")) l.spot_direction = read_vec3(*v, -1e30, 1e30);
  if (auto v = n.find("spot_exponent")) l.spot_exponent = v->number_f(0.0, 128.0);
  if (auto v = n.find("spot_cutoff")) {
    l.spot_cutoff = v->number_f(0.0, 180.0);
    if (l.spot_cutoff > 90.0f && l.spot_cutoff != 180.0f) v->fail("spot_cutoff must lie in [0, 90] or be 180");
  }
  if (auto v = n.find("attenuation")) {
    const auto k = v->numbers_between(3, 3, 0.0, 1e30);
    l.constant_attenuation = static_cast<float>(k[0]), l.linear_attenuation = static_cast<float>(k[1]);
    l.quadratic_attenuation = static_cast<float>(k[2]);
  }
  return l;
}

}  // namespace

// "lighting": GL's lighting state, enabled (GL 1.5 §2.14.1). Lights in the order they are summed
// (GL's: by light number), at most 8; both materials from "material", or each face its own.
LightingState Loader::lighting(const Node& n) {
  n.expect_object({"lights", "model_ambient", "local_viewer", "two_side", "color_control", "material", "front_material", "back_material",
                   "color_material"},
                  "lighting state");
  LightingState s;
  s.enabled = true;
  s.lights[0] = LightSource{};
  if (auto v = n.find("lights")) {
    const std::size_t nl = v->expect_array(0, kMaxLights, "an array of at most 8 lights");
    for (std::size_t i = 0; i < nl; ++i) s.lights[i] = light_source((*v)[i]);
  }
  if (auto v = n.find("model_ambient")) s.model_ambient = light_color(*v);
  if (auto v = n.find("local_viewer")) s.local_viewer = v->boolean();
  if (auto v = n.find("two_side")) s.two_side = v->boolean();
  if (auto v = n.find("color_control")) {
    const std::string c = v->string();
    if (c != "single_color" && c != "separate_specular_color") v->fail("color_control is \"single_color\" or \"separate_specular_color\"");
    s.separate_specular = c == "separate_specular_color";
  }
  if (auto v = n.find("material")) {
    if (n.find("front_material") || n.find("back_material")) v->fail("give \"material\" or \"front_material\"/\"back_material\", not both");
    s.material[0] = s.material[1] = material(*v);
  }
  if (auto v = n.find("front_material")) s.material[0] = material(*v);
  if (auto v = n.find("back_material")) s.material[1] = material(*v);
  if (auto v = n.find("color_material")) {
    v->expect_object({"face", "mode"}, "colour material (its presence enables it)");
    s.color_material = true;
    if (auto f = v->find("face")) s.color_material_face = read_name<MaterialFace>(*f, "color_material face");
    if (auto f = v->find("mode")) s.color_material_mode = read_name<ColorMaterialMode>(*f, "color_material mode");
  }
  return s;
}

Pass Loader::pass(const Node& n) {
  n.expect_object({"name", "description", "mesh", "color", "secondary_color", "normal", "color_sum", "shade_model", "modelview", "projection",
                   "viewport", "scissor", "cull_face", "front_face", "alpha_test", "fog", "color_mask", "depth", "blend", "lighting", "normalize",
                   "rescale_normal", "clip_planes", "polygon_offset", "polygon_mode", "polygon_stipple", "polygon_smooth", "primitive", "point", "line", "stencil",
                   "logic_op", "units"},
                  "a pass");
  Pass p;
  p.label = n.pointer();
  if (auto v = n.find("name")) p.label += " (" + v->string() + ")";
  if (auto v = n.find("description")) v->string();
  const Node mn = n.at("mesh");
  const std::string mesh_name = mn.reference(keys_of(scene_.meshes), "mesh");
  const MeshDef& md = scene_.meshes.at(mesh_name);
  DrawState& s = p.state;

  bool drop_colors = false;
  if (auto v = n.find("color")) {
    s.current_color = read_color(*v);
    drop_colors = !md.geometry->arrays.colors.empty();
  }
  if (auto v = n.find("secondary_color")) s.current_secondary_color = read_color(*v);
  if (auto v = n.find("normal")) s.current_normal = read_vec3(*v, -1e6, 1e6);
  if (auto v = n.find("color_sum")) s.fragment.color_sum = v->boolean();
  if (auto v = n.find("shade_model")) s.shade_model = read_name<ShadeModel>(*v, "shade_model");
  if (auto v = n.find("modelview")) s.modelview = read_matrix(*v);
  if (auto v = n.find("projection")) s.projection = read_matrix(*v);
  if (auto v = n.find("viewport")) {
    const Node& vp = *v;
    vp.expect_array(4, 4, "[x, y, width, height] in pixels (GL window coordinates, origin at the bottom left)");
    const std::int64_t side = limits_.max_framebuffer_side;
    s.viewport.x = vp[0].int32(static_cast<int>(-side), static_cast<int>(side));
    s.viewport.y = vp[1].int32(static_cast<int>(-side), static_cast<int>(side));
    s.viewport.width = vp[2].int32(1, static_cast<int>(side));
    s.viewport.height = vp[3].int32(1, static_cast<int>(side));
  }
  if (auto v = n.find("scissor")) {
    const auto sc = scissor(*v);
    s.scissor = {true, sc[0], sc[1], sc[2], sc[3]};
  }
  if (auto v = n.find("cull_face")) {
    if (v->is_bool()) {
      if (v->boolean()) v->fail("cull_face takes \"back\", \"front\", \"front_and_back\" or false");
    } else {
      s.cull.enabled = true;
      s.cull.mode = read_name<CullFace>(*v, "cull_face");
    }
  }
  if (auto v = n.find("front_face")) s.cull.front = read_name<FrontFace>(*v, "front_face");
  if (auto v = n.find("alpha_test")) {
    v->expect_object({"func", "ref"}, "alpha test state");
    s.fragment.alpha_test.enabled = true;
    if (auto f = v->find("func")) s.fragment.alpha_test.func = read_name<CompareFunc>(*f, "alpha func");
    if (auto f = v->find("ref")) s.fragment.alpha_test.ref = to_byte(f->number_f(0.0, 1.0));
  }
  if (auto v = n.find("fog")) {
    v->expect_object({"mode", "density", "start", "end", "color", "coord_src"}, "fog state");
    s.fragment.fog = true;
    if (auto f = v->find("mode")) s.fog.mode = read_name<FogMode>(*f, "fog mode");
    if (auto f = v->find("density")) s.fog.density = f->number_f(0.0, 1e6);
    if (auto f = v->find("start")) s.fog.start = f->number_f(-1e6, 1e6);
    if (auto f = v->find("end")) s.fog.end = f->number_f(-1e6, 1e6);
    if (auto f = v->find("color")) s.fragment.fog_color = read_rgba8(*f);
    if (auto f = v->find("coord_src")) s.fog.source = read_name<FogSource>(*f, "fog coord_src");
    if (s.fog.mode == FogMode::Linear && s.fog.start == s.fog.end)
      v->fail("linear fog needs start != end (GL leaves start == end undefined)");
    if (s.fog.source == FogSource::FogCoord && md.geometry->arrays.fog_coords.empty())
      v->fail("coord_src fog_coord needs \"fog_coords\" on mesh \"" + mesh_name + "\"");
  }
  if (auto v = n.find("color_mask")) {
    v->expect_array(4, 4, "[red, green, blue, alpha] booleans");
    for (std::size_t i = 0; i < 4; ++i) s.fragment.color_mask[i] = (*v)[i].boolean();
  }
  if (auto v = n.find("depth")) s.depth = depth(*v);
  if (auto v = n.find("blend")) s.fragment.blend = blend(*v);
  if (auto v = n.find("lighting")) s.lighting = lighting(*v);
  // The mesh's primitive, or the pass's reading of its indices: points and segments from any
  // indices without restarts, strips from any, triangles from a mesh of triangles.
  s.primitive = md.primitive;
  if (auto v = n.find("primitive")) {
    s.primitive = read_name<Primitive>(*v, "primitive");
    const std::size_t ni = md.geometry->indices.size();
    if (s.primitive == Primitive::Triangles && md.primitive != Primitive::Triangles)
      v->fail("a triangles pass needs a mesh of triangles; mesh \"" + mesh_name + "\" holds " + std::string(names::of(md.primitive)));
    if (md.restarts && s.primitive != Primitive::LineStrip)
      v->fail("mesh \"" + mesh_name + "\" has strip restarts (null indices), which only a line_strip pass reads");
    if (s.primitive == Primitive::Lines && ni % 2 != 0)
      v->fail("a lines pass takes two indices per segment; mesh \"" + mesh_name + "\" has " + std::to_string(ni));
  }
  if (auto v = n.find("line")) {
    v->expect_object({"width", "stipple", "provoking_vertex", "smooth"}, "line state (GL 1.5 §3.4)");
    if (auto f = v->find("width")) s.line.width = f->number_f(1e-30, 1e30);
    if (auto f = v->find("smooth")) s.line.smooth = f->boolean();
    if (auto f = v->find("stipple")) {
      f->expect_object({"pattern", "factor"}, "a line stipple (its presence enables GL_LINE_STIPPLE)");
      s.line.stipple.enabled = true;
      if (auto g = f->find("pattern")) s.line.stipple.pattern = static_cast<std::uint16_t>(g->integer(0, 0xFFFF));
      if (auto g = f->find("factor")) s.line.stipple.factor = g->int32(1, 256);
    }
    if (auto f = v->find("provoking_vertex")) {
      const std::string pv = f->string();
      if (pv != "first" && pv != "last") f->fail("provoking_vertex is \"first\" or \"last\"");
      s.line.first_vertex_provokes = pv == "first";
    }
  }
  if (auto v = n.find("point")) {
    v->expect_object({"size", "min_size", "max_size", "distance_attenuation", "fade_threshold", "smooth"},
                     "point state (GL 1.5 §3.3 and point parameters)");
    if (auto f = v->find("size")) s.point.size = f->number_f(1e-30, 1e30);
    if (auto f = v->find("smooth")) s.point.smooth = f->boolean();
    if (auto f = v->find("min_size")) s.point.min_size = f->number_f(0.0, 1e30);
    if (auto f = v->find("max_size")) s.point.max_size = f->number_f(0.0, 1e30);
    if (auto f = v->find("distance_attenuation")) {
      const auto a = f->numbers_between(3, 3, -1e30, 1e30);
      s.point.attenuation = {static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2])};
    }
    if (auto f = v->find("fade_threshold")) s.point.fade_threshold = f->number_f(0.0, 1e30);
  }
  if (auto v = n.find("stencil")) {
    v->expect_object({"func", "ref", "value_mask", "write_mask", "fail", "depth_fail", "depth_pass"},
                     "the stencil test (its presence enables GL_STENCIL_TEST)");
    StencilState& st = s.stencil;
    st.test = true;
    if (auto f = v->find("func")) st.func = read_name<CompareFunc>(*f, "stencil func");
    if (auto f = v->find("ref")) st.ref = f->int32(-1000000, 1000000);
    if (auto f = v->find("value_mask")) st.value_mask = static_cast<std::uint8_t>(f->integer(0, 255));
    if (auto f = v->find("write_mask")) st.write_mask = static_cast<std::uint8_t>(f->integer(0, 255));
    if (auto f = v->find("fail")) st.fail = read_name<StencilOp>(*f, "stencil fail");
    if (auto f = v->find("depth_fail")) st.depth_fail = read_name<StencilOp>(*f, "stencil depth_fail");
    if (auto f = v->find("depth_pass")) st.depth_pass = read_name<StencilOp>(*f, "stencil depth_pass");
  }
  if (auto v = n.find("logic_op")) {
    s.fragment.logic_op_enabled = true;
    s.fragment.logic_op = read_name<LogicOp>(*v, "logic_op");
  }
  if (auto v = n.find("polygon_mode")) {
    v->expect_array(2, 2, "[front, back], each \"fill\", \"line\" or \"point\"");
    for (std::size_t i = 0; i < 2; ++i) {
      const Node m = (*v)[i];
      const std::string name = m.string();
      if (name != "fill" && name != "line" && name != "point") m.fail("a polygon mode is \"fill\", \"line\" or \"point\"");
      s.polygon_mode[i] = name == "fill" ? PolygonMode::Fill : name == "line" ? PolygonMode::Line : PolygonMode::Point;
    }
  }
  if (auto v = n.find("polygon_smooth")) s.polygon_smooth = v->boolean();
  if (auto v = n.find("polygon_stipple")) {
    v->expect_array(32, 32, "32 rows bottom first, each an integer whose bit x is column x (GL_POLYGON_STIPPLE on)");
    s.polygon_stipple = true;
    for (std::size_t i = 0; i < 32; ++i) s.stipple[i] = static_cast<std::uint32_t>((*v)[i].integer(0, 0xFFFFFFFFll));
  }
  if (auto v = n.find("polygon_offset")) {
    v->expect_object({"factor", "units", "fill", "line", "point"},
                     "polygon offset (its presence enables GL_POLYGON_OFFSET_FILL, unless \"fill\" is false)");
    s.polygon_offset_fill = true;
    if (auto f = v->find("fill")) s.polygon_offset_fill = f->boolean();
    if (auto f = v->find("line")) s.polygon_offset_line = f->boolean();
    if (auto f = v->find("point")) s.polygon_offset_point = f->boolean();
    if (auto f = v->find("factor")) s.polygon_offset_factor = f->number_f(-1e30, 1e30);
    if (auto f = v->find("units")) s.polygon_offset_units = f->number_f(-1e30, 1e30);
  }
  if (auto v = n.find("clip_planes")) {
    const std::size_t np = v->expect_array(0, kMaxClipPlanes, "an array of at most 6 clip planes, each [a, b, c, d] (eye coordinates) or null");
    for (std::size_t i = 0; i < np; ++i) {
      const Node pl = (*v)[i];
      if (pl.is_null()) continue;
      const auto q = pl.numbers_between(4, 4, -1e300, 1e300);
      s.clip_planes[i] = {true, glm::dvec4(q[0], q[1], q[2], q[3])};
    }
  }
  if (auto v = n.find("normalize")) s.lighting.normalize = v->boolean();
  if (auto v = n.find("rescale_normal")) s.lighting.rescale_normal = v->boolean();

  std::array<int, kMaxTextureUnits> set_for_unit{};
  for (int u = 0; u < kMaxTextureUnits; ++u) set_for_unit[u] = u;
  if (auto us = n.find("units")) {
    const std::size_t nu = us->expect_array(0, kMaxTextureUnits, "an array of at most 8 texture units");
    for (std::size_t u = 0; u < nu; ++u) unit((*us)[u], static_cast<int>(u), p, md, set_for_unit[u]);
  }

  // Share the mesh's arrays unless this pass reads them differently.
  bool remap = drop_colors;
  for (int u = 0; u < kMaxTextureUnits; ++u) remap |= set_for_unit[u] != u;
  if (remap) {
    auto g = std::make_shared<Geometry>(*md.geometry);
    if (drop_colors) g->arrays.colors.clear();
    for (int u = 0; u < kMaxTextureUnits; ++u) g->arrays.texcoords[u] = md.geometry->arrays.texcoords[set_for_unit[u]];
    p.geometry = std::move(g);
  } else {
    p.geometry = md.geometry;
  }
  p.bind_textures();
  if (std::string why = validate(s.fragment); !why.empty()) n.fail("invalid GL state: " + why);
  return p;
}

void Loader::unit(const Node& n, int u, Pass& p, const MeshDef& md, int& set) {
  if (n.is_null()) return;  // null: a disabled unit, like {}
  std::vector<std::string_view> keys = {"texture", "env", "texcoord_set", "texcoord", "texture_matrix", "texgen"};
  keys.insert(keys.end(), std::begin(kSamplerKeys), std::end(kSamplerKeys));
  n.expect_object(keys, "a texture unit");
  TextureUnit& tu = p.state.fragment.units[u];
  if (auto v = n.find("texture")) {
    const std::string name = v->reference(keys_of(scene_.textures), "texture");
    const TextureDef& td = scene_.textures.at(name);
    p.textures[u] = td.texture;
    p.texture_names[u] = name;
    tu.enabled = true;
    tu.format = td.texture->format();
    p.state.samplers[u] = sampler(n, td.sampler);
  } else {
    for (std::string_view k : kSamplerKeys)
      if (auto v = n.find(k)) v->fail(std::string(k) + " needs a \"texture\" on this unit");
  }
  if (auto v = n.find("env")) tu.env = env(*v);
  if (auto v = n.find("texcoord_set")) {
    set = v->int32(0, kMaxTextureUnits - 1);
    if (md.geometry->arrays.texcoords[set].empty())
      v->fail("mesh has no texture coordinate set " + std::to_string(set));
  }
  if (auto v = n.find("texture_matrix")) p.state.texture_matrix[u] = read_matrix(*v);
  if (auto v = n.find("texgen")) {
    v->expect_object({"s", "t", "r", "q"}, "texture coordinate generation: {\"s\": {\"mode\": ..., \"plane\": [a, b, c, d]}, ...}");
    static constexpr const char* kCoord[] = {"s", "t", "r", "q"};
    TexGenState& g = p.state.texgen[u];
    for (int k = 0; k < 4; ++k) {
      const auto c = v->find(kCoord[k]);
      if (!c) continue;
      c->expect_object({"mode", "plane"}, "one coordinate's generation");
      const TexGenMode m = read_name<TexGenMode>(c->at("mode"), "texgen mode");
      if ((m == TexGenMode::SphereMap && k > 1) || ((m == TexGenMode::ReflectionMap || m == TexGenMode::NormalMap) && k > 2))
        c->fail(std::string(names::of(m)) + " cannot generate " + kCoord[k]);
      g.mode[static_cast<std::size_t>(k)] = m;
      if (auto pl = c->find("plane")) {
        if (m != TexGenMode::ObjectLinear && m != TexGenMode::EyeLinear) pl->fail("only object_linear and eye_linear take a plane");
        const auto q = pl->numbers_between(4, 4, -1e30, 1e30);
        const glm::vec4 plane(static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2]), static_cast<float>(q[3]));
        (m == TexGenMode::ObjectLinear ? g.object_plane : g.eye_plane)[static_cast<std::size_t>(k)] = plane;
      }
    }
  }
  if (auto v = n.find("texcoord")) {
    const auto c = v->numbers_between(2, 4, -1e30, 1e30);
    p.state.current_texcoord[u] = glm::vec4(static_cast<float>(c[0]), static_cast<float>(c[1]), c.size() > 2 ? static_cast<float>(c[2]) : 0.0f,
                                            c.size() > 3 ? static_cast<float>(c[3]) : 1.0f);
  }
}

}  // namespace ffr::scene_detail
