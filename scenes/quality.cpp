// scenes/quality.cpp — the technique and emboss-shift sweeps of `ffraster quality` (see the
// header). Each measurement renders one technique's object alone through the normal scene path
// (render()), and compares it with the reference of the same scene, object and light.
#include "scenes/quality.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace ffr {

namespace {

constexpr double kLightDistance = 4.0;

// The plane fills the orthographic view exactly; one object per technique, all in the same place.
constexpr std::string_view kScene = R"json({
  "description": "ffraster quality: bricks on a plane facing the camera, a point light swept from grazing to overhead.",
  "framebuffer": {"width": 512, "height": 512, "clear_color": [0, 0, 0, 1]},
  "textures": {
    "bricks": {"generator": {"pattern": "bricks", "size": @N@}, "min_filter": "linear", "mag_filter": "linear"},
    "bricks_height": {"generator": {"pattern": "bricks", "size": @N@, "output": "height"}, "min_filter": "linear", "mag_filter": "linear"},
    "bricks_normal": {"generator": {"pattern": "bricks", "size": @N@, "output": "height"}, "normal_map": {"strength": @S@},
                      "min_filter": "linear", "mag_filter": "linear"}
  },
  "meshes": {"wall": {"builtin": "plane", "segments": 8}},
  "camera": {"eye": [0, 0, 3], "projection": "orthographic", "height": 2},
  "light": {"position": [0, 0, 4]},
  "objects": [
    {"mesh": "wall", "technique": "textured", "textures": {"base": "bricks"}},
    {"mesh": "wall", "technique": "emboss", "textures": {"base": "bricks", "height": "bricks_height"}},
    {"mesh": "wall", "technique": "emboss_combine", "textures": {"base": "bricks", "height": "bricks_height"}},
    {"mesh": "wall", "technique": "dot3", "textures": {"base": "bricks", "normal": "bricks_normal"}},
    {"mesh": "wall", "technique": "dot3_cubemap", "textures": {"base": "bricks", "normal": "bricks_normal"}}
  ]
}
)json";

std::string fill(std::string s, std::string_view key, const std::string& value) {
  for (auto at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) s.replace(at, key.size(), value);
  return s;
}

// The scene with only object i (the others would draw over it).
Scene alone(const Scene& scene, std::size_t i) {
  Scene s = scene;
  s.objects = {scene.objects[i]};
  return s;
}

struct Measurement {
  ErrorStats error;
  Image render;
};

Measurement measure(const Scene& scene, const ReferenceImage& ref, int size, int threads) {
  RenderOptions o;
  o.width = o.height = size;
  o.threads = threads;
  Measurement m;
  m.render = render(scene, o);
  m.error = compare_to_reference(m.render, ref);
  return m;
}

ReferenceImage reference_of(const Scene& scene, double strength, int size) {
  BumpReferenceParams p;
  p.height = "bricks_height";
  p.strength = strength;
  return bump_reference(scene, scene.objects[0], p, size, size);
}

Image reference_bytes(const ReferenceImage& ref) {
  Image img = make_image(ref.width, ref.height, 4, ImageLimits{ref.width, ref.height});
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const glm::dvec3 c = ref.rgb[ref.index(x, y)] * 255.0;
      for (int k = 0; k < 3; ++k) img.at(x, y, k) = static_cast<std::uint8_t>(std::clamp(std::nearbyint(c[k]), 0.0, 255.0));
      img.at(x, y, 3) = 255;
    }
  return img;
}

std::vector<LightPosition> sweep(const std::vector<double>& elevations, const std::vector<double>& azimuths) {
  std::vector<LightPosition> out;
  for (double e : elevations) {
    if (e >= 90.0) {
      out.push_back({e, 0.0});  // overhead: every azimuth is the same light
      continue;
    }
    for (double a : azimuths) out.push_back({e, a});
  }
  return out;
}

