// gl/capture.cpp — a frame of GL calls as a scene file (see capture.h).
#include "gl/capture.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "scenes/image_io.h"
#include "scenes/scene_names.h"

namespace ffr::gl {
namespace {

using nlohmann::ordered_json;

std::atomic<int> g_frame{0};  // frames are numbered across the process's contexts

double unit(std::uint8_t k) { return k / 255.0; }  // reads back as exactly k (round(255 · k/255))
ordered_json rgba(Rgba8 c) { return {unit(c.r), unit(c.g), unit(c.b), unit(c.a)}; }
// A float as JSON: the double it widens to, printed so that it reads back to the same double.
double num(float f) { return static_cast<double>(f); }

ordered_json matrix(const glm::mat4& m) {
  ordered_json a = ordered_json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a.push_back(num(m[c][r]));
  return a;
}

template <class E>
std::string nm(E v) {
  return std::string(names::of(v));
}

// Colours in [0, 1] as the scene format requires: raster clamps vertex colours to [0, 1] (NaN
// to 0) at the vertex, so writing the clamped value changes no byte.
double colour01(float v) { return v > 0.0f ? (v < 1.0f ? num(v) : 1.0) : 0.0; }

// Scene files hold colour images only: a depth level becomes the 8-bit luminance sample() returns
// for it without comparison (round(255·d / (2^32 − 1)), ties to even).
TexImage depth_as_luminance(const TexImage& img) {
  TexImage out{img.width, img.height, {}};
  out.texels.reserve(img.depth_texels.size());
  for (const std::uint32_t d : img.depth_texels) {
    const auto v = static_cast<std::uint8_t>(std::nearbyint(static_cast<double>(d) / 16843009.0));
    out.texels.push_back({v, v, v, 255});
  }
  return out;
}

struct Writer {
  std::string dir, stem;
  std::vector<std::string> notes;
  ordered_json textures = ordered_json::object();
  std::map<const Texture*, std::string> texture_names;

  void note(const std::string& s) {
    for (const auto& n : notes)
      if (n == s) return;
    notes.push_back(s);
  }

  std::string texture(const Texture& t) {
    if (auto it = texture_names.find(&t); it != texture_names.end()) return it->second;
    const std::string id = "tex" + std::to_string(texture_names.size());
    texture_names[&t] = id;
    ordered_json def;
    def["format"] = nm(t.format());
    auto level_files = [&](int face) {
      ordered_json files = ordered_json::array();
      for (int l = 0; l < t.level_count(face); ++l) {
        std::string file = stem + "_" + id + (t.face_count() > 1 ? "_face" + std::to_string(face) : "") + "_level" + std::to_string(l) + ".png";
        write_png((std::filesystem::path(dir) / file).string(), image_from_teximage(t.is_depth() ? depth_as_luminance(t.level(l, face)) : t.level(l, face)));
        files.push_back(file);
      }
      return files;
    };
    if (t.target() == TextureTarget::CubeMap) {
      ordered_json faces = ordered_json::array();
      for (int f = 0; f < 6; ++f) faces.push_back(level_files(f));
      def["faces"] = faces;
    } else {
      def["levels"] = level_files(0);
    }
    for (int f = 0; f < t.face_count(); ++f)
      for (int l = 0; l < t.level_count(f); ++l)
        if (t.level(l, f).border_axes != 0)
          note("scene files hold no texture borders: a level's border texels are left out, and the replay reads "
               "TEXTURE_BORDER_COLOR where GL reads them");
    if (t.is_depth())
      note("scene files hold no depth textures: a depth texture is written as its values rounded to 8-bit luminance, which the replay "
           "samples as a luminance texture (no DEPTH_TEXTURE_MODE, no comparison)");
    if (t.target() == TextureTarget::Texture1D)
      note("a 1D texture is written as a 2D image of height 1, which the replay samples at the draw's t (GL ignores t)");
    if (t.target() == TextureTarget::Texture3D)
      note("scene files hold no 3D textures: a 3D texture is written as its first slice (r = 0) as a 2D image, which the replay "
           "samples in s and t alone");
    textures[id] = def;
    return id;
  }

