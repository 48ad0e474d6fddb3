// scenes/technique.h — the techniques layer: an object (mesh, transform, textures, parameters)
// lit by the scene's light, expanded into passes of the low-level layer for one frame.
// In: a Scene, an Object, the framebuffer size and the animation time. Out: Passes whose
// DrawStates are exactly the GL state of each technique's passes (docs/gl-rules.md §8;
// docs/article.md §2, §4, §5). All per-vertex work (lighting, emboss shifts, tangent-space
// light vectors) happens here, in object space, as the article's CPU code does it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace ffr {

// The light at animation time t (its orbit applied): world space.
Light light_at(const Scene& scene, double time);

// The object's model matrix at time t (its spin applied after its transform).
glm::mat4 model_at(const Object& object, double time);

// The camera's matrices for a viewport of the given size in pixels.
glm::mat4 view_matrix(const Camera& camera);
glm::mat4 projection_matrix(const Camera& camera, int viewport_width, int viewport_height);

// The object's region as a GL viewport (origin bottom left) of a width x height framebuffer.
Viewport region_viewport(const Object& object, int width, int height);

// The passes of one object for one frame, in drawing order.
std::vector<Pass> expand_object(const Scene& scene, const Object& object, int width, int height, double time);

// ---------------------------------------------------------------------------------------------
// The technique descriptors: what each technique takes and makes, one table (technique.cpp)
// that the scene loader checks objects against and that model files' parts are built from.

// A texture an object names by role in its "textures" (Object::base, height, normal, cube).
enum class TextureRole : std::uint8_t { Base, Height, Normal, Cube };
std::string_view role_name(TextureRole role);                // "base", "height", ...
std::string& role_texture(Object& object, TextureRole role);  // the Object member of the role

// When a role's texture must be given.
enum class Need : std::uint8_t {
  Always,          // "technique T needs a "R" texture in "textures""
  FullEmboss,      // the same, when the emboss stage is full (the base of the multipass emboss)
  NormalOrHeight,  // a normal map, or a height map to derive it from (then optional)
};

struct RoleNeed {
  TextureRole role;
  Need need;
};

// An object parameter that only some techniques take.
enum class TechniqueParam : std::uint8_t { Lighting, EmbossShift, Stage, FrameLength, FrameWidth };
inline constexpr std::uint8_t param_bit(TechniqueParam p) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(p)); }

// A texture a technique computes from the object's (stored in Scene::textures under a name
// starting with '#', which scene files cannot use; see derived_texture_name).
enum class Derived : std::uint8_t {
  HalvedHeights,     // "#halved:H" and "#inverted:H": H >> 1 and (255 - H) >> 1 (multipass emboss)
  NormalFromHeight,  // "#normal:H": the height map's normal map, when no normal map is given
  NormalizationCube, // "#cube": PaulSB's normalisation cube map, when no cube map is given
};

struct TechniqueDescriptor {
  Technique technique;
  bool needs_uvs = false, needs_tangents = false;   // on the mesh (normals: every technique)
  std::vector<TextureRole> roles;                   // the keys of "textures", in message order
  std::vector<RoleNeed> required;                   // checked in this order
  std::uint8_t params = 0;                          // param_bit()s of the parameters it takes
  std::vector<Derived> derived;                     // made by derive_textures()
  bool takes(TechniqueParam p) const { return (params & param_bit(p)) != 0; }
  bool takes(TextureRole r) const;
};

// Every technique's descriptor, in Technique order; and one.
const std::vector<TechniqueDescriptor>& technique_descriptors();
const TechniqueDescriptor& technique_descriptor(Technique t);

// The name of a parameter ("emboss_shift"), and why technique t does not take it ("" when it
// does): "emboss_shift is a parameter of emboss and emboss_combine, not dot3".
std::string_view param_name(TechniqueParam p);
std::string param_refusal(TechniqueParam p, Technique t);

// The names under which derived textures of `source` are stored: HalvedHeights gives the
// halved one ("#halved:" + source) and, with inverted, the inverted one ("#inverted:" + ...).
std::string derived_texture_name(Derived d, const std::string& source, bool inverted = false);

// Adds the derived textures of the object's technique to scene.textures (once per source: a
// name already present is reused) and points the object's roles at them where it gave none
// (normal, cube). Used by the scene loader and by model files' parts alike.
void derive_textures(Scene& scene, Object& object);

}  // namespace ffr