void check(const QualityOptions& o) {
  auto fail = [](const std::string& why) { throw std::invalid_argument("quality: " + why); };
  if (o.size < 8 || o.size > 4096) fail("size must be 8..4096");
  if (o.elevations.empty() || o.azimuths.empty() || o.shifts_texels.empty() || o.shift_texture_sizes.empty() || o.shift_elevations.empty())
    fail("every sweep needs at least one value");
  for (double e : o.elevations) if (!(e > 0 && e <= 90)) fail("elevations must be in (0, 90]");
  for (double e : o.shift_elevations) if (!(e > 0 && e <= 90)) fail("elevations must be in (0, 90]");
  for (int t : o.shift_texture_sizes) if (t < 8 || t > 4096) fail("texture sizes must be 8..4096");
  if (o.texture_size < 8 || o.texture_size > 4096) fail("texture sizes must be 8..4096");
  if (!std::isfinite(o.strength) || o.strength <= 0) fail("strength must be positive");
}

nlohmann::json stats_json(const ErrorStats& e) {
  return {{"psnr_db", e.psnr_db}, {"mae", e.mae}, {"mse", e.mse}, {"pixels", e.pixels}};
}

std::string name(Technique t) { return std::string(technique_name(t)); }

}  // namespace

const std::vector<Technique>& quality_techniques() {
  static const std::vector<Technique> t = {Technique::Textured, Technique::Emboss, Technique::EmbossCombine, Technique::Dot3,
                                           Technique::Dot3Cubemap};
  return t;
}

ErrorStats compare_to_reference(const Image& img, const ReferenceImage& ref) {
  if (img.width != ref.width || img.height != ref.height || img.channels < 3)
    throw std::invalid_argument("compare_to_reference: the render and the reference differ in size, or the render has < 3 channels");
  double se = 0, ae = 0;
  std::int64_t n = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      if (!ref.covered[ref.index(x, y)]) continue;
      ++n;
      for (int k = 0; k < 3; ++k) {
        const double d = img.at(x, y, k) - 255.0 * ref.rgb[ref.index(x, y)][k];
        se += d * d;
        ae += std::abs(d);
      }
    }
  ErrorStats e;
  e.pixels = n;
  if (n == 0) return e;
  e.mse = se / (3.0 * static_cast<double>(n));
  e.mae = ae / (3.0 * static_cast<double>(n));
  e.psnr_db = e.mse > 0 ? std::min(kPsnrCap, 10.0 * std::log10(255.0 * 255.0 / e.mse)) : kPsnrCap;
  return e;
}

ErrorStats pool(const std::vector<ErrorStats>& parts) {
  ErrorStats e;
  double se = 0, ae = 0;
  for (const ErrorStats& p : parts) {
    e.pixels += p.pixels;
    se += p.mse * static_cast<double>(p.pixels);
    ae += p.mae * static_cast<double>(p.pixels);
  }
  if (e.pixels == 0) return e;
  e.mse = se / static_cast<double>(e.pixels);
  e.mae = ae / static_cast<double>(e.pixels);
  e.psnr_db = e.mse > 0 ? std::min(kPsnrCap, 10.0 * std::log10(255.0 * 255.0 / e.mse)) : kPsnrCap;
  return e;
}

std::vector<double> abs_difference(const Image& img, const ReferenceImage& ref) {
  std::vector<double> d(ref.rgb.size(), 0.0);
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      if (!ref.covered[ref.index(x, y)]) continue;
      double s = 0;
      for (int k = 0; k < 3; ++k) s += std::abs(img.at(x, y, k) - 255.0 * ref.rgb[ref.index(x, y)][k]);
      d[ref.index(x, y)] = s / 3.0;
    }
  return d;
}

void set_light(Scene& scene, LightPosition l) {
  const double e = l.elevation_deg * std::numbers::pi / 180.0, a = l.azimuth_deg * std::numbers::pi / 180.0;
  Light light;
  light.position = glm::vec3(glm::dvec3(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)) * kLightDistance);
  scene.light = light;
}

Scene quality_scene(int texture_size, double strength, LightPosition light) {
  std::string text = fill(std::string(kScene), "@N@", std::to_string(texture_size));
  text = fill(text, "@S@", nlohmann::json(strength).dump());
  Scene s = parse_scene(text, "<quality scene>", "");
  set_light(s, light);
  return s;
}