  ordered_json sampler_keys(const SamplerState& s, ordered_json& unit) {
    unit["min_filter"] = nm(s.min_filter);
    unit["mag_filter"] = nm(s.mag_filter);
    unit["wrap_s"] = nm(s.wrap_s);
    unit["wrap_t"] = nm(s.wrap_t);
    unit["wrap_r"] = nm(s.wrap_r);
    unit["border_color"] = rgba(s.border_color);
    auto lod = [&](float v, const char* key) {
      if (!(v >= -1000.0f && v <= 1000.0f)) note(std::string(key) + " outside [-1000, 1000] is written clamped");
      return num(std::fmax(-1000.0f, std::fmin(1000.0f, v)));
    };
    unit["min_lod"] = lod(s.min_lod, "min_lod");
    unit["max_lod"] = lod(s.max_lod, "max_lod");
    unit["base_level"] = std::min(s.base_level, 1000);
    unit["max_level"] = std::min(s.max_level, 1000);
    // raster clamps the bias sum to ±MAX_TEXTURE_LOD_BIAS: the clamped sum is the same bias.
    unit["lod_bias"] = num(std::fmax(-kMaxTextureLodBias, std::fmin(kMaxTextureLodBias, s.lod_bias)));
    return unit;
  }

  ordered_json mesh(const PendingDraw& d, std::array<int, kMaxTextureUnits>& set_of_unit) {
    const VertexArrays& v = d.vertices;
    ordered_json m;
    ordered_json pos = ordered_json::array();
    bool non_finite = false;
    for (const glm::vec4& p : v.positions) {
      ordered_json a = ordered_json::array();
      for (int k = 0; k < 4; ++k) {
        float c = p[k];
        if (!std::isfinite(c) || std::fabs(c) > 1e30f) non_finite = true, c = 0.0f;
        a.push_back(num(c));
      }
      pos.push_back(a);
    }
    if (non_finite) note("a vertex coordinate that is not finite (or beyond 1e30) is written as 0; the replay may differ there");
    m["positions"] = pos;
    auto colours = [&](const std::vector<glm::vec4>& cs) {
      ordered_json a = ordered_json::array();
      for (const glm::vec4& c : cs) a.push_back({colour01(c.r), colour01(c.g), colour01(c.b), colour01(c.a)});
      return a;
    };
    if (!v.materials.empty())
      note("materials changed between glBegin and glEnd, which scene files do not hold: the replay lights the primitive with the "
           "material at glEnd");
    if (!v.colors.empty()) m["colors"] = colours(v.colors);
    if (!v.secondary_colors.empty()) m["secondary_colors"] = colours(v.secondary_colors);
    if (!v.normals.empty()) {
      ordered_json a = ordered_json::array();
      bool beyond = false;
      for (const glm::vec3& n : v.normals) {
        ordered_json c = ordered_json::array();
        for (int k = 0; k < 3; ++k) {
          float x = n[k];
          if (!(std::fabs(x) <= 1e6f)) beyond = true, x = 0.0f;
          c.push_back(num(x));
        }
        a.push_back(c);
      }
      if (beyond) note("a normal component that is not finite (or beyond 1e6) is written as 0; the replay may differ there");
      m["normals"] = a;
    }
    if (d.state.lighting.enabled && d.state.lighting.color_material) {
      bool outside = false;
      for (const glm::vec4& c : v.colors)
        for (int k = 0; k < 4; ++k) outside |= !(c[k] >= 0.0f && c[k] <= 1.0f);
      if (outside) note("colour material reads a vertex colour outside [0, 1], which scene files clamp; the replay may differ there");
    }
    ordered_json sets = ordered_json::array();
    set_of_unit.fill(-1);
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      if (v.texcoords[u].empty()) continue;
      ordered_json set = ordered_json::array();
      for (const glm::vec4& t : v.texcoords[u]) {
        ordered_json a = ordered_json::array();
        for (int k = 0; k < 4; ++k) a.push_back(std::isfinite(t[k]) && std::fabs(t[k]) <= 1e30f ? num(t[k]) : 0.0);
        set.push_back(a);
      }
      set_of_unit[u] = static_cast<int>(sets.size());
      sets.push_back(set);
    }
    if (!sets.empty()) m["texcoords"] = sets;
    if (!v.fog_coords.empty()) {
      ordered_json f = ordered_json::array();
      for (float c : v.fog_coords) f.push_back(std::isfinite(c) && std::fabs(c) <= 1e30f ? num(c) : 0.0);
      m["fog_coords"] = f;
    }
    // How the indices group; a strip's restarts are nulls.
    const Primitive prim = d.state.primitive;
    if (prim != Primitive::Triangles)
      m["primitive"] = prim == Primitive::Points ? "points" : prim == Primitive::Lines ? "lines" : "line_strip";
    ordered_json ix = ordered_json::array();
    for (const std::uint32_t i : d.indices) {
      if (i == kPrimitiveRestart) ix.push_back(nullptr);
      else ix.push_back(i);
    }
    m["indices"] = std::move(ix);
    if (!v.edge_masks.empty()) m["edge_masks"] = v.edge_masks;
    return m;
  }

