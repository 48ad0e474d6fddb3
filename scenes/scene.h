// scenes/scene.h — the scene: what scene files (scenes/README.md) describe, loaded and validated.
// In: a JSON scene file in two layers: techniques (camera, light, objects with a bump-mapping
// technique) and passes (raw GL state per draw). Out: a Scene value whose techniques expand into
// passes (scenes/technique.h), and render(), which draws every pass through raster/draw.h into a
// Framebuffer and returns the image upright (top row first).
// Every malformed input throws SceneError(file, JSON pointer, message); sizes are checked against
// SceneLimits before anything is allocated.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "raster/draw.h"
#include "raster/texture.h"
#include "scenes/error.h"
#include "scenes/image_io.h"
#include "scenes/mesh.h"

namespace ffr {

struct Model;  // scenes/model.h

// Resource limits, checked before allocating. The defaults bound one render to about 1 GiB; the
// program's --limit option raises them (a scene file cannot).
struct SceneLimits {
  std::int64_t max_framebuffer_side = 16384;          // width and height each
  std::int64_t max_framebuffer_pixels = 1ll << 25;    // 32 Mpx: 256 MiB of colour and depth
  std::int64_t max_texture_side = 8192;               // per level-0 width and height
  std::int64_t max_texture_texels = 1ll << 24;        // level 0 per face: 16 M texels (64 MiB, 85 MiB mipmapped)
  std::int64_t max_vertices = 1ll << 22;              // per mesh: 4 M
  std::int64_t max_indices = 3ll << 22;               // per mesh: 4 M triangles
  std::int64_t max_passes = 4096;                     // after expanding the techniques
  std::int64_t max_scene_bytes = 1ll << 26;           // 64 MiB of JSON
  std::int64_t max_obj_bytes = 1ll << 28;             // 256 MiB of OBJ text
  std::int64_t max_frames = 1000000;                  // --frames

