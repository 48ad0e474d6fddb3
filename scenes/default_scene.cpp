// scenes/default_scene.cpp — the built-in scenes as scene-file text (see default_scene.h).
// The bricks are procedural (scenes/texgen.h), 256 x 256, tiled by uv_scale; their height map
// feeds the emboss passes and, through scenes/normalmap.h, the DOT3 normal map.
#include "scenes/default_scene.h"

namespace ffr {

namespace {

// Figure 9, and the default scene: the same sphere, light and bricks in two halves.
constexpr std::string_view kDefault = R"json({
  "description": "The article's figure 9: one bump-mapped sphere lit by a point light; DOT3 on the left, emboss on the right.",
  "framebuffer": {"width": 1024, "height": 512, "clear_color": [0.08, 0.08, 0.1, 1]},
  "textures": {
    "bricks": {"generator": {"pattern": "bricks", "size": 256}, "min_filter": "linear_mipmap_linear", "mag_filter": "linear"},
    "bricks_height": {"generator": {"pattern": "bricks", "size": 256, "output": "height"},
                      "min_filter": "linear_mipmap_linear", "mag_filter": "linear"},
    "bricks_normal": {"generator": {"pattern": "bricks", "size": 256, "output": "height"}, "normal_map": {"strength": 3},
                      "min_filter": "linear_mipmap_linear", "mag_filter": "linear"}
  },
  "meshes": {"ball": {"builtin": "sphere", "segments": 64, "rings": 32}},
  "camera": {"eye": [0, 0, 3.1], "target": [0, 0, 0], "fov_y": 45},
  "light": {"type": "point", "position": [-2.5, 2.0, 2.5], "orbit": {"axis": [0, 1, 0], "center": [0, 0, 0]}},
  "objects": [
    {"description": "DOT3: the tangent-space light vector in the primary colour, DOT3_RGB with the normal map, MODULATE with the bricks",
     "mesh": "ball", "technique": "dot3", "region": [0, 0, 0.5, 1], "uv_scale": [4, 2],
     "textures": {"base": "bricks", "normal": "bricks_normal"}},
    {"description": "Emboss, NeHe 22's three passes: H/2, then (1-H)/2 shifted towards the light with ONE/ONE, then the bricks with DST_COLOR/SRC_COLOR",
     "mesh": "ball", "technique": "emboss", "region": [0.5, 0, 0.5, 1], "uv_scale": [4, 2], "emboss_shift": 0.008,
     "textures": {"base": "bricks", "height": "bricks_height"}}
  ]
}
)json";

constexpr std::string_view kFlatVsBumped = R"json({
  "description": "Figure 1: the same sphere without (left, textured and vertex-lit) and with bump mapping (right, DOT3).",
  "framebuffer": {"width": 1024, "height": 512, "clear_color": [0.08, 0.08, 0.1, 1]},
  "textures": {
    "bricks": {"generator": {"pattern": "bricks", "size": 256}, "min_filter": "linear_mipmap_linear"},
    "bricks_normal": {"generator": {"pattern": "bricks", "size": 256, "output": "height"}, "normal_map": {"strength": 3},
                      "min_filter": "linear_mipmap_linear"}
  },
  "meshes": {"ball": {"builtin": "sphere", "segments": 64, "rings": 32}},
  "camera": {"eye": [0, 0, 3.1]},
  "light": {"position": [-2.5, 2.0, 2.5]},
  "objects": [
    {"mesh": "ball", "technique": "textured", "region": [0, 0, 0.5, 1], "uv_scale": [4, 2], "textures": {"base": "bricks"}},
    {"mesh": "ball", "technique": "dot3", "region": [0.5, 0, 0.5, 1], "uv_scale": [4, 2],
     "textures": {"base": "bricks", "normal": "bricks_normal"}}
  ]
}
)json";

// Figures 2-5: the emboss passes one by one on a flat wall facing the camera, lit from the top
// left, so that each stage is seen as an image.
constexpr std::string_view kEmbossStage = R"json({
  "description": "@WHAT@",
  "framebuffer": {"width": 512, "height": 512, "clear_color": [0, 0, 0, 1]},
  "textures": {
    "bricks": {"generator": {"pattern": "bricks", "size": 256}, "min_filter": "linear_mipmap_linear"},
    "bricks_height": {"generator": {"pattern": "bricks", "size": 256, "output": "height"}, "min_filter": "linear_mipmap_linear"}
  },
  "meshes": {"wall": {"builtin": "plane", "segments": 8}},
  "camera": {"eye": [0, 0, 3], "projection": "orthographic", "height": 2},
  "light": {"position": [-2.5, 2.5, 3], "ambient": 0.25},
  "objects": [
    {"mesh": "wall", "technique": "emboss", "stage": "@STAGE@", "uv_scale": [2, 2], "emboss_shift": 0.006,
     "textures": {"base": "bricks", "height": "bricks_height"}}
  ]
}
)json";