  ordered_json pass(const PendingDraw& d, const std::string& mesh_name, const std::array<int, kMaxTextureUnits>& set_of_unit) {
    const DrawState& s = d.state;
    const FragmentState& f = s.fragment;
    ordered_json p;
    p["name"] = "GL call " + std::to_string(d.call) + " " + d.entry;
    p["mesh"] = mesh_name;
    p["secondary_color"] = {colour01(s.current_secondary_color.r), colour01(s.current_secondary_color.g),
                            colour01(s.current_secondary_color.b), colour01(s.current_secondary_color.a)};
    p["color_sum"] = f.color_sum;
    p["shade_model"] = s.shade_model == ShadeModel::Flat ? "flat" : "smooth";
    p["modelview"] = matrix(s.modelview);
    p["projection"] = matrix(s.projection);
    p["viewport"] = {s.viewport.x, s.viewport.y, s.viewport.width, s.viewport.height};
    if (s.scissor.enabled) p["scissor"] = {s.scissor.x, s.scissor.y, s.scissor.width, s.scissor.height};
    if (s.cull.enabled) p["cull_face"] = nm(s.cull.mode);
    else p["cull_face"] = false;
    p["front_face"] = nm(s.cull.front);
    if (f.alpha_test.enabled) p["alpha_test"] = {{"func", nm(f.alpha_test.func)}, {"ref", unit(f.alpha_test.ref)}};
    if (f.fog) {
      if (s.fog.mode == FogMode::Linear && s.fog.start == s.fog.end) note("linear fog with start == end cannot be written (scene files refuse it); fog is dropped");
      else if (!(std::fabs(s.fog.density) <= 1e6f && std::fabs(s.fog.start) <= 1e6f && std::fabs(s.fog.end) <= 1e6f))
        note("a fog parameter beyond 1e6 cannot be written; fog is dropped");
      else
        p["fog"] = {{"mode", nm(s.fog.mode)}, {"density", num(s.fog.density)}, {"start", num(s.fog.start)}, {"end", num(s.fog.end)},
                    {"color", rgba(f.fog_color)}, {"coord_src", s.fog.source == FogSource::FogCoord ? "fog_coord" : "fragment_depth"}};
    }
    p["color_mask"] = f.color_mask;
    p["depth"] = {{"test", s.depth.test}, {"func", nm(s.depth.func)}, {"mask", s.depth.mask}, {"range", {s.depth.range_near, s.depth.range_far}}};
    if (f.blend.enabled) {
      const BlendState& b = f.blend;
      p["blend"] = {{"src_rgb", nm(b.src_rgb)}, {"dst_rgb", nm(b.dst_rgb)}, {"src_alpha", nm(b.src_alpha)}, {"dst_alpha", nm(b.dst_alpha)},
                    {"equation_rgb", nm(b.equation_rgb)}, {"equation_alpha", nm(b.equation_alpha)}, {"color", rgba(b.color)}};
    }
    ordered_json units = ordered_json::array();
    int last = -1;
    for (int u = 0; u < kMaxTextureUnits; ++u)
      if (f.units[u].enabled && s.textures[u]) last = u;
    for (int u = 0; u <= last; ++u) {
      if (!f.units[u].enabled || !s.textures[u]) {
        units.push_back(nullptr);
        continue;
      }
      ordered_json un;
      un["texture"] = texture(*s.textures[u]);
      const TexEnv& e = f.units[u].env;
      ordered_json env;
      env["mode"] = nm(e.mode);
      env["combine_rgb"] = nm(e.combine_rgb);
      env["combine_alpha"] = nm(e.combine_alpha);
      static constexpr const char* kSrc[2][3] = {{"source0_rgb", "source1_rgb", "source2_rgb"}, {"source0_alpha", "source1_alpha", "source2_alpha"}};
      static constexpr const char* kOp[2][3] = {{"operand0_rgb", "operand1_rgb", "operand2_rgb"}, {"operand0_alpha", "operand1_alpha", "operand2_alpha"}};
      for (int i = 0; i < 3; ++i) {
        env[kSrc[0][i]] = nm(e.source_rgb[i]);
        env[kOp[0][i]] = nm(e.operand_rgb[i]);
        env[kSrc[1][i]] = nm(e.source_alpha[i]);
        env[kOp[1][i]] = nm(e.operand_alpha[i]);
      }
      env["rgb_scale"] = e.rgb_scale;
      env["alpha_scale"] = e.alpha_scale;
      env["env_color"] = rgba(e.env_color);
      un["env"] = env;
      if (set_of_unit[u] >= 0) un["texcoord_set"] = set_of_unit[u];
      const glm::vec4 tc = s.current_texcoord[u];
      un["texcoord"] = {num(tc[0]), num(tc[1]), num(tc[2]), num(tc[3])};
      if (s.texture_matrix[u] != glm::mat4(1.0f)) un["texture_matrix"] = matrix(s.texture_matrix[u]);
      if (s.texgen[u].any()) {
        ordered_json g;
        static constexpr const char* kCoord[] = {"s", "t", "r", "q"};
        for (int k = 0; k < 4; ++k) {
          const TexGenMode m = s.texgen[u].mode[static_cast<std::size_t>(k)];
          if (m == TexGenMode::Off) continue;
          ordered_json c;
          c["mode"] = std::string(names::of(m));
          if (m == TexGenMode::ObjectLinear || m == TexGenMode::EyeLinear) {
            const glm::vec4 pl = (m == TexGenMode::ObjectLinear ? s.texgen[u].object_plane : s.texgen[u].eye_plane)[static_cast<std::size_t>(k)];
            ordered_json a = ordered_json::array();
            for (int i = 0; i < 4; ++i) {
              float x = pl[i];
              if (!(std::fabs(x) <= 1e30f)) note("a texgen plane coefficient beyond 1e30 is written as 0; the replay may differ"), x = 0.0f;
              a.push_back(num(x));
            }
            c["plane"] = a;
          }
          g[kCoord[k]] = c;
        }
        un["texgen"] = g;
      }
      sampler_keys(s.samplers[u], un);
      units.push_back(un);
    }
    if (s.lighting.enabled) p["lighting"] = lighting(s.lighting);
    if (s.primitive == Primitive::Lines || s.primitive == Primitive::LineStrip) {
      const LineState& l = s.line;
      if (!(l.width <= 1e30f)) note("a line width beyond 1e30 cannot be written; the lines are written with width 1");
      ordered_json line = ordered_json::object();
      if (l.width <= 1e30f) line["width"] = num(l.width);
      if (l.stipple.enabled) line["stipple"] = {{"pattern", l.stipple.pattern}, {"factor", l.stipple.factor}};
      if (l.first_vertex_provokes) line["provoking_vertex"] = "first";
      if (l.smooth) line["smooth"] = true;
      p["line"] = line;
    }
    if (s.primitive == Primitive::Points) {
      const PointState& pt = s.point;
      const bool ok = pt.size <= 1e30f && pt.min_size <= 1e30f && pt.max_size <= 1e30f && pt.fade_threshold <= 1e30f &&
                      std::fabs(pt.attenuation[0]) <= 1e30f && std::fabs(pt.attenuation[1]) <= 1e30f && std::fabs(pt.attenuation[2]) <= 1e30f;
      if (!ok) note("a point parameter beyond 1e30 cannot be written; the points are written with GL's defaults");
      else
        p["point"] = {{"size", num(pt.size)},
                      {"min_size", num(pt.min_size)},
                      {"max_size", num(pt.max_size)},
                      {"distance_attenuation", {num(pt.attenuation[0]), num(pt.attenuation[1]), num(pt.attenuation[2])}},
                      {"fade_threshold", num(pt.fade_threshold)}};
      if (pt.smooth) p["point"]["smooth"] = true;
    }
    if (s.polygon_offset_fill || s.polygon_offset_line || s.polygon_offset_point) {
      const bool ok = std::fabs(s.polygon_offset_factor) <= 1e30f && std::fabs(s.polygon_offset_units) <= 1e30f;
      if (!ok) {
        note("a polygon offset beyond 1e30 cannot be written; the offset is dropped");
      } else {
        ordered_json o = {{"factor", num(s.polygon_offset_factor)}, {"units", num(s.polygon_offset_units)}};
        if (!s.polygon_offset_fill) o["fill"] = false;
        if (s.polygon_offset_line) o["line"] = true;
        if (s.polygon_offset_point) o["point"] = true;
        p["polygon_offset"] = o;
      }
    }
    if (s.primitive == Primitive::Triangles && (s.polygon_mode[0] != PolygonMode::Fill || s.polygon_mode[1] != PolygonMode::Fill)) {
      const auto name = [](PolygonMode m) { return m == PolygonMode::Fill ? "fill" : m == PolygonMode::Line ? "line" : "point"; };
      p["polygon_mode"] = {name(s.polygon_mode[0]), name(s.polygon_mode[1])};
      // The outlines' lines and points take the line and point state.
      const LineState& l = s.line;
      ordered_json line = ordered_json::object();
      if (l.width <= 1e30f) line["width"] = num(l.width);
      if (l.stipple.enabled) line["stipple"] = {{"pattern", l.stipple.pattern}, {"factor", l.stipple.factor}};
      if (l.smooth) line["smooth"] = true;
      p["line"] = line;
      const PointState& pt = s.point;
      if (pt.size <= 1e30f && pt.min_size <= 1e30f && pt.max_size <= 1e30f && std::fabs(pt.attenuation[0]) <= 1e30f &&
          std::fabs(pt.attenuation[1]) <= 1e30f && std::fabs(pt.attenuation[2]) <= 1e30f)
        p["point"] = {{"size", num(pt.size)},
                      {"min_size", num(pt.min_size)},
                      {"max_size", num(pt.max_size)},
                      {"distance_attenuation", {num(pt.attenuation[0]), num(pt.attenuation[1]), num(pt.attenuation[2])}},
                      {"fade_threshold", num(pt.fade_threshold)}};
      else note("a point parameter beyond 1e30 cannot be written; the outline's points are written with GL's defaults");
      if (pt.smooth) p["point"]["smooth"] = true;
    }
    if (s.primitive == Primitive::Triangles && s.polygon_smooth) p["polygon_smooth"] = true;
    if (s.polygon_stipple) p["polygon_stipple"] = s.stipple;
    if (s.fragment.logic_op_enabled) p["logic_op"] = std::string(names::of(s.fragment.logic_op));
    if (s.stencil.test) {
      const StencilState& st = s.stencil;
      p["stencil"] = {{"func", std::string(names::of(st.func))},
                      {"ref", st.ref},
                      {"value_mask", st.value_mask},
                      {"write_mask", st.write_mask},
                      {"fail", std::string(names::of(st.fail))},
                      {"depth_fail", std::string(names::of(st.depth_fail))},
                      {"depth_pass", std::string(names::of(st.depth_pass))}};
    }
    int last_plane = -1;
    for (int i = 0; i < kMaxClipPlanes; ++i)
      if (s.clip_planes[i].enabled) last_plane = i;
    if (last_plane >= 0) {
      ordered_json planes = ordered_json::array();
      for (int i = 0; i <= last_plane; ++i) {
        if (!s.clip_planes[i].enabled) {
          planes.push_back(nullptr);
          continue;
        }
        ordered_json q = ordered_json::array();
        for (int k = 0; k < 4; ++k) {
          double x = s.clip_planes[i].plane[k];
          if (!(std::fabs(x) <= 1e300)) note("a clip plane coefficient that is not finite is written as 0; the replay may differ"), x = 0.0;
          q.push_back(x);
        }
        planes.push_back(q);
      }
      p["clip_planes"] = planes;
    }
    if (s.lighting.normalize) p["normalize"] = true;
    if (s.lighting.rescale_normal) p["rescale_normal"] = true;
    if (!units.empty()) p["units"] = units;
    return p;
  }

