// scenes/quality_charts.cpp — charts and the comparison figure of `ffraster quality`, laid out
// as drawing operations (scenes/drawing.h) that OpenImageIO's ImageBufAlgo draws in the module:
// lines, boxes and text on a float RGB canvas (0..1), and the renders' tiles. Lines two pixels
// wide are two one-pixel lines a pixel apart (render_line has no width).
#include "scenes/quality_charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "scenes/drawing.h"
#include "scenes/error.h"

namespace ffr {

namespace {

using Color = DrawColor;

constexpr Color kBlack{0, 0, 0}, kGrid{0.88f, 0.88f, 0.88f}, kAxis{0.25f, 0.25f, 0.25f};

// One colour per technique, quality_techniques() order (Okabe-Ito, distinguishable in colour
// blindness): textured grey, emboss orange, emboss_combine vermillion, dot3 blue, dot3_cubemap green.
constexpr Color kTechniqueColors[] = {{0.45f, 0.45f, 0.45f}, {0.90f, 0.62f, 0.0f}, {0.84f, 0.37f, 0.0f},
                                      {0.0f, 0.45f, 0.70f}, {0.0f, 0.62f, 0.45f}};

// A white canvas in the charts' font.
Drawing canvas(int w, int h) {
  Drawing d;
  d.width = w;
  d.height = h;
  d.font = chart_font();
  return d;
}

void text(Drawing& d, int x, int y, const std::string& s, int size, Color c = kBlack, TextAlignX ax = TextAlignX::Left,
          TextAlignY ay = TextAlignY::Baseline) {
  d.ops.push_back(DrawText{x, y, s, size, c, ax, ay});
}

void line(Drawing& d, int x1, int y1, int x2, int y2, Color c, std::optional<DrawRect> clip = {}) {
  d.ops.push_back(DrawLine{x1, y1, x2, y2, c, clip});
}

void box(Drawing& d, int x1, int y1, int x2, int y2, Color c, bool fill = false, std::optional<DrawRect> clip = {}) {
  d.ops.push_back(DrawBox{x1, y1, x2, y2, c, fill, clip});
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
  Drawing d = canvas(c.width, c.height);
  const int left = 70, right = c.width - 205, top = 62, bottom = c.height - 56;
  auto px = [&](double x) { return left + static_cast<int>(std::lround((x - c.x_min) / (c.x_max - c.x_min) * (right - left))); };
  auto py = [&](double y) { return bottom - static_cast<int>(std::lround((y - c.y_min) / (c.y_max - c.y_min) * (bottom - top))); };

  std::vector<double> xt = c.x_ticks;
  if (xt.empty())
    for (double x = c.x_min; x <= c.x_max + 1e-9; x += c.x_step) xt.push_back(x);
  for (double x : xt) {
    line(d, px(x), top, px(x), bottom, kGrid);
    text(d, px(x), bottom + 18, fmt("%g", x), 13, kAxis, TextAlignX::Center);
  }
  for (double y = c.y_min; y <= c.y_max + 1e-9; y += c.y_step) {
    line(d, left, py(y), right, py(y), kGrid);
    text(d, left - 8, py(y) + 5, fmt("%g", y), 13, kAxis, TextAlignX::Right);
  }
  box(d, left, top, right, bottom, kAxis);
  text(d, 8, 24, c.title, 16);
  text(d, (left + right) / 2, c.height - 16, c.x_label, 14, kBlack, TextAlignX::Center);
  // The y label above the axis: render_text cannot rotate.
  text(d, 8, top - 10, c.y_label, 13, kAxis);

  const DrawRect plot{left + 1, right, top + 1, bottom};
  for (const ChartSeries& s : c.series) {
    for (std::size_t i = 0; i + 1 < s.x.size(); ++i) {
      const int x1 = px(s.x[i]), y1 = py(s.y[i]), x2 = px(s.x[i + 1]), y2 = py(s.y[i + 1]);
      if (s.dashed) {
        // Dashes of 6 pixels along the segment.
        const double len = std::hypot(x2 - x1, y2 - y1);
        for (double t0 = 0; t0 < len; t0 += 12) {
          const double t1 = std::min(len, t0 + 6);
          auto at = [&](double t, int a, int z) { return static_cast<int>(std::lround(a + (z - a) * t / len)); };
          line(d, at(t0, x1, x2), at(t0, y1, y2), at(t1, x1, x2), at(t1, y1, y2), s.color, plot);
          line(d, at(t0, x1, x2), at(t0, y1, y2) + 1, at(t1, x1, x2), at(t1, y1, y2) + 1, s.color, plot);
        }
      } else {
        line(d, x1, y1, x2, y2, s.color, plot);
        line(d, x1, y1 + 1, x2, y2 + 1, s.color, plot);
      }
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) box(d, px(s.x[i]) - 3, py(s.y[i]) - 3, px(s.x[i]) + 3, py(s.y[i]) + 3, s.color, true, plot);
  }
  int ly = top + 14;
  for (const ChartSeries& s : c.series) {
    // A sample of the line, dashed or not, with its marker.
    for (int k = 0; k < 2; ++k) {
      if (s.dashed) {
        line(d, right + 12, ly - 6 + k, right + 18, ly - 6 + k, s.color);
        line(d, right + 28, ly - 6 + k, right + 34, ly - 6 + k, s.color);
      } else {
        line(d, right + 12, ly - 6 + k, right + 34, ly - 6 + k, s.color);
      }
    }
    box(d, right + 20, ly - 8, right + 26, ly - 2, s.color, true);
    text(d, right + 42, ly, s.label, 13);
    ly += 22;
  }
  return draw(d);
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
  Drawing d = canvas(w, h);
  int y0 = 0;
  for (const FigurePanel& p : r.panels) {
    text(d, gap, y0 + 21, "light at elevation " + degrees(p.light.elevation_deg) + ", azimuth " + degrees(p.light.azimuth_deg), 15);
    const int row1 = y0 + header_h + label_h, row2 = row1 + tile + label_h;
    auto put = [&](FloatImage t, int col, int y) { d.ops.push_back(DrawPaste{gap + col * (tile + gap), y, std::move(t)}); };
    auto caption = [&](int col, int y, const std::string& s) { text(d, gap + col * (tile + gap) + tile / 2, y - 6, s, 12, kBlack, TextAlignX::Center); };
    put(central_tile(p.reference, tile), 0, row1);
    caption(0, row1, "reference (double)");
    for (std::size_t i = 0; i < techniques.size(); ++i) {
      const int col = 1 + static_cast<int>(i);
      put(central_tile(p.renders[i], tile), col, row1);
      caption(col, row1, std::string(technique_name(techniques[i])));
      // The heat map at full size only while it is tiled: at --size 4096 it is 200 MB.
      const int fw = p.renders[i].width, fh = p.renders[i].height;
      FloatImage hm{fw, fh, std::vector<float>(static_cast<std::size_t>(fw) * fh * 3)};
      for (std::size_t k = 0; k < static_cast<std::size_t>(fw) * fh; ++k) {
        const Color c = heat(p.differences[i][k]);
        std::copy(c.begin(), c.end(), hm.rgb.begin() + static_cast<std::ptrdiff_t>(3 * k));
      }
      put(central_tile(hm, tile), col, row2);
      caption(col, row2, fmt("%.1f dB", p.errors[i].psnr_db) + fmt(", MAE %.1f", p.errors[i].mae));
    }
    // The heat map's scale, under the reference.
    const int bx = gap, by = row2 + 8, bw = tile, bh = 16;
    for (int x = 0; x < bw; ++x) line(d, bx + x, by, bx + x, by + bh, heat(32.0 * x / (bw - 1)));
    box(d, bx, by, bx + bw - 1, by + bh, kAxis);
    text(d, bx, by + bh + 16, "0", 12);
    text(d, bx + bw / 2, by + bh + 16, "16", 12, kBlack, TextAlignX::Center);
    text(d, bx + bw, by + bh + 16, "32+", 12, kBlack, TextAlignX::Right);
    text(d, bx, by + bh + 34, "8-bit units, mean", 12);
    text(d, bx, by + bh + 50, "of R, G, B; below:", 12);
    text(d, bx, by + bh + 66, "PSNR, MAE", 12);
    caption(0, row2, "|difference|");
    y0 += panel_h;
  }
  return draw(d);
}

}  // namespace ffr