QualityReport measure_quality(const QualityOptions& options) {
  check(options);
  QualityReport report;
  report.options = options;
  const auto& techniques = quality_techniques();

  // The technique sweep, and the figure's lights measured on the way.
  Scene scene = quality_scene(options.texture_size, options.strength, {});
  for (Object& o : scene.objects) o.emboss_shift = static_cast<float>(options.emboss_shift_texels / options.texture_size);
  std::vector<LightPosition> lights = sweep(options.elevations, options.azimuths);
  for (LightPosition fig : {options.grazing, options.steep}) {
    FigurePanel panel;
    panel.light = fig;
    set_light(scene, fig);
    const ReferenceImage ref = reference_of(alone(scene, 0), options.strength, options.size);
    panel.reference = reference_bytes(ref);
    for (std::size_t i = 0; i < techniques.size(); ++i) {
      Measurement m = measure(alone(scene, i), ref, options.size, options.threads);
      panel.differences.push_back(abs_difference(m.render, ref));
      panel.errors.push_back(m.error);
      panel.renders.push_back(std::move(m.render));
    }
    report.panels.push_back(std::move(panel));
  }
  for (const LightPosition& l : lights) {
    set_light(scene, l);
    const ReferenceImage ref = reference_of(alone(scene, 0), options.strength, options.size);
    for (std::size_t i = 0; i < techniques.size(); ++i)
      report.records.push_back({techniques[i], l, measure(alone(scene, i), ref, options.size, options.threads).error});
  }

  // The emboss shift study.
  const std::vector<LightPosition> shift_lights = sweep(options.shift_elevations, options.azimuths);
  for (int tex : options.shift_texture_sizes) {
    Scene s = quality_scene(tex, options.strength, {});
    for (const LightPosition& l : shift_lights) {
      set_light(s, l);
      const ReferenceImage ref = reference_of(alone(s, 0), options.strength, options.size);
      for (std::size_t i : {std::size_t{1}, std::size_t{2}}) {  // emboss, emboss_combine
        Scene one = alone(s, i);
        for (double shift : options.shifts_texels) {
          one.objects[0].emboss_shift = static_cast<float>(shift / tex);
          report.shifts.push_back({techniques[i], tex, shift, l, measure(one, ref, options.size, options.threads).error});
        }
      }
    }
  }
  return report;
}

std::vector<ElevationPoint> by_elevation(const QualityReport& r) {
  std::vector<ElevationPoint> out;
  for (Technique t : quality_techniques())
    for (double e : r.options.elevations) {
      std::vector<ErrorStats> parts;
      for (const QualityRecord& q : r.records)
        if (q.technique == t && q.light.elevation_deg == e) parts.push_back(q.error);
      out.push_back({t, e, pool(parts)});
    }
  return out;
}

std::vector<ShiftSummary> shift_summaries(const QualityReport& r) {
  std::vector<ShiftSummary> out;
  for (Technique t : {Technique::Emboss, Technique::EmbossCombine})
    for (int tex : r.options.shift_texture_sizes) {
      ShiftSummary s;
      s.technique = t;
      s.texture_size = tex;
      auto pooled = [&](double shift, const double* elevation) {
        std::vector<ErrorStats> parts;
        for (const ShiftRecord& q : r.shifts)
          if (q.technique == t && q.texture_size == tex && q.shift_texels == shift && (!elevation || q.light.elevation_deg == *elevation))
            parts.push_back(q.error);
        return pool(parts).psnr_db;
      };
      for (double shift : r.options.shifts_texels) {
        s.shifts_texels.push_back(shift);
        s.psnr_db.push_back(pooled(shift, nullptr));
      }
      const auto best = std::max_element(s.psnr_db.begin(), s.psnr_db.end()) - s.psnr_db.begin();
      s.best_shift = s.shifts_texels[static_cast<std::size_t>(best)];
      s.best_psnr_db = s.psnr_db[static_cast<std::size_t>(best)];
      auto range = [&](double db, double (&out_range)[2]) {
        out_range[0] = 1e300, out_range[1] = -1e300;
        for (std::size_t i = 0; i < s.psnr_db.size(); ++i)
          if (s.psnr_db[i] >= s.best_psnr_db - db) {
            out_range[0] = std::min(out_range[0], s.shifts_texels[i]);
            out_range[1] = std::max(out_range[1], s.shifts_texels[i]);
          }
      };
      range(0.5, s.within_half_db);
      range(1.0, s.within_one_db);
      for (double e : r.options.shift_elevations) {
        double best_db = -1e300, best_shift = 0;
        for (double shift : r.options.shifts_texels)
          if (const double db = pooled(shift, &e); db > best_db) best_db = db, best_shift = shift;
        s.best_shift_by_elevation.push_back(best_shift);
      }
      out.push_back(std::move(s));
    }
  return out;
}

