// scenes/model.h — model files: glTF 2.0 (.gltf, .glb; scenes/model_gltf.cpp) and Wavefront OBJ
// with its MTL materials (scenes/model_obj.cpp), as parts ready for the techniques layer.
// In: a model file (and the buffers and images it names). Out: a Model — one Part per drawable
// primitive (its triangles in the node's space, the node's world matrix, its material), the
// materials (colour, base texture, normal or height map), the decoded texture images, the
// cameras and the world-space bounds — plus the warnings about what was skipped.
// What ffraster cannot draw is never dropped silently: refusals are SceneError (exit 2: a
// required extension it lacks, glTF 1.0, malformed or inconsistent data, each located by a JSON
// pointer, an accessor index or an OBJ line), and skips are one warning line each (point and
// line primitives, skins and morph targets drawn in the bind pose, unused extensions).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "raster/texture.h"
#include "scenes/image_io.h"
#include "scenes/mesh.h"

namespace ffr {

namespace sj {
class Node;
}
struct Scene;
struct Object;
struct MeshDef;
struct Camera;
struct SceneLimits;
enum class Technique : std::uint8_t;

struct ModelImage {
  std::string label;   // "/images/2" or the OBJ's texture file name, for messages
  Image image;         // decoded, top row first
};

struct ModelTextureRef {
  int image = -1;                   // index into Model::images; -1 = none
  SamplerState sampler;             // filters and wraps (glTF samplers; OBJ: repeat, trilinear)
  glm::mat3 uv_transform{1.0f};     // KHR_texture_transform (applied to glTF uvs before the v flip)
  int texcoord = 0;                 // which TEXCOORD_n set
};

struct ModelMaterial {
  std::string label;                // "/materials/1" or "material 'wood'"
  glm::vec4 color{1, 1, 1, 1};      // glTF baseColorFactor, OBJ Kd (and d)
  ModelTextureRef base;             // glTF baseColorTexture, OBJ map_Kd
  ModelTextureRef normal;           // glTF normalTexture, OBJ norm: a tangent-space normal map
  float normal_scale = 1;           // glTF normalTexture.scale: x and y of the normal are scaled
  ModelTextureRef height;           // OBJ map_bump / bump: a height map (first channel)
  float bump_multiplier = 1;        // OBJ -bm: the strength of the normal map derived from it
  bool double_sided = false;        // glTF doubleSided: no back-face culling
};

struct ModelPart {
  std::string label;                // "/meshes/0/primitives/1 (node 3)" or "material 'wood'"
  Mesh mesh;                        // triangles CCW (mirrored nodes already re-wound); uvs with v up
  bool has_uvs = false, has_tangents = false;
  glm::mat4 transform{1.0f};        // the node's world matrix
  int material = -1;                // index into Model::materials; -1 = the default material
};

struct ModelCamera {
  std::string label;                // "/cameras/0 (node 2)"
  glm::vec3 eye{0}, target{0, 0, -1}, up{0, 1, 0};
  bool perspective = true;
  float fov_y_degrees = 45, near = 0.1f, far = 100, ortho_height = 2;
  float aspect = 0;                 // 0 = not given
};

struct Model {
  std::string file;
  std::vector<ModelPart> parts;
  std::vector<ModelMaterial> materials;
  std::vector<ModelImage> images;
  std::vector<ModelCamera> cameras;
  std::vector<std::string> warnings;  // one line each, without the file (see warning_lines)
  glm::vec3 bounds_min{0}, bounds_max{0};  // of every part's positions in world space
};

struct ModelOptions {
  bool flat_normals = false;        // OBJ: one normal per face, ignoring vn and smoothing groups
  std::int64_t max_file_bytes = 1ll << 28;  // the model file, each buffer, each MTL
  MeshLimits mesh;                  // vertices and indices per part
  ImageLimits images;
};

ModelOptions model_options(const SceneLimits& limits);

// Sets bounds_min and bounds_max from the parts (their positions through their transforms).
void finish_model_bounds(Model& model);

// All parts in one mesh, their node matrices applied (the passes layer's view of a model).
Mesh merged_mesh(const Model& model);

// The model formats by extension: ".gltf", ".glb", ".obj" (case-insensitive); "" otherwise.
std::string model_format(const std::string& path);

// Loads a model file by its extension. Throws SceneError(file, where, message).
Model load_model(const std::string& path, const ModelOptions& options = {});
Model load_gltf(const std::string& path, const ModelOptions& options = {});
Model load_obj_model(const std::string& path, const ModelOptions& options = {});

// The same from bytes in memory (fuzzing, tests): external files are resolved against base_dir
// ("" refuses them), `name` names the data in errors and chooses .gltf or .glb.
Model parse_gltf(const std::string& bytes, const std::string& name, const std::string& base_dir,
                 const ModelOptions& options = {});
// OBJ text and its MTL text (the contents of every mtllib, as one string).
Model parse_obj_model(const std::string& obj, const std::string& mtl, const std::string& name,
                      const std::string& base_dir, const ModelOptions& options = {});

// The technique of one part: `requested` when its material has what the technique needs,
// otherwise the best one it can draw (dot3 where there is a normal or height map, textured
// where there are uvs, gouraud), with `why` saying what was missing ("" when none was).
Technique part_technique(const Model& model, const ModelPart& part, std::optional<Technique> requested, std::string& why);

// Adds the model's meshes and textures to `scene` under names starting with `prefix` (which
// starts with '#') and appends one object per part to `out`: a copy of `proto` (its transform
// applied after each part's node matrix, its colour multiplied by the material's), with the
// part's technique and textures. Warnings (one line each) go to `warnings`.
void append_model_objects(Scene& scene, const Model& model, const std::string& prefix, const Object& proto,
                          std::optional<Technique> requested, std::vector<Object>& out,
                          std::vector<std::string>& warnings);

// A scene file's {"gltf": "x.glb"} or {"obj": "x.obj", "flat_normals": false} mesh: the model
// (MeshDef::model) and all its parts merged into one mesh (for the passes layer). Paths are
// relative to base_dir; errors inside the model name it and the place, plus the scene's mesh.
MeshDef model_mesh(const sj::Node& n, const std::string& base_dir, const SceneLimits& limits, const std::string& scene_file);

// A camera for a model: its first camera when it has one, otherwise one framing its bounds from
// the front, above and to the right. And a point light near that camera, above and to its left.
Camera model_camera(const Model& model, int* width_hint, int* height_hint);
glm::vec3 model_light_position(const Model& model, const Camera& camera);

// `ffraster render MODEL`: a scene of the model alone, its camera, a default point light,
// 512 x 512 unless its camera gives an aspect ratio.
Scene model_scene(const std::string& path, std::optional<Technique> technique, const SceneLimits& limits,
                  bool flat_normals = false);

}  // namespace ffr
