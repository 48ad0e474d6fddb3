// scenes/quality_charts.h — the pictures of `ffraster quality`, drawn with OpenImageIO's
// ImageBufAlgo (render_line, render_box, render_text; in the OpenImageIO module, through
// scenes/drawing.h) and DejaVu Sans from Debian's fonts-dejavu-core: no font or digits of our own.
// In: a QualityReport. Out: RGB Images (file order) — the PSNR-against-elevation chart, the
// emboss-shift chart, and the comparison figure (reference, each technique, difference heat maps
// at the grazing and the steep light). Each throws SceneError when the OpenImageIO module
// cannot be loaded (scenes/drawing.h).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "scenes/image_io.h"
#include "scenes/quality.h"

namespace ffr {

// The font's path: FFRASTER_FONT if set, else DejaVuSans.ttf where fonts-dejavu-core puts it.
// Throws SceneError(path, "", ...) naming the package when the file is missing.
std::string chart_font();

struct ChartSeries {
  std::string label;
  std::array<float, 3> color{0, 0, 0};
  std::vector<double> x, y;
  bool dashed = false;
};

struct ChartSpec {
  std::string title, x_label, y_label;
  double x_min = 0, x_max = 1, x_step = 0.1;  // axis range and tick spacing
  double y_min = 0, y_max = 1, y_step = 0.1;
  std::vector<double> x_ticks;                // overrides x_step when given
  std::vector<ChartSeries> series;
  int width = 800, height = 460;
};

// A line chart with markers, grid, tick labels and a legend on the right.
Image line_chart(const ChartSpec& spec);

// PSNR (pooled over azimuths) against light elevation, one line per technique.
Image psnr_chart(const QualityReport& report);
// Emboss and emboss_combine PSNR (pooled over the study's lights) against the shift in texels,
// one line per technique and texture size.
Image shift_chart(const QualityReport& report);
// Per figure light two rows: reference and the techniques' renders, then |render - reference|
// as a heat map (0 black .. 32 or more 8-bit units white) with each PSNR. Each tile is the
// central half of the render, scaled to `tile` pixels (at least 128).
Image comparison_figure(const QualityReport& report, int tile = 128);

}  // namespace ffr
