// scenes/drawing.h — a picture as a list of drawing operations, the form in which
// scenes/quality_charts.cpp lays out the charts of `ffraster quality` and OpenImageIO's
// ImageBufAlgo (render_line, render_box, render_text, resize, paste) draws them, in the module
// (scenes/oiio_module.h). The canvas is float RGB in [0, 1], row 0 at the top, converted to an
// 8-bit Image at the end. Internal to scenes/ and the module; not installed.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "scenes/image.h"

namespace ffr {

using DrawColor = std::array<float, 3>;

// Pixels x0 <= x < x1, y0 <= y < y1 (OIIO's ROI).
struct DrawRect {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  friend bool operator==(const DrawRect&, const DrawRect&) = default;
};

// An RGB image of floats, row 0 at the top: the heat maps before they are tiled, and tiles.
struct FloatImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  // width * height * 3
  friend bool operator==(const FloatImage&, const FloatImage&) = default;
};

// A one-pixel line through both end points; outside `clip` nothing is drawn.
struct DrawLine {
  int x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  DrawColor color{};
  std::optional<DrawRect> clip;
};

// A rectangle's outline (or, filled, its inside) from corner to corner, both included.
struct DrawBox {
  int x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  DrawColor color{};
  bool fill = false;
  std::optional<DrawRect> clip;
};

enum class TextAlignX { Left, Right, Center };
enum class TextAlignY { Baseline, Top, Bottom, Center };

// Text in the drawing's font, `size` pixels high, anchored at (x, y) as the alignments say.
struct DrawText {
  int x = 0, y = 0;
  std::string text;
  int size = 13;
  DrawColor color{};
  TextAlignX align_x = TextAlignX::Left;
  TextAlignY align_y = TextAlignY::Baseline;
};

// `image` copied with its top left at (x, y).
struct DrawPaste {
  int x = 0, y = 0;
  FloatImage image;
};

using DrawOp = std::variant<DrawLine, DrawBox, DrawText, DrawPaste>;

struct Drawing {
  int width = 0, height = 0;
  DrawColor background{1, 1, 1};
  std::string font;         // a TrueType file (scenes/quality_charts.h chart_font())
  std::vector<DrawOp> ops;  // in order, each over the ones before
};

// The central half of an image (the pixels from a quarter to three quarters of each side)
// resized to tile x tile: a box filter when it shrinks, a triangle filter when it grows.
// From 8 bits (the first three channels, v -> v / 255) or from floats. Throws SceneError when
// the OpenImageIO module cannot be loaded, std::runtime_error when OIIO fails.
FloatImage central_tile(const Image& image, int tile);
FloatImage central_tile(const FloatImage& image, int tile);

// The drawing as an 8-bit RGB Image (each channel clamped and rounded). Throws as central_tile.
Image draw(const Drawing& drawing);

// Throws the SceneError central_tile and draw would throw when the module cannot be loaded: for
// a caller to fail before long work whose result is a drawing.
void check_can_draw();

}  // namespace ffr