std::string quality_json(const QualityReport& r, double seconds) {
  using nlohmann::json;
  const QualityOptions& o = r.options;
  json j;
  j["description"] =
      "Error of each bump-mapping technique's 8-bit render against a per-pixel double-precision reference (base x max(0, "
      "n.l), n from the bilinear height gradient, l per pixel in the re-orthonormalised tangent frame), over the covered "
      "pixels, R, G and B; PSNR in dB and mean absolute error in 8-bit units. Pooled values pool the squared errors.";
  j["scene"] = {{"mesh", "2x2 plane facing an orthographic camera, filling the view"},
                {"framebuffer", o.size},
                {"texture", "bricks, LINEAR, no mipmaps"},
                {"texture_size", o.texture_size},
                {"strength", o.strength},
                {"light", "point, distance 4 from the plane's centre; elevation from the plane, azimuth from +x (the tangent)"},
                {"emboss_shift_texels", o.emboss_shift_texels}};
  j["seconds"] = seconds;
  json recs = json::array();
  for (const QualityRecord& q : r.records) {
    json x = stats_json(q.error);
    x["technique"] = name(q.technique);
    x["elevation"] = q.light.elevation_deg;
    x["azimuth"] = q.light.azimuth_deg;
    recs.push_back(std::move(x));
  }
  j["records"] = std::move(recs);
  json pts = json::array();
  for (const ElevationPoint& p : by_elevation(r)) {
    json x = stats_json(p.error);
    x["technique"] = name(p.technique);
    x["elevation"] = p.elevation_deg;
    pts.push_back(std::move(x));
  }
  j["by_elevation"] = std::move(pts);
  json shifts = json::array();
  for (const ShiftRecord& q : r.shifts) {
    json x = stats_json(q.error);
    x["technique"] = name(q.technique);
    x["texture_size"] = q.texture_size;
    x["shift_texels"] = q.shift_texels;
    x["elevation"] = q.light.elevation_deg;
    x["azimuth"] = q.light.azimuth_deg;
    shifts.push_back(std::move(x));
  }
  json sums = json::array();
  for (const ShiftSummary& s : shift_summaries(r))
    sums.push_back({{"technique", name(s.technique)},
                    {"texture_size", s.texture_size},
                    {"shifts_texels", s.shifts_texels},
                    {"psnr_db", s.psnr_db},
                    {"best_shift_texels", s.best_shift},
                    {"best_psnr_db", s.best_psnr_db},
                    {"within_0.5_db", {s.within_half_db[0], s.within_half_db[1]}},
                    {"within_1_db", {s.within_one_db[0], s.within_one_db[1]}},
                    {"elevations", o.shift_elevations},
                    {"best_shift_by_elevation", s.best_shift_by_elevation}});
  j["emboss_shift"] = {{"records", std::move(shifts)}, {"summary", std::move(sums)}};
  json panels = json::array();
  for (const FigurePanel& p : r.panels) {
    json e = json::array();
    for (std::size_t i = 0; i < p.errors.size(); ++i) {
      json x = stats_json(p.errors[i]);
      x["technique"] = name(quality_techniques()[i]);
      e.push_back(std::move(x));
    }
    panels.push_back({{"elevation", p.light.elevation_deg}, {"azimuth", p.light.azimuth_deg}, {"errors", std::move(e)}});
  }
  j["figure"] = std::move(panels);
  return j.dump(1) + "\n";
}

}  // namespace ffr
