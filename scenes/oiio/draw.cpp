// scenes/oiio/draw.cpp — scenes/drawing.h's drawings and tiles with OpenImageIO's ImageBufAlgo,
// in libffraster-oiio.so: float RGB ImageBufs, render_line, render_box, render_text, resize and
// paste, then the 8-bit conversion. The layout is scenes/quality_charts.cpp's.
// In: a Drawing, or an image to tile. Out: an Image, a FloatImage, or why not.
#include <stdexcept>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "scenes/oiio/parts.h"

namespace ffr::oiio {

namespace {

namespace IBA = OIIO::ImageBufAlgo;

OIIO::ImageBuf float_buffer(int w, int h) { return OIIO::ImageBuf(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT)); }

OIIO::ROI roi(const std::optional<DrawRect>& r) { return r ? OIIO::ROI(r->x0, r->x1, r->y0, r->y1, 0, 1, 0, 3) : OIIO::ROI(); }

OIIO::ImageBuf from_floats(const FloatImage& img) {
  if (img.width < 1 || img.height < 1 || img.rgb.size() != static_cast<std::size_t>(img.width) * img.height * 3)
    throw std::invalid_argument("an empty or inconsistent float image");
  OIIO::ImageBuf b = float_buffer(img.width, img.height);
  b.set_pixels(OIIO::ROI(0, img.width, 0, img.height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, img.rgb.data());
  return b;
}

FloatImage to_floats(const OIIO::ImageBuf& b) {
  const OIIO::ImageSpec& s = b.spec();
  FloatImage img{s.width, s.height, std::vector<float>(static_cast<std::size_t>(s.width) * s.height * 3)};
  if (!b.get_pixels(OIIO::ROI(0, s.width, 0, s.height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, img.rgb.data()))
    throw std::runtime_error("get_pixels: " + b.geterror());
  return img;
}

// The central half, box-filtered down (or triangle-filtered up) to tile x tile.
FloatImage tile_of(const OIIO::ImageBuf& full, int tile) {
  if (tile < 1) throw std::invalid_argument("a tile needs at least one pixel");
  const int w = full.spec().width, h = full.spec().height;
  const OIIO::ImageBuf c = IBA::cut(full, OIIO::ROI(w / 4, w / 4 + w / 2, h / 4, h / 4 + h / 2, 0, 1, 0, 3));
  const float ratio = static_cast<float>(w / 2) / static_cast<float>(tile);
  return to_floats(IBA::resize(c, ratio > 1 ? "box" : "triangle", std::max(1.0f, ratio), OIIO::ROI(0, tile, 0, tile, 0, 1, 0, 3)));
}

IBA::TextAlignX align(TextAlignX a) {
  switch (a) {
    case TextAlignX::Left: return IBA::TextAlignX::Left;
    case TextAlignX::Right: return IBA::TextAlignX::Right;
    case TextAlignX::Center: return IBA::TextAlignX::Center;
  }
  return IBA::TextAlignX::Left;
}

IBA::TextAlignY align(TextAlignY a) {
  switch (a) {
    case TextAlignY::Baseline: return IBA::TextAlignY::Baseline;
    case TextAlignY::Top: return IBA::TextAlignY::Top;
    case TextAlignY::Bottom: return IBA::TextAlignY::Bottom;
    case TextAlignY::Center: return IBA::TextAlignY::Center;
  }
  return IBA::TextAlignY::Baseline;
}

// One operation onto the canvas. Only text can fail for a reason worth reporting (the font);
// lines, boxes and pastes outside the canvas are simply clipped.
struct Painter {
  OIIO::ImageBuf& b;
  const std::string& font;
  void operator()(const DrawLine& l) const { IBA::render_line(b, l.x1, l.y1, l.x2, l.y2, l.color, false, roi(l.clip)); }
  void operator()(const DrawBox& r) const { IBA::render_box(b, r.x1, r.y1, r.x2, r.y2, r.color, r.fill, roi(r.clip)); }
  void operator()(const DrawText& t) const {
    if (!IBA::render_text(b, t.x, t.y, t.text, t.size, font, t.color, align(t.align_x), align(t.align_y)))
      throw std::runtime_error("render_text: " + b.geterror());
  }
  void operator()(const DrawPaste& p) const { IBA::paste(b, p.x, p.y, 0, 0, from_floats(p.image)); }
};

}  // namespace

bool central_tile_u8(const Image& image, int tile, FloatImage& out, std::string& error) noexcept {
  try {
    if (image.width < 1 || image.height < 1 || image.channels < 3 ||
        image.data.size() != static_cast<std::size_t>(image.width) * image.height * image.channels)
      throw std::invalid_argument("an empty or inconsistent image, or fewer than 3 channels");
    // Only R, G, B: the strides step over an alpha channel if there is one.
    OIIO::ImageBuf b = float_buffer(image.width, image.height);
    b.set_pixels(OIIO::ROI(0, image.width, 0, image.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, image.data.data(), image.channels,
                 static_cast<OIIO::stride_t>(image.width) * image.channels);
    out = tile_of(b, tile);
    return true;
  } catch (const std::exception& e) {
    error = std::string("central_tile: ") + e.what();
    return false;
  }
}

bool central_tile_float(const FloatImage& image, int tile, FloatImage& out, std::string& error) noexcept {
  try {
    out = tile_of(from_floats(image), tile);
    return true;
  } catch (const std::exception& e) {
    error = std::string("central_tile: ") + e.what();
    return false;
  }
}

bool draw(const Drawing& d, Image& out, std::string& error) noexcept {
  try {
    if (d.width < 1 || d.height < 1) throw std::invalid_argument("an empty drawing");
    OIIO::ImageBuf b = float_buffer(d.width, d.height);
    IBA::fill(b, d.background);
    const Painter paint{b, d.font};
    for (const DrawOp& op : d.ops) std::visit(paint, op);
    out.width = d.width;
    out.height = d.height;
    out.channels = 3;
    out.data.assign(static_cast<std::size_t>(d.width) * d.height * 3, 0);
    if (!b.get_pixels(OIIO::ROI(0, d.width, 0, d.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, out.data.data()))
      throw std::runtime_error("get_pixels: " + b.geterror());
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

}  // namespace ffr::oiio
