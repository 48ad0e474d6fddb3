// raster/select.h — selection (GL 1.5 §5.2): which of a draw's primitives would be rasterized
// and the window depths they reach, without rasterizing them.
// In: a draw's vertex arrays, indices and DrawState. Out: whether any primitive survives
// clipping (the clip volume and the enabled user clip planes) and culling, and the least and
// greatest window z of the clipped primitives' vertices.
//
// Each primitive is clipped in homogeneous coordinates (double, Sutherland–Hodgman against
// −w ≤ x, y, z ≤ w, the user planes in eye coordinates); a polygon's facing is the sign of the
// clipped polygon's window area, as a draw culls it; a point is inside when its vertex is.
// Window z = (z/w)·(f − n)/2 + (n + f)/2 with the draw's depth range.
#pragma once

#include <cstdint>
#include <span>

#include "raster/draw.h"

namespace ffr {

struct SelectionDepths {
  bool hit = false;
  double min = 1.0, max = 0.0;  // window z in [0, 1], when hit
};

// The draw's primitives as draw() takes them (triangles, points, lines, line strips with
// restarts); std::invalid_argument where draw() would refuse the indices.
SelectionDepths selection_depths(const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state);

}  // namespace ffr
