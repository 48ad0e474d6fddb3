// raster/traverse.h — scanline traversal: the rows of one band of a set-up triangle -> spans of
// covered pixels (GL 1.5 §3.5.1 point sampling with the ownership rule of raster/setup.h).
// In: a TriangleSetup and a band of rows. Out: Span{y, x0, x1} per row with covered pixels,
// bottom row first. Exact: the same pixels as testing E >= t at every centre.
#pragma once

#include "raster/setup.h"

namespace ffr {

// Pixels x0 .. x1-1 of row y (window coordinates, y up).
struct Span {
  int y = 0, x0 = 0, x1 = 0;
};

// The rows of a band: the unit of parallel work (raster/draw.cpp). 16 rows keep 8 bands busy
// on a 128-row framebuffer and make the per-band edge-walker start (three divisions per
// triangle) negligible against the pixels of a band.
inline constexpr int kBandRows = 16;

// Writes the spans of rows [y_begin, y_end) (at most kBandRows rows) to out; returns how many.
// A box narrower than kDirectWidth pixels is tested pixel by pixel (the definition), any other
// by the edge walkers; traverse_walkers() always walks (raster_coverage_test compares them).
inline constexpr int kDirectWidth = 8;
int traverse(const TriangleSetup& t, int y_begin, int y_end, Span* out);
int traverse_walkers(const TriangleSetup& t, int y_begin, int y_end, Span* out);

}  // namespace ffr