  ordered_json light_colour(const glm::vec4& c) {
    ordered_json a = ordered_json::array();
    for (int k = 0; k < 4; ++k) {
      float x = c[k];
      if (!(std::fabs(x) <= 1e6f)) note("a lighting colour beyond 1e6 is written as 0; the replay may differ"), x = 0.0f;
      a.push_back(num(x));
    }
    return a;
  }

  ordered_json lighting(const LightingState& l) {
    ordered_json o;
    ordered_json lights = ordered_json::array();
    for (const LightSource& s : l.lights) {
      if (!s.enabled) continue;
      ordered_json j;
      j["ambient"] = light_colour(s.ambient);
      j["diffuse"] = light_colour(s.diffuse);
      j["specular"] = light_colour(s.specular);
      ordered_json pos = ordered_json::array(), dir = ordered_json::array();
      bool beyond = false;
      for (int k = 0; k < 4; ++k) {
        float x = s.position[k];
        if (!(std::fabs(x) <= 1e30f)) beyond = true, x = 0.0f;
        pos.push_back(num(x));
      }
      for (int k = 0; k < 3; ++k) {
        float x = s.spot_direction[k];
        if (!(std::fabs(x) <= 1e30f)) beyond = true, x = 0.0f;
        dir.push_back(num(x));
      }
      if (beyond) note("a light position or spot direction beyond 1e30 is written as 0; the replay may differ");
      j["position"] = pos;
      j["spot_direction"] = dir;
      j["spot_exponent"] = num(s.spot_exponent);
      j["spot_cutoff"] = num(s.spot_cutoff);
      const bool finite = std::fabs(s.constant_attenuation) <= 1e30f && std::fabs(s.linear_attenuation) <= 1e30f && std::fabs(s.quadratic_attenuation) <= 1e30f;
      if (!finite) note("an attenuation beyond 1e30 cannot be written; the light is written with (1, 0, 0)");
      j["attenuation"] = finite ? ordered_json{num(s.constant_attenuation), num(s.linear_attenuation), num(s.quadratic_attenuation)}
                                : ordered_json{1.0, 0.0, 0.0};
      lights.push_back(j);
    }
    o["lights"] = lights;
    o["model_ambient"] = light_colour(l.model_ambient);
    o["local_viewer"] = l.local_viewer;
    o["two_side"] = l.two_side;
    o["color_control"] = l.separate_specular ? "separate_specular_color" : "single_color";
    auto material = [&](const Material& m) {
      return ordered_json{{"ambient", light_colour(m.ambient)}, {"diffuse", light_colour(m.diffuse)}, {"specular", light_colour(m.specular)},
                          {"emission", light_colour(m.emission)}, {"shininess", num(m.shininess)}};
    };
    o["front_material"] = material(l.material[0]);
    o["back_material"] = material(l.material[1]);
    if (l.color_material)
      o["color_material"] = {{"face", std::string(names::of(l.color_material_face))}, {"mode", std::string(names::of(l.color_material_mode))}};
    return o;
  }
};

ordered_json clear_pass(const ClearOp& c, int width, int height) {
  ordered_json cl;
  if (c.color) cl["color"] = rgba(c.clear_color);
  if (c.depth) cl["depth"] = c.clear_depth;
  if (c.stencil) {
    cl["stencil"] = c.clear_stencil;
    if (c.stencil_mask != 0xFF) cl["stencil_mask"] = c.stencil_mask;
  }
  cl["color_mask"] = c.color_mask;
  if (c.x0 != 0 || c.y0 != 0 || c.x1 != width || c.y1 != height) cl["scissor"] = {c.x0, c.y0, std::max(0, c.x1 - c.x0), std::max(0, c.y1 - c.y0)};
  return {{"clear", cl}};
}

}  // namespace

