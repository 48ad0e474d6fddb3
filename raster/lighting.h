// raster/lighting.h — vertex lighting (GL 1.5 §2.14.1, §2.14.3 colour material) and the
// transformation of normals (§2.11.3), in double, per vertex in eye coordinates.
// In: LightingState (part of DrawState: lights and their eye-space positions, the light model,
// the front and back materials, colour material), a vertex's eye position, its normal in object
// coordinates and its colour. Out: the vertex's lit primary and secondary colours, each channel
// clamped to [0, 1], for the front face and (two-sided lighting) the back face; interpolation
// and the single rounding to 8 bits happen later, as for unlit colours (docs/datapath.md, "Matrices and the vertex stage").
// One statement of the arithmetic serves draw() and draw_reference(); tests/raster_lighting_test
// checks it against the spec's formula evaluated in long double.
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace ffr {

inline constexpr int kMaxLights = 8;

// Texture coordinate generation (GL 1.5 §2.11.4), per unit and coordinate s, t, r, q: off (the
// vertex's own coordinate), or one of GL's five functions.
enum class TexGenMode : std::uint8_t { Off, ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };

struct TexGenState {
  std::array<TexGenMode, 4> mode{TexGenMode::Off, TexGenMode::Off, TexGenMode::Off, TexGenMode::Off};
  // OBJECT_PLANE per coordinate, and EYE_PLANE already in eye coordinates (eye_plane() of the
  // modelview current at the glTexGen call). GL's defaults: s (1, 0, 0, 0), t (0, 1, 0, 0).
  std::array<glm::vec4, 4> object_plane{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0), glm::vec4(0)};
  std::array<glm::vec4, 4> eye_plane{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0), glm::vec4(0)};
  bool any() const { return mode[0] != TexGenMode::Off || mode[1] != TexGenMode::Off || mode[2] != TexGenMode::Off || mode[3] != TexGenMode::Off; }
  // Whether some coordinate reads the eye-space normal (SPHERE_MAP, REFLECTION_MAP, NORMAL_MAP).
  bool needs_normal() const {
    for (TexGenMode m : mode)
      if (m == TexGenMode::SphereMap || m == TexGenMode::ReflectionMap || m == TexGenMode::NormalMap) return true;
    return false;
  }
  friend bool operator==(const TexGenState&, const TexGenState&) = default;
};

// Which material property follows the vertex colour (glColorMaterial's mode).
enum class ColorMaterialMode : std::uint8_t { Emission, Ambient, Diffuse, Specular, AmbientAndDiffuse };
// Which faces' material (glMaterial's and glColorMaterial's face).
enum class MaterialFace : std::uint8_t { Front, Back, FrontAndBack };

// One light, as glLight leaves it: the position and the spot direction already in eye
// coordinates (eye_position(), eye_direction() of the modelview current at the glLight call).
struct LightSource {
  bool enabled = false;
  glm::vec4 ambient{0, 0, 0, 1}, diffuse{0, 0, 0, 1}, specular{0, 0, 0, 1};
  glm::vec4 position{0, 0, 1, 0};
  glm::vec3 spot_direction{0, 0, -1};
  float spot_exponent = 0, spot_cutoff = 180;  // cutoff in degrees: [0, 90] or 180
  float constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
  friend bool operator==(const LightSource&, const LightSource&) = default;
};

struct Material {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1}, diffuse{0.8f, 0.8f, 0.8f, 1}, specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
  float shininess = 0;  // [0, 128]
  friend bool operator==(const Material&, const Material&) = default;
};

struct LightingState {
  bool enabled = false;  // GL_LIGHTING
  std::array<LightSource, kMaxLights> lights{};
  glm::vec4 model_ambient{0.2f, 0.2f, 0.2f, 1};
  bool local_viewer = false, two_side = false;
  bool separate_specular = false;  // GL_LIGHT_MODEL_COLOR_CONTROL = SEPARATE_SPECULAR_COLOR
  std::array<Material, 2> material{};  // front, back
  bool color_material = false;
  MaterialFace color_material_face = MaterialFace::FrontAndBack;
  ColorMaterialMode color_material_mode = ColorMaterialMode::AmbientAndDiffuse;
  // Normals (they matter only to lighting here): GL_NORMALIZE, GL_RESCALE_NORMAL.
  bool normalize = false, rescale_normal = false;
  LightingState() {
    // GL's defaults: light 0 is white, the others black.
    lights[0].diffuse = {1, 1, 1, 1};
    lights[0].specular = {1, 1, 1, 1};
  }
  friend bool operator==(const LightingState&, const LightingState&) = default;
};

