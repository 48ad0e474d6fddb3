// scenes/quality.h — how close each bump-mapping technique comes to the lighting it approximates:
// the measurement behind `ffraster quality`.
// In: QualityOptions (framebuffer size, brick texture sizes, normal-map strength, the light sweep,
// the emboss shifts). Out: a QualityReport — per technique and light position the error of the
// technique's 8-bit render against scenes/bump_reference.h's double reference over the covered
// pixels (PSNR and mean absolute error in 8-bit units), the emboss shift sweep, and the images
// of the two figure lights — and its JSON text.
//
// The measured scene: a 2 x 2 plane (8 x 8 cells, T = +x, B = +y, N = +z) filling an orthographic
// camera's view, the procedural bricks once across it, textures LINEAR without mipmaps (the
// reference filters level 0 bilinearly), a point light at distance 4 from the plane's centre at
// a given elevation (from the plane) and azimuth (from +x towards +y), no ambient, white colour.
#pragma once

#include <string>
#include <vector>

#include "scenes/bump_reference.h"
#include "scenes/image_io.h"
#include "scenes/scene.h"

namespace ffr {

// The error of an 8-bit render against a reference over the covered pixels, R, G and B.
struct ErrorStats {
  std::int64_t pixels = 0;  // covered pixels
  double mse = 0;           // mean squared error, 8-bit units squared
  double mae = 0;           // mean absolute error, 8-bit units
  double psnr_db = 0;       // 10 log10(255^2 / mse); kPsnrCap when mse is 0
};
inline constexpr double kPsnrCap = 99.0;

// Throws std::invalid_argument when the sizes differ or the image has fewer than 3 channels.
ErrorStats compare_to_reference(const Image& rendered, const ReferenceImage& reference);
// PSNR of pooled squared errors (several renders measured as one).
ErrorStats pool(const std::vector<ErrorStats>& parts);
// Per pixel (file order) the mean over R, G, B of |render - reference| in 8-bit units; 0 where
// the reference is not covered.
std::vector<double> abs_difference(const Image& rendered, const ReferenceImage& reference);

struct LightPosition {
  double elevation_deg = 45;  // above the plane: 0 grazing, 90 overhead
  double azimuth_deg = 0;     // from +x (the tangent) towards +y
};

struct QualityOptions {
  int size = 512;            // the square framebuffer's side in pixels
  int texture_size = 256;    // bricks for the technique sweep (2 pixels per texel at 512)
  double strength = 3;       // the normal map's and the reference's slope scale (the default scene's)
  int threads = 0;           // raster threads (0: OpenMP's default)
  std::vector<double> elevations{5, 10, 20, 30, 45, 60, 75, 90};
  std::vector<double> azimuths{30, 120, 210, 300};  // one azimuth at 90 degrees (they coincide)
  double emboss_shift_texels = 2;                   // the techniques' shift in the sweep (NeHe 22's)
  // The emboss shift study: each shift at each texture size, lit from `shift_elevations` x
  // `azimuths`, for emboss and emboss_combine.
  std::vector<double> shifts_texels{0.25, 0.5, 0.75, 1, 1.25, 1.5, 2, 2.5, 3, 3.5, 4};
  std::vector<int> shift_texture_sizes{256, 128};
  std::vector<double> shift_elevations{10, 30, 60};
  LightPosition grazing{10, 120}, steep{60, 120};   // the comparison figure's two lights
};

// The techniques measured, in chart order: "textured" (the floor: no relief at all), "emboss",
// "emboss_combine", "dot3", "dot3_cubemap".
const std::vector<Technique>& quality_techniques();

struct QualityRecord {
  Technique technique{};
  LightPosition light;
  ErrorStats error;
};

struct ShiftRecord {
  Technique technique{};
  int texture_size = 0;
  double shift_texels = 0;
  LightPosition light;
  ErrorStats error;
};

// One figure light: the reference and each technique's render, with the differences.
struct FigurePanel {
  LightPosition light;
  Image reference;                          // the reference rounded to bytes, RGBA
  std::vector<Image> renders;               // in quality_techniques() order
  std::vector<std::vector<double>> differences;
  std::vector<ErrorStats> errors;
};

struct QualityReport {
  QualityOptions options;
  std::vector<QualityRecord> records;       // technique x light
  std::vector<ShiftRecord> shifts;          // technique x texture size x shift x light
  std::vector<FigurePanel> panels;          // grazing, steep
};

// The measured scene (see above) with one object per technique of quality_techniques(), in that
// order, all over the whole view, and the light at `light`.
Scene quality_scene(int texture_size, double strength, LightPosition light);
void set_light(Scene& scene, LightPosition light);

// Throws std::invalid_argument on options out of range (size < 8, empty sweeps, ...).
QualityReport measure_quality(const QualityOptions& options);

// Pooled over azimuths: PSNR per technique and elevation (the chart's points).
struct ElevationPoint {
  Technique technique{};
  double elevation_deg = 0;
  ErrorStats error;
};
std::vector<ElevationPoint> by_elevation(const QualityReport& report);

// Pooled over the study's lights: per technique and texture size, PSNR per shift, the best
// shift, and the shifts within 0.5 dB and 1 dB of it (how flat the optimum is).
struct ShiftSummary {
  Technique technique{};
  int texture_size = 0;
  std::vector<double> shifts_texels, psnr_db;
  double best_shift = 0, best_psnr_db = 0;
  double within_half_db[2] = {0, 0}, within_one_db[2] = {0, 0};  // [lowest, highest] shift
  std::vector<double> best_shift_by_elevation;  // per options.shift_elevations
};
std::vector<ShiftSummary> shift_summaries(const QualityReport& report);

// quality.json: the options, every record, the pooled points and the shift summaries.
std::string quality_json(const QualityReport& report, double seconds);

}  // namespace ffr