void Capture::end_frame(int width, int height, bool depth) {
  if (ops_.empty()) {
    // Nothing a scene file holds was drawn: what was, it says on stderr.
    for (const auto& n : notes_) std::fprintf(stderr, "ffraster-gl: capture: a frame of nothing but what scene files cannot hold: %s\n", n.c_str());
    notes_.clear();
    return;
  }
  std::vector<Op> ops = std::move(ops_);
  ops_.clear();
  char stem[32];
  std::snprintf(stem, sizeof stem, "frame_%04d", g_frame.fetch_add(1));
  Writer w;
  w.dir = dir_;
  w.stem = stem;
  try {
    std::filesystem::create_directories(dir_);
    ordered_json scene;
    ordered_json fbj = {{"width", width}, {"height", height}};
    std::size_t first = 0;
    const ClearOp& c0 = ops[0].clear;
    // A frame that starts with a full clear of every buffer it has starts from the scene's clear.
    if (!ops[0].draw && c0.color && (c0.depth || !depth) && c0.x0 == 0 && c0.y0 == 0 && c0.x1 == width && c0.y1 == height &&
        c0.color_mask == std::array<bool, 4>{true, true, true, true}) {
      fbj["clear_color"] = rgba(c0.clear_color);
      fbj["clear_depth"] = c0.depth ? c0.clear_depth : 1.0;
      first = 1;
    } else {
      w.note("the frame does not start with a full glClear of colour and depth: the replay starts from colour (0, 0, 0, 0) and depth 1, "
             "not from the previous frame's contents");
    }
    ordered_json meshes = ordered_json::object();
    ordered_json passes = ordered_json::array();
    if (first == 1 && c0.stencil) {  // the scene's clear has no stencil: the stencil part as a pass of its own
      ClearOp s = c0;
      s.color = s.depth = false;
      passes.push_back(clear_pass(s, width, height));
    }
    for (std::size_t i = first; i < ops.size(); ++i) {
      if (!ops[i].draw) {
        const ClearOp& c = ops[i].clear;
        if (c.color || c.depth || c.stencil) passes.push_back(clear_pass(c, width, height));
        continue;
      }
      const std::string mesh_name = "m" + std::to_string(meshes.size());
      std::array<int, kMaxTextureUnits> sets{};
      meshes[mesh_name] = w.mesh(*ops[i].draw, sets);
      passes.push_back(w.pass(*ops[i].draw, mesh_name, sets));
    }
    for (const auto& n : notes_) w.note(n);
    notes_.clear();
    std::string description = std::string("captured by libffraster-gl (FFRASTER_CAPTURE): ") + stem;
    for (const auto& n : w.notes) {
      description += "; " + n;
      std::fprintf(stderr, "ffraster-gl: capture %s: %s\n", stem, n.c_str());
    }
    scene["description"] = description;
    scene["framebuffer"] = fbj;
    if (!w.textures.empty()) scene["textures"] = w.textures;
    if (!meshes.empty()) scene["meshes"] = meshes;
    if (passes.empty()) passes.push_back(clear_pass(c0, width, height));
    scene["passes"] = passes;
    const std::filesystem::path path = std::filesystem::path(dir_) / (std::string(stem) + ".json");
    std::ofstream out(path.string() + ".tmp");
    out << scene.dump(1) << "\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path.string());
    std::filesystem::rename(path.string() + ".tmp", path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffraster-gl: capture %s into %s failed: %s\n", stem, dir_.c_str(), e.what());
  }
}

}  // namespace ffr::gl
