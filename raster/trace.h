// raster/trace.h — the pixel trace: everything the pipeline computed for every fragment that
// reached one chosen pixel, in GL order (window position and depth, interpolated inputs, each
// texture unit's texel, arguments and output, colour sum, fog, alpha test, depth test, blend).
// In: DrawOptions::trace_pixel and DrawOptions::trace (raster/draw.h). Out: one FragmentTrace
// appended per fragment of that pixel, in submission order. Used by `ffraster --trace-pixel`.
// The trace is a separate code path for the one traced fragment (chosen once per span): the
// hot loops never look at it, and the fragment's result is the same bytes either way.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "combiners/state.h"
#include "raster/texture.h"

namespace ffr {

struct UnitTrace {
  bool enabled = false;          // effective: flagged, texture bound and complete
  BaseFormat format = BaseFormat::Rgba;
  TexCoord coord{};              // as passed to sample(): (s, t, r)/q and derivatives
  double q = 1.0;                // the interpolated q before the division
  Rgba8 texel{};                 // sample() result, components at their GL places
  Rgba8 incoming{};              // the colour entering the unit (PREVIOUS)
  // The unit's COMBINE arguments after operands (legacy modes via their COMBINE form,
  // combiners/texenv.h to_combine): RGB in r, g, b; the alpha argument in a.
  std::array<Rgba8, 3> args{};
  Rgba8 output{};                // the colour leaving the unit (combiners/reference.h texture_unit)
};

struct FragmentTrace {
  std::uint32_t triangle = 0;    // index of the triangle in the draw: first index / 3
  int x = 0, y = 0;              // window position of the pixel (GL order, y up)
  std::array<std::int64_t, 3> edge{};  // edge function values (1/256 px)^2, edge i opposite vertex i
  std::array<double, 3> weight{};      // perspective-correct barycentric weights
  std::uint32_t depth = 0;       // the fragment's window depth, 32-bit unsigned normalized
  Rgba8 primary{}, secondary{};  // interpolated colours, rounded to 8 bits
  double fog_coord = 0.0;        // interpolated fog coordinate c (when fog is on)
  std::uint8_t fog_factor = 255; // f in 8 bits (255: no fog)
  std::uint8_t coverage = 255;   // a smooth primitive's 8-bit coverage (255: whole); after_fog includes it
  std::array<UnitTrace, kMaxTextureUnits> units{};
  Rgba8 after_texturing{}, after_color_sum{}, after_fog{};
  bool alpha_passed = true;
  bool depth_tested = false;     // depth test enabled
  bool depth_passed = true;
  std::uint32_t depth_stored = 0;  // the depth buffer value before this fragment
  bool depth_written = false;
  bool stencil_tested = false;   // stencil test enabled
  bool stencil_passed = true;
  std::uint8_t stencil_stored = 0, stencil_result = 0;  // the stencil value before and after this fragment
  Rgba8 blend_src{}, blend_dst{}, blend_result{};  // blend_result before the colour mask
  Rgba8 result{};                // the pixel after this fragment
  bool written = false;          // passed every test: the colour buffer was updated
};

// A multi-line, human-readable rendering of one trace record.
std::string to_string(const FragmentTrace& t);

}  // namespace ffr