// glLight's POSITION and SPOT_DIRECTION: p times the modelview (a direction by its upper-left
// 3×3), in double, rounded to float once.
glm::vec4 eye_position(const glm::dmat4& modelview, const glm::vec4& p);
glm::vec3 eye_direction(const glm::dmat4& modelview, const glm::vec3& d);
// A plane p given in object coordinates, in eye coordinates: p·M⁻¹ (the modelview inverted in
// double). glClipPlane keeps it in double, as GL does; glTexGen's EYE_PLANE rounds it to float.
glm::dvec4 eye_clip_plane(const glm::dmat4& modelview, const glm::dvec4& p);
glm::vec4 eye_plane(const glm::dmat4& modelview, const glm::vec4& p);

// The generated coordinates of a vertex (GL 1.5 §2.11.4) into t, where g's mode is not Off:
// OBJECT_LINEAR p·obj, EYE_LINEAR p·eye, and from the unit vector u towards the eye-space
// vertex and the eye normal n: REFLECTION_MAP r = u − 2n(n·u), SPHERE_MAP (r_x/m + 1/2, r_y/m +
// 1/2) with m = 2·sqrt(r_x² + r_y² + (r_z + 1)²), NORMAL_MAP n. In double; the texture matrix
// is applied afterwards.
void generate_texcoords(const TexGenState& g, const glm::dvec4& obj, const glm::dvec4& eye, const glm::dvec3& n, glm::dvec4& t);

// The lit colours of one vertex. Alpha of the primary colour is the diffuse material's alpha;
// the secondary colour is the specular sum with SEPARATE_SPECULAR_COLOR, else 0 (alpha 0).
struct LitColours {
  glm::dvec4 primary{0.0}, secondary{0.0};
};

// The per-draw constants of lighting: which lights are on, their positions as 3-vectors, the
// normalised spot directions and the cosines of the cutoffs, the normal matrix and the rescale
// factor. Built once by prepare() from a LightingState and the modelview.
class LightingPlan {
 public:
  LightingPlan() = default;
  LightingPlan(const LightingState& s, const glm::dmat4& modelview);

  bool two_side() const { return two_side_; }
  bool separate_specular() const { return separate_; }

  // The eye-space normal of object normal n (§2.11.3): n·M⁻¹ (M the modelview's upper-left
  // 3×3), times GL_RESCALE_NORMAL's factor, then normalised with GL_NORMALIZE.
  glm::dvec3 eye_normal(const glm::dvec3& n) const;

  // The colours of a vertex at eye position `eye` with eye-space normal `n` and vertex colour
  // `colour` (the colour colour material reads; already clamped to [0, 1]). face 0: front, n as
  // given; face 1: back, the back material and −n. `materials`, when given, are the vertex's own
  // (VertexArrays::materials) in place of the state's.
  LitColours light(const glm::dvec4& eye, const glm::dvec3& n, const glm::dvec4& colour, int face,
                   const std::array<Material, 2>* materials = nullptr) const;

 private:
  struct LightTerms {
    glm::dvec3 position;  // the point (x/w, y/w, z/w), or for a directional light the unit vector towards it
    bool positional = false;
    glm::dvec3 spot;  // unit spot direction
    bool spot_on = false;  // cutoff != 180
    double cos_cutoff = -1, spot_exponent = 0;
    double k0 = 1, k1 = 0, k2 = 0;
    glm::dvec3 ambient{0.0}, diffuse{0.0}, specular{0.0};  // the light's colours, rgb
  };
  std::array<LightTerms, kMaxLights> lights_{};
  int count_ = 0;
  std::array<Material, 2> material_{};
  glm::dvec3 model_ambient_{0.0};
  glm::dmat3 normal_matrix_{1.0};
  double rescale_ = 1.0;
  bool normalize_ = false, rescale_on_ = false;
  bool local_viewer_ = false, two_side_ = false, separate_ = false;
  bool tracks_[2][4] = {};  // [face][emission, ambient, diffuse, specular] from the vertex colour
};

}  // namespace ffr