  ImageLimits image_limits() const;
  MeshLimits mesh_limits() const;
  // Applies "name=value" (e.g. "framebuffer_pixels=100000000"); returns "" or what is wrong.
  std::string set(std::string_view assignment);
  // The names accepted by set(), with their current values, one per line.
  std::string describe() const;
};

// Vertex data as draw() takes it, shared between passes that draw the same mesh.
struct Geometry {
  VertexArrays arrays;
  std::vector<std::uint32_t> indices;
};

// A pass that clears instead of drawing: glClear of the colour, depth and/or stencil buffer with
// the colour mask, the stencil write mask and, when given, the scissor box (GL 1.5 §4.2.3).
struct ClearPass {
  bool color = false, depth = false, stencil = false;
  std::uint8_t stencil_value = 0, stencil_mask = 0xFF;  // the bits of stencil_mask take stencil_value's
  Rgba8 color_value{};
  std::array<bool, 4> color_mask{true, true, true, true};
  double depth_value = 1.0;
  std::optional<std::array<int, 4>> scissor;  // x, y, width, height in GL window coordinates
};

// One draw call: everything glDraw* would see. The low-level layer of the scene format.
struct Pass {
  std::optional<ClearPass> clear;  // set: this pass clears (geometry is null) instead of drawing
  std::string label;  // "/passes/2", or "/objects/0 emboss pass 2 (inverted height, ONE/ONE)"
  std::shared_ptr<const Geometry> geometry;
  DrawState state;    // state.textures[u] points into textures[u]
  std::array<std::shared_ptr<const Texture>, kMaxTextureUnits> textures{};
  std::array<std::string, kMaxTextureUnits> texture_names{};  // for traces
  // Points state.textures at this pass's textures (after a copy the pointers are still right,
  // since they point at shared objects; call it after changing `textures`).
  void bind_textures();
};

struct TextureDef {
  std::string pointer;                      // where the scene defined it
  std::shared_ptr<const Texture> texture;
  SamplerState sampler;
};

struct MeshDef {
  std::string pointer;
  Mesh mesh;                                // positions, normals, uvs (set 0), tangents if computed
  std::shared_ptr<const Geometry> geometry; // the passes layer's arrays: all texcoord sets, colours
  bool has_normals = false, has_uvs = false, has_tangents = false;
  // How the indices group (an inline mesh's "primitive"; triangles for every other mesh), and
  // whether they hold primitive restarts (null in a line strip's indices).
  Primitive primitive = Primitive::Triangles;
  bool restarts = false;
  std::shared_ptr<const Model> model;        // {"gltf": ...} and {"obj": ...}: objects expand into its parts
};

enum class Technique : std::uint8_t { Gouraud, Textured, Emboss, EmbossCombine, Dot3, Dot3Cubemap, TangentFrames };
// How far the multipass emboss goes: the article's figures 2 (halved height), 3 (inverted and
// shifted), 4 (their sum) and 5 (times the base texture).
enum class EmbossStage : std::uint8_t { Halved, Inverted, Sum, Full };

struct Camera {
  glm::vec3 eye{0, 0, 4}, target{0, 0, 0}, up{0, 1, 0};
  bool perspective = true;
  float fov_y_degrees = 45, near = 0.1f, far = 100;
  float ortho_height = 2.5f;                // orthographic: the visible height at any distance
};

struct Orbit {
  glm::vec3 axis{0, 1, 0}, center{0, 0, 0};
  double turns = 1, phase_degrees = 0;
};

struct Light {
  bool directional = false;
  glm::vec3 position{2, 2, 3};              // point light, world space
  glm::vec3 direction{0, 0, 1};             // directional: towards the light, world space
  float ambient = 0;                        // added to N.L by the vertex-lit techniques
  std::optional<Orbit> orbit;
};

struct Spin {
  glm::vec3 axis{0, 1, 0};
  double turns = 1, phase_degrees = 0;
};

struct Object {
  std::string pointer;
  std::string mesh;
  Technique technique = Technique::Gouraud;
  glm::mat4 model{1.0f};
  std::optional<Spin> spin;
  std::string base, height, normal, cube;   // texture names; "" = none
  glm::vec4 color{1, 1, 1, 1};
  glm::vec2 uv_scale{1, 1};
  float emboss_shift = 0.008f;              // texture units (NeHe 22's MAX_EMBOSS)
  EmbossStage stage = EmbossStage::Full;
  bool lighting = true;                     // vertex N.L in the colour (gouraud, textured, emboss)
  bool cull = true;                         // cull back faces
  float frame_length = 0.15f;               // tangent_frames: segment length, object units
  float frame_width_px = 1.5f;              // tangent_frames: segment width in pixels
  std::array<float, 4> region{0, 0, 1, 1};  // x, y from the top left, width, height: fractions
};

struct Scene {
  std::string file;                         // as given (for messages); "" for built-in scenes
  std::string base_dir;                     // relative paths in the scene are relative to this
  int width = 256, height = 256;
  Rgba8 clear_color{};
  double clear_depth = 1.0;
  std::map<std::string, TextureDef> textures;
  std::map<std::string, MeshDef> meshes;
  Camera camera;
  std::optional<Light> light;
  std::vector<Object> objects;              // drawn first, object by object, pass by pass
  std::vector<Pass> passes;                 // then these
  std::vector<std::string> warnings;        // what a model file had that is not drawn (one line each)
  bool animated() const;                    // has an orbiting light or a spinning object
};

// Reads and loads a scene file. Relative paths inside are relative to the file's folder.
Scene load_scene(const std::string& path, const SceneLimits& limits = {});
// The same from text; `file` names it in errors, `base_dir` resolves relative paths.
Scene parse_scene(std::string_view text, const std::string& file, const std::string& base_dir,
                  const SceneLimits& limits = {});

struct TracePixel {
  int x = 0, y = 0;                         // image coordinates: (0, 0) is the top-left pixel
};

struct RenderOptions {
  int width = 0, height = 0;                // 0: the scene's framebuffer size
  int threads = 0;                          // 0: raster's default
  double time = 0;                          // animation phase in [0, 1): orbit and spin angle
  std::optional<TracePixel> trace;          // print every fragment reaching this pixel
  std::ostream* trace_out = nullptr;
};

// The passes of one frame: the objects' techniques expanded, then the scene's own passes.
std::vector<Pass> expand_passes(const Scene& scene, int width, int height, double time);

// Renders into a framebuffer (row 0 = bottom, GL order). Throws SceneError for options that do
// not fit the scene (a size over the limits, a trace pixel outside the image).
Framebuffer render_framebuffer(const Scene& scene, const RenderOptions& options = {},
                               const SceneLimits& limits = {});
// The same as an upright RGBA image (row 0 = top).
Image render(const Scene& scene, const RenderOptions& options = {}, const SceneLimits& limits = {});

// GL-style names of the enums the scene format uses beyond combiners/state.h.
std::string_view technique_name(Technique t);

}  // namespace ffr
