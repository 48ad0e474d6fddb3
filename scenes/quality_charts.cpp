// scenes/quality_charts.cpp — charts and the comparison figure of `ffraster quality`, drawn into
// OpenImageIO ImageBufs (float RGB, 0..1) with ImageBufAlgo's render_line, render_box and
// render_text, then converted to 8-bit Images. Lines two pixels wide are two one-pixel
// render_line calls a pixel apart (render_line has no width).
#include "scenes/quality_charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "scenes/error.h"

namespace ffr {

namespace {

namespace IBA = OIIO::ImageBufAlgo;
using Color = std::array<float, 3>;

constexpr Color kBlack{0, 0, 0}, kGrid{0.88f, 0.88f, 0.88f}, kAxis{0.25f, 0.25f, 0.25f}, kWhite{1, 1, 1};

// One colour per technique, quality_techniques() order (Okabe-Ito, distinguishable in colour
// blindness): textured grey, emboss orange, emboss_combine vermillion, dot3 blue, dot3_cubemap green.
constexpr Color kTechniqueColors[] = {{0.45f, 0.45f, 0.45f}, {0.90f, 0.62f, 0.0f}, {0.84f, 0.37f, 0.0f},
                                      {0.0f, 0.45f, 0.70f}, {0.0f, 0.62f, 0.45f}};

OIIO::ImageBuf canvas(int w, int h, Color c = kWhite) {
  OIIO::ImageBuf b(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT));
  IBA::fill(b, c);
  return b;
}

void text(OIIO::ImageBuf& b, int x, int y, const std::string& s, int size, Color c = kBlack,
          IBA::TextAlignX ax = IBA::TextAlignX::Left, IBA::TextAlignY ay = IBA::TextAlignY::Baseline) {
  if (!IBA::render_text(b, x, y, s, size, chart_font(), c, ax, ay))
    throw std::runtime_error("render_text: " + b.geterror());
}

void line(OIIO::ImageBuf& b, int x1, int y1, int x2, int y2, Color c, int width = 1) {
  for (int k = 0; k < width; ++k) {
    // Thicken across the line's dominant direction.
    const bool steep = std::abs(y2 - y1) > std::abs(x2 - x1);
    IBA::render_line(b, x1 + (steep ? k : 0), y1 + (steep ? 0 : k), x2 + (steep ? k : 0), y2 + (steep ? 0 : k), c);
  }
}

Image to_image(const OIIO::ImageBuf& b) {
  const OIIO::ImageSpec& s = b.spec();
  Image img = make_image(s.width, s.height, 3, ImageLimits{s.width, s.height});
  if (!b.get_pixels(OIIO::ROI(0, s.width, 0, s.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, img.data.data()))
    throw std::runtime_error("get_pixels: " + b.geterror());
  return img;
}

OIIO::ImageBuf from_image(const Image& img) {
  OIIO::ImageBuf b(OIIO::ImageSpec(img.width, img.height, 3, OIIO::TypeDesc::FLOAT));
  // Only R, G, B: strides step over an alpha channel if there is one.
  const OIIO::stride_t xs = img.channels;
  b.set_pixels(OIIO::ROI(0, img.width, 0, img.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, img.data.data(), xs,
               static_cast<OIIO::stride_t>(img.width) * img.channels);
  return b;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The colour of a difference d (8-bit units) on the heat map: black, blue, red, yellow, white
// at 0, 8, 16, 24 and 32 or more.
Color heat(double d) {
  static constexpr Color stops[] = {{0, 0, 0}, {0.1f, 0.2f, 0.85f}, {0.85f, 0.1f, 0.1f}, {1.0f, 0.85f, 0.0f}, {1, 1, 1}};
  const double u = std::clamp(d / 8.0, 0.0, 4.0);
  const int i = std::min(3, static_cast<int>(u));
  const double f = u - i;
  Color c;
  for (int k = 0; k < 3; ++k) c[k] = static_cast<float>(stops[i][k] * (1 - f) + stops[i + 1][k] * f);
  return c;
}

// The central half of a render (file order), box-filtered down to `tile` pixels a side.
OIIO::ImageBuf tile_of(const OIIO::ImageBuf& full, int tile) {
  const int w = full.spec().width, h = full.spec().height;
  const OIIO::ImageBuf c = IBA::cut(full, OIIO::ROI(w / 4, w / 4 + w / 2, h / 4, h / 4 + h / 2, 0, 1, 0, 3));
  const float ratio = static_cast<float>(w / 2) / static_cast<float>(tile);
  return IBA::resize(c, ratio > 1 ? "box" : "triangle", std::max(1.0f, ratio), OIIO::ROI(0, tile, 0, tile, 0, 1, 0, 3));
}

// "10 degrees": OIIO 2.4's render_text draws bytes, not UTF-8 code points, so the degree sign
// (and the superscript two) come out as other glyphs. Text is kept to ASCII.
std::string degrees(double v) { return fmt("%g", v) + " degrees"; }

}  // namespace

std::string chart_font() {
  if (const char* env = std::getenv("FFRASTER_FONT"); env && *env) {
    if (!std::filesystem::is_regular_file(env)) throw SceneError(env, "", "FFRASTER_FONT names no font file");
    return env;
  }
  static const std::string kPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (!std::filesystem::is_regular_file(kPath))
    throw SceneError(kPath, "", "the charts' font is missing; install the Debian package fonts-dejavu-core (.ci/deps does)");
  return kPath;
}

Image line_chart(const ChartSpec& c) {
  OIIO::ImageBuf b = canvas(c.width, c.height);
  const int left = 70, right = c.width - 205, top = 62, bottom = c.height - 56;
  auto px = [&](double x) { return left + static_cast<int>(std::lround((x - c.x_min) / (c.x_max - c.x_min) * (right - left))); };
  auto py = [&](double y) { return bottom - static_cast<int>(std::lround((y - c.y_min) / (c.y_max - c.y_min) * (bottom - top))); };

  std::vector<double> xt = c.x_ticks;
  if (xt.empty())
    for (double x = c.x_min; x <= c.x_max + 1e-9; x += c.x_step) xt.push_back(x);
  for (double x : xt) {
    line(b, px(x), top, px(x), bottom, kGrid);
    text(b, px(x), bottom + 18, fmt("%g", x), 13, kAxis, IBA::TextAlignX::Center);
  }
  for (double y = c.y_min; y <= c.y_max + 1e-9; y += c.y_step) {
    line(b, left, py(y), right, py(y), kGrid);
    text(b, left - 8, py(y) + 5, fmt("%g", y), 13, kAxis, IBA::TextAlignX::Right);
  }
  IBA::render_box(b, left, top, right, bottom, kAxis);
  text(b, 8, 24, c.title, 16);
  text(b, (left + right) / 2, c.height - 16, c.x_label, 14, kBlack, IBA::TextAlignX::Center);
  // The y label above the axis: render_text cannot rotate.
  text(b, 8, top - 10, c.y_label, 13, kAxis);

  for (const ChartSeries& s : c.series) {
    const OIIO::ROI plot(left + 1, right, top + 1, bottom, 0, 1, 0, 3);
    for (std::size_t i = 0; i + 1 < s.x.size(); ++i) {
      const int x1 = px(s.x[i]), y1 = py(s.y[i]), x2 = px(s.x[i + 1]), y2 = py(s.y[i + 1]);
      if (s.dashed) {
        // Dashes of 6 pixels along the segment.
        const double len = std::hypot(x2 - x1, y2 - y1);
        for (double d = 0; d < len; d += 12) {
          const double e = std::min(len, d + 6);
          auto at = [&](double t, int a, int z) { return static_cast<int>(std::lround(a + (z - a) * t / len)); };
          IBA::render_line(b, at(d, x1, x2), at(d, y1, y2), at(e, x1, x2), at(e, y1, y2), s.color, false, plot);
          IBA::render_line(b, at(d, x1, x2), at(d, y1, y2) + 1, at(e, x1, x2), at(e, y1, y2) + 1, s.color, false, plot);
        }
      } else {
        IBA::render_line(b, x1, y1, x2, y2, s.color, false, plot);
        IBA::render_line(b, x1, y1 + 1, x2, y2 + 1, s.color, false, plot);
      }
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) IBA::render_box(b, px(s.x[i]) - 3, py(s.y[i]) - 3, px(s.x[i]) + 3, py(s.y[i]) + 3, s.color, true, plot);
  }
  int ly = top + 14;
  for (const ChartSeries& s : c.series) {
    // A sample of the line, dashed or not, with its marker.
    for (int k = 0; k < 2; ++k) {
      if (s.dashed) {
        IBA::render_line(b, right + 12, ly - 6 + k, right + 18, ly - 6 + k, s.color);
        IBA::render_line(b, right + 28, ly - 6 + k, right + 34, ly - 6 + k, s.color);
      } else {
        IBA::render_line(b, right + 12, ly - 6 + k, right + 34, ly - 6 + k, s.color);
      }
    }
    IBA::render_box(b, right + 20, ly - 8, right + 26, ly - 2, s.color, true);
    text(b, right + 42, ly, s.label, 13);
    ly += 22;
  }
  return to_image(b);
}

Image psnr_chart(const QualityReport& r) {
  ChartSpec c;
  c.title = "PSNR against the per-pixel reference (bricks on a plane, point light)";
  c.x_label = "light elevation above the surface (degrees)";
  c.y_label = "PSNR (dB), pooled over azimuths";
  c.x_min = 0, c.x_max = 90;
  c.x_ticks = r.options.elevations;
  c.x_ticks.insert(c.x_ticks.begin(), 0.0);
  double lo = 1e300, hi = -1e300;
  const std::vector<ElevationPoint> pts = by_elevation(r);
  const auto& techniques = quality_techniques();
  for (std::size_t t = 0; t < techniques.size(); ++t) {
    ChartSeries s;
    s.label = std::string(technique_name(techniques[t]));
    s.color = kTechniqueColors[t];
    // dot3_cubemap lies on dot3 (within 0.1 dB here): dashed, so that both stay visible.
    s.dashed = techniques[t] == Technique::Textured || techniques[t] == Technique::Dot3Cubemap;
    for (const ElevationPoint& p : pts)
      if (p.technique == techniques[t]) {
        s.x.push_back(p.elevation_deg);
        s.y.push_back(p.error.psnr_db);
        lo = std::min(lo, p.error.psnr_db), hi = std::max(hi, p.error.psnr_db);
      }
    c.series.push_back(std::move(s));
  }
  c.y_step = 5;
  c.y_min = std::floor(lo / 5) * 5, c.y_max = std::max(c.y_min + 5, std::ceil(hi / 5) * 5);
  return line_chart(c);
}

Image shift_chart(const QualityReport& r) {
  ChartSpec c;
  c.title = "Emboss against its shift (pooled over elevations " + fmt("%g", r.options.shift_elevations.front()) + "-" +
            degrees(r.options.shift_elevations.back()) + ")";
  c.x_label = "emboss shift (texels of the height map)";
  c.y_label = "PSNR (dB); legend: technique, height-map size in texels";
  c.x_min = 0, c.x_max = std::ceil(r.options.shifts_texels.back());
  c.x_step = c.x_max <= 4 ? 0.5 : 1;
  double lo = 1e300, hi = -1e300;
  for (const ShiftSummary& s : shift_summaries(r)) {
    ChartSeries cs;
    const bool combine = s.technique == Technique::EmbossCombine;
    cs.label = std::string(technique_name(s.technique)) + ", " + std::to_string(s.texture_size);
    cs.color = kTechniqueColors[combine ? 2 : 1];
    cs.dashed = s.texture_size != r.options.shift_texture_sizes.front();
    cs.x = s.shifts_texels;
    cs.y = s.psnr_db;
    for (double v : s.psnr_db) lo = std::min(lo, v), hi = std::max(hi, v);
    c.series.push_back(std::move(cs));
  }
  c.y_step = hi - lo > 10 ? 2 : 1;
  c.y_min = std::floor(lo / c.y_step) * c.y_step, c.y_max = std::max(c.y_min + c.y_step, std::ceil(hi / c.y_step) * c.y_step);
  return line_chart(c);
}

Image comparison_figure(const QualityReport& r, int tile) {
  // The captions and the scale's labels are laid out for tiles of 128 pixels or more; render_text
  // of OIIO 2.4 aborts on text that leaves the image, so smaller tiles are refused.
  if (tile < 128) throw std::invalid_argument("comparison_figure: tiles must be at least 128 pixels");
  const auto& techniques = quality_techniques();
  const int cols = 1 + static_cast<int>(techniques.size());
  const int gap = 6, label_h = 22, header_h = 30;
  const int panel_h = header_h + 2 * (label_h + tile) + gap;
  const int w = gap + cols * (tile + gap);
  const int h = static_cast<int>(r.panels.size()) * panel_h + gap;
  OIIO::ImageBuf b = canvas(w, h);
  int y0 = 0;
  for (const FigurePanel& p : r.panels) {
    text(b, gap, y0 + 21, "light at elevation " + degrees(p.light.elevation_deg) + ", azimuth " + degrees(p.light.azimuth_deg), 15);
    const int row1 = y0 + header_h + label_h, row2 = row1 + tile + label_h;
    auto put = [&](const OIIO::ImageBuf& t, int col, int y) {
      IBA::paste(b, gap + col * (tile + gap), y, 0, 0, t);
    };
    auto caption = [&](int col, int y, const std::string& s) { text(b, gap + col * (tile + gap) + tile / 2, y - 6, s, 12, kBlack, IBA::TextAlignX::Center); };
    put(tile_of(from_image(p.reference), tile), 0, row1);
    caption(0, row1, "reference (double)");
    for (std::size_t i = 0; i < techniques.size(); ++i) {
      const int col = 1 + static_cast<int>(i);
      put(tile_of(from_image(p.renders[i]), tile), col, row1);
      caption(col, row1, std::string(technique_name(techniques[i])));
      const int fw = p.renders[i].width, fh = p.renders[i].height;
      OIIO::ImageBuf hm(OIIO::ImageSpec(fw, fh, 3, OIIO::TypeDesc::FLOAT));
      for (int y = 0; y < fh; ++y)
        for (int x = 0; x < fw; ++x) {
          const Color c = heat(p.differences[i][static_cast<std::size_t>(y) * fw + x]);
          hm.setpixel(x, y, c.data(), 3);
        }
      put(tile_of(hm, tile), col, row2);
      caption(col, row2, fmt("%.1f dB", p.errors[i].psnr_db) + fmt(", MAE %.1f", p.errors[i].mae));
    }
    // The heat map's scale, under the reference.
    const int bx = gap, by = row2 + 8, bw = tile, bh = 16;
    for (int x = 0; x < bw; ++x) IBA::render_line(b, bx + x, by, bx + x, by + bh, heat(32.0 * x / (bw - 1)));
    IBA::render_box(b, bx, by, bx + bw - 1, by + bh, kAxis);
    text(b, bx, by + bh + 16, "0", 12);
    text(b, bx + bw / 2, by + bh + 16, "16", 12, kBlack, IBA::TextAlignX::Center);
    text(b, bx + bw, by + bh + 16, "32+", 12, kBlack, IBA::TextAlignX::Right);
    text(b, bx, by + bh + 34, "8-bit units, mean", 12);
    text(b, bx, by + bh + 50, "of R, G, B; below:", 12);
    text(b, bx, by + bh + 66, "PSNR, MAE", 12);
    caption(0, row2, "|difference|");
    y0 += panel_h;
  }
  return to_image(b);
}

}  // namespace ffr
