// scenes/normalmap.h — height map -> normal map, for DOT3 (docs/article.md §5).
// In: a greyscale height image (first channel, H = byte / 255), top row first.
// Out: an RGB image of unit normals n = normalize(-dH/du * s, -dH/dv * s, 1), packed per
// component as byte = floor(127.5 n + 128) = round-half-up(255 (0.5 + 0.5 n)), computed in double.
// u runs right (+x) and v UP the image (towards row 0), as the texture is uploaded (t = 1 at the
// top row), so green is the +v (bitangent) direction and blue the normal.
// A flat map gives (128, 128, 255): 127.5 + 127.5 * 0 = 127.5 rounds half up to 128, and
// 127.5 + 127.5 * 1 = 255 exactly.
#pragma once

#include <cstdint>

#include "scenes/image_io.h"

namespace ffr {

enum class HeightGradient : std::uint8_t {
  // dH/du = (H[x+1] - H[x-1]) / 2
  CentralDifference,
  // Sobel, divided by 8 so that a linear ramp gives the same slope as central differences:
  // dH/du = ((H[x+1,y-1] - H[x-1,y-1]) + 2 (H[x+1,y] - H[x-1,y]) + (H[x+1,y+1] - H[x-1,y+1])) / 8
  Sobel,
};

enum class HeightEdges : std::uint8_t {
  Wrap,   // neighbours across an edge come from the opposite edge (for REPEAT textures)
  Clamp,  // neighbours across an edge repeat the edge texel
};

struct NormalMapOptions {
  // s: slopes are measured in height units (0..1) per texel, so at s = 1 a rise of the full
  // height range over one texel tilts the normal by 45 degrees. Must be finite.
  double strength = 1.0;
  HeightGradient gradient = HeightGradient::CentralDifference;
  HeightEdges edges = HeightEdges::Wrap;
  friend bool operator==(const NormalMapOptions&, const NormalMapOptions&) = default;
};

// Throws std::invalid_argument on an empty image or a non-finite strength.
Image height_to_normal_map(const Image& height, const NormalMapOptions& options = {});

// The packing above, exposed for tests and callers that pack their own vectors:
// floor(127.5 c + 128) clamped to [0, 255], for c in [-1, 1].
std::uint8_t pack_signed_unit(double c);

}  // namespace ffr
