// raster/lighting.cpp — GL 1.5 §2.14.1's lighting equation and §2.11.3's normals, in double.
// Every sum is written in the order it is evaluated (left to right): the same value wherever it
// is computed, which is all the vertex stage's two statements need (they call this code).
#include "raster/lighting.h"

#include <cmath>
#include <numbers>

namespace ffr {
namespace {

double dot3(const glm::dvec3& a, const glm::dvec3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
// v / |v|; a zero vector gives NaN components, which lighting turns into a colour of 0.
glm::dvec3 unit(const glm::dvec3& v) {
  const double len = std::sqrt(dot3(v, v));
  return {v.x / len, v.y / len, v.z / len};
}
double clamp01(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }  // NaN -> 0

}  // namespace

glm::vec4 eye_position(const glm::dmat4& modelview, const glm::vec4& p) { return glm::vec4(modelview * glm::dvec4(p)); }

glm::vec3 eye_direction(const glm::dmat4& modelview, const glm::vec3& d) { return glm::vec3(glm::dmat3(modelview) * glm::dvec3(d)); }

glm::dvec4 eye_clip_plane(const glm::dmat4& modelview, const glm::dvec4& p) {
  // A row vector times M⁻¹ is M⁻ᵀ times the column vector.
  return glm::transpose(glm::inverse(modelview)) * p;
}

glm::vec4 eye_plane(const glm::dmat4& modelview, const glm::vec4& p) { return glm::vec4(eye_clip_plane(modelview, glm::dvec4(p))); }

void generate_texcoords(const TexGenState& g, const glm::dvec4& obj, const glm::dvec4& eye, const glm::dvec3& n, glm::dvec4& t) {
  auto dot4 = [](const glm::vec4& p, const glm::dvec4& v) {
    return ((static_cast<double>(p.x) * v.x + static_cast<double>(p.y) * v.y) + static_cast<double>(p.z) * v.z) + static_cast<double>(p.w) * v.w;
  };
  glm::dvec3 r(0.0);
  double m = 0.0;
  bool reflected = false;
  for (int k = 0; k < 4; ++k) {
    const TexGenMode mode = g.mode[static_cast<std::size_t>(k)];
    if (mode == TexGenMode::Off) continue;
    if (mode == TexGenMode::ObjectLinear) {
      t[k] = dot4(g.object_plane[static_cast<std::size_t>(k)], obj);
    } else if (mode == TexGenMode::EyeLinear) {
      t[k] = dot4(g.eye_plane[static_cast<std::size_t>(k)], eye);
    } else if (mode == TexGenMode::NormalMap) {
      t[k] = n[k];
    } else {
      if (!reflected) {
        reflected = true;
        const glm::dvec3 u = unit(glm::dvec3(eye));
        const double nu = 2.0 * dot3(n, u);
        r = {u.x - nu * n.x, u.y - nu * n.y, u.z - nu * n.z};
        m = 2.0 * std::sqrt((r.x * r.x + r.y * r.y) + (r.z + 1.0) * (r.z + 1.0));
      }
      t[k] = mode == TexGenMode::ReflectionMap ? r[k] : r[k] / m + 0.5;
    }
  }
}

LightingPlan::LightingPlan(const LightingState& s, const glm::dmat4& modelview) {
  for (const LightSource& l : s.lights) {
    if (!l.enabled) continue;
    LightTerms& t = lights_[static_cast<std::size_t>(count_++)];
    t.positional = l.position.w != 0.0f;
    const glm::dvec4 p(l.position);
    t.position = t.positional ? glm::dvec3(p.x / p.w, p.y / p.w, p.z / p.w) : unit(glm::dvec3(p));
    t.spot_on = l.spot_cutoff != 180.0f;
    t.spot = unit(glm::dvec3(l.spot_direction));
    t.cos_cutoff = std::cos(static_cast<double>(l.spot_cutoff) * (std::numbers::pi / 180.0));
    t.spot_exponent = l.spot_exponent;
    t.k0 = l.constant_attenuation, t.k1 = l.linear_attenuation, t.k2 = l.quadratic_attenuation;
    t.ambient = glm::dvec3(l.ambient), t.diffuse = glm::dvec3(l.diffuse), t.specular = glm::dvec3(l.specular);
  }
  material_ = s.material;
  model_ambient_ = glm::dvec3(s.model_ambient);
  const glm::dmat3 inv = glm::inverse(glm::dmat3(modelview));
  normal_matrix_ = glm::transpose(inv);  // n·M⁻¹ as a column vector
  // f = 1 / sqrt(m31² + m32² + m33²), m_ij the elements of M⁻¹ (row 3; glm is column-major).
  rescale_ = 1.0 / std::sqrt((inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2]) + inv[2][2] * inv[2][2]);
  rescale_on_ = s.rescale_normal;
  normalize_ = s.normalize;
  local_viewer_ = s.local_viewer;
  two_side_ = s.two_side;
  separate_ = s.separate_specular;
  if (s.color_material) {
    const int mode = static_cast<int>(s.color_material_mode);
    for (int face = 0; face < 2; ++face) {
      const bool on = s.color_material_face == MaterialFace::FrontAndBack || static_cast<int>(s.color_material_face) == face;
      if (!on) continue;
      if (s.color_material_mode == ColorMaterialMode::AmbientAndDiffuse) {
        tracks_[face][1] = tracks_[face][2] = true;
      } else {
        tracks_[face][mode] = true;  // Emission 0, Ambient 1, Diffuse 2, Specular 3
      }
    }
  }
}

glm::dvec3 LightingPlan::eye_normal(const glm::dvec3& n) const {
  glm::dvec3 e = normal_matrix_ * n;
  if (rescale_on_) e = {e.x * rescale_, e.y * rescale_, e.z * rescale_};
  return normalize_ ? unit(e) : e;
}

// c_pri = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·(a_cm·a_cli + (n⊙VP_i)·d_cm·d_cli + f_i·(n⊙ĥ_i)^s·s_cm·s_cli)
// with the specular term in c_sec instead under SEPARATE_SPECULAR_COLOR; x⊙y = max(x·y, 0),
// VP_i the unit vector from the vertex to the light (or towards a directional light), att_i =
// 1/(k0 + k1·d + k2·d²) for a positional light at distance d (else 1), spot_i = (−VP_i·ŝ)^e
// where −VP_i·ŝ >= cos(cutoff) (0 outside, 1 for a cutoff of 180), f_i = 1 where n⊙VP_i != 0,
// ĥ_i = unit(VP_i + (local viewer ? unit(−V) : (0, 0, 1))).
LitColours LightingPlan::light(const glm::dvec4& eye, const glm::dvec3& normal, const glm::dvec4& colour, int face,
                               const std::array<Material, 2>* materials) const {
  const Material& m = (materials ? *materials : material_)[static_cast<std::size_t>(face)];
  const bool* tr = tracks_[face];
  const glm::dvec3 rgb(colour);
  const glm::dvec3 em = tr[0] ? rgb : glm::dvec3(m.emission);
  const glm::dvec3 am = tr[1] ? rgb : glm::dvec3(m.ambient);
  const glm::dvec3 dm = tr[2] ? rgb : glm::dvec3(m.diffuse);
  const glm::dvec3 sm = tr[3] ? rgb : glm::dvec3(m.specular);
  const double alpha = tr[2] ? colour.w : static_cast<double>(m.diffuse.w);
  const double shininess = m.shininess;
  const glm::dvec3 n = face == 0 ? normal : -normal;
  const glm::dvec3 V = eye.w != 0.0 ? glm::dvec3(eye.x / eye.w, eye.y / eye.w, eye.z / eye.w) : glm::dvec3(eye);
  const glm::dvec3 to_eye = local_viewer_ ? unit(-V) : glm::dvec3(0, 0, 1);

  glm::dvec3 c = em + am * model_ambient_, spec_sum(0.0);
  for (int i = 0; i < count_; ++i) {
    const LightTerms& l = lights_[static_cast<std::size_t>(i)];
    glm::dvec3 vp = l.position;
    double att = 1.0;
    if (l.positional) {
      const glm::dvec3 dv = l.position - V;
      const double d = std::sqrt(dot3(dv, dv));
      vp = {dv.x / d, dv.y / d, dv.z / d};
      att = 1.0 / ((l.k0 + l.k1 * d) + l.k2 * (d * d));
    }
    double spot = 1.0;
    if (l.spot_on) {
      const double sd = -dot3(vp, l.spot);
      spot = sd >= l.cos_cutoff ? std::pow(sd, l.spot_exponent) : 0.0;
    }
    const double nd = std::max(dot3(n, vp), 0.0);
    double spec = 0.0;
    if (nd != 0.0) {
      const double nh = std::max(dot3(n, unit(vp + to_eye)), 0.0);
      spec = std::pow(nh, shininess);
    }
    const double k = att * spot;
    const glm::dvec3 s = spec * (sm * l.specular);
    glm::dvec3 term = am * l.ambient + nd * (dm * l.diffuse);
    if (separate_) spec_sum = spec_sum + k * s;
    else term = term + s;
    c = c + k * term;
  }
  LitColours out;
  out.primary = {clamp01(c.x), clamp01(c.y), clamp01(c.z), clamp01(alpha)};
  out.secondary = {clamp01(spec_sum.x), clamp01(spec_sum.y), clamp01(spec_sum.z), 0.0};
  return out;
}

}  // namespace ffr