std::string emboss_stage(std::string_view stage, std::string_view what) {
  std::string s(kEmbossStage);
  auto put = [&](std::string_view key, std::string_view value) {
    const auto at = s.find(key);
    s.replace(at, key.size(), value);
  };
  put("@WHAT@", what);
  put("@STAGE@", stage);
  return s;
}

constexpr std::string_view kFrames = R"json({
  "description": "Figure 6, as the article draws it: one triangle and the tangent frames of its three vertices as lines: tangent (red, increasing u), bitangent (green, increasing v), normal (blue).",
  "framebuffer": {"width": 512, "height": 512, "clear_color": [0.08, 0.08, 0.1, 1]},
  "meshes": {"triangle": {
    "positions": [[-0.9, -0.6, 0.0], [0.9, -0.5, 0.15], [0.1, 0.8, -0.1]],
    "normals": [[-0.15, -0.1, 1.0], [0.2, -0.05, 1.0], [0.0, 0.2, 1.0]],
    "texcoords": [[[0.0, 0.0], [1.0, 0.1], [0.45, 1.0]]]}},
  "camera": {"eye": [0.7, -2.0, 3.0], "target": [0.05, 0.05, 0], "up": [0, 0, 1]},
  "light": {"position": [1, -3, 4], "ambient": 0.15},
  "objects": [
    {"mesh": "triangle", "technique": "tangent_frames", "color": [0.55, 0.55, 0.6, 1], "frame_length": 0.45, "frame_width": 3}
  ]
}
)json";

constexpr std::string_view kBase = R"json({
  "description": "Figure 7: the base texture, texel for pixel (passes layer: a clip-space quad, REPLACE, NEAREST).",
  "framebuffer": {"width": 256, "height": 256},
  "textures": {"bricks": {"generator": {"pattern": "bricks", "size": 256}, "min_filter": "nearest", "mag_filter": "nearest"}},
  "meshes": {"screen": {"builtin": "quad"}},
  "passes": [{"mesh": "screen", "units": [{"texture": "bricks", "env": {"mode": "replace"}}]}]
}
)json";

constexpr std::string_view kBump = R"json({
  "description": "Figure 8: the bump map: the height map (left) and the normal map computed from it (right), texel for pixel.",
  "framebuffer": {"width": 512, "height": 256},
  "textures": {
    "height": {"generator": {"pattern": "bricks", "size": 256, "output": "height"}, "min_filter": "nearest", "mag_filter": "nearest"},
    "normal": {"generator": {"pattern": "bricks", "size": 256, "output": "height"}, "normal_map": {"strength": 3},
               "min_filter": "nearest", "mag_filter": "nearest"}
  },
  "meshes": {"screen": {"builtin": "quad"}},
  "passes": [
    {"mesh": "screen", "viewport": [0, 0, 256, 256], "units": [{"texture": "height", "env": {"mode": "replace"}}]},
    {"mesh": "screen", "viewport": [256, 0, 256, 256], "units": [{"texture": "normal", "env": {"mode": "replace"}}]}
  ]
}
)json";

}  // namespace

std::string_view default_scene_text() { return kDefault; }

Scene default_scene(const SceneLimits& limits) { return parse_scene(kDefault, "<default scene>", "", limits); }

const std::vector<Figure>& figures() {
  static const std::vector<Figure> f = {
      {"fig1_flat_vs_bumped.png", "flat (textured, vertex-lit) vs bumped (DOT3)", std::string(kFlatVsBumped)},
      {"fig2_halved_height.png", "the halved height map H/2",
       emboss_stage("halved", "Figure 2: the halved height map H/2 (emboss pass 1).")},
      {"fig3_inverted_shifted.png", "the inverted height (1-H)/2, shifted towards the light",
       emboss_stage("inverted", "Figure 3: the inverted height (1-H)/2 sampled at coordinates shifted towards the light (emboss pass 2 alone).")},
      {"fig4_embossed.png", "the embossed sum H/2 + (1-H')/2",
       emboss_stage("sum", "Figure 4: the embossed sum H/2 + (1-H')/2 (passes 1 and 2, ONE/ONE).")},
      {"fig5_emboss_base.png", "emboss over the base texture",
       emboss_stage("full", "Figure 5: emboss over the base texture (pass 3, DST_COLOR/SRC_COLOR).")},
      {"fig6_tangent_frames.png", "one triangle's tangent frames as lines (T red, B green, N blue)", std::string(kFrames)},
      {"fig7_base_texture.png", "the base texture", std::string(kBase)},
      {"fig8_bump_map.png", "the height map and its normal map", std::string(kBump)},
      {"fig9_dot3_vs_emboss.png", "DOT3 (left) beside emboss (right): the default scene", std::string(kDefault)},
  };
  return f;
}

Scene figure_scene(const Figure& figure, const SceneLimits& limits) {
  return parse_scene(figure.text, "<" + figure.file_name + ">", "", limits);
}

}  // namespace ffr
