// scenes/default_scene.h — the built-in scenes, as builder functions shared by the program, the
// golden tests and the benchmarks: the default scene (the article's figure 9: one bump-mapped
// object lit by a point light, DOT3 on the left, emboss on the right) and the article's figures
// 1-9. Each is scene-file text (scenes/README.md) loaded through the same loader as any file, so
// the built-ins exercise the format and can be saved as examples unchanged.
// In: nothing (every texture is procedural). Out: scene text and loaded Scenes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenes/scene.h"

namespace ffr {

// The default scene's text (1024 x 512).
std::string_view default_scene_text();
Scene default_scene(const SceneLimits& limits = {});

struct Figure {
  std::string file_name;  // "fig1_flat_vs_bumped.png"
  std::string caption;    // one line, for the README and `ffraster figures`
  std::string text;       // the scene file text
};

// Figures 1-9 of the article (docs/article.md): 1 flat vs bumped; 2 the halved height
// map; 3 the inverted, light-shifted height; 4 the embossed sum; 5 emboss over the base texture;
// 6 tangent frames on a mesh; 7 the base texture; 8 the height map and its normal map; 9 DOT3
// beside emboss (the default scene).
const std::vector<Figure>& figures();
Scene figure_scene(const Figure& figure, const SceneLimits& limits = {});

}  // namespace ffr
