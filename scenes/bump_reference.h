// scenes/bump_reference.h — the lighting that bump mapping approximates, per pixel, in double:
// the stage that `ffraster quality` measures every technique against.
// In: a Scene, one of its objects (its mesh, transform, region, base texture and colour), the
// name of a height texture and the normal-map strength s (scenes/normalmap.h), a framebuffer size.
// Out: for each pixel the object covers, base · colour · max(0, n · l) with no 8-bit step, where
//   n = normalize(-s dH/du, -s dH/dv, 1): the height field's normal in tangent space, from the
//       gradient of the BILINEAR height map at the pixel's texture coordinate (level 0, in height
//       units per texel, as the normal map's slopes are), and
//   l = the unit light vector per pixel in the pixel's tangent frame: L_object - P (point light;
//       the direction for a directional one) with P, T, B, N interpolated perspective-correctly
//       to the pixel centre and the frame re-orthonormalised there.
// Coverage comes from raster itself (see bump_reference.cpp), so it is exactly the techniques'.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace ffr {

// An image in double, file order (row 0 at the top, as Image), RGB in 8-bit units / 255.
struct ReferenceImage {
  int width = 0, height = 0;
  std::vector<glm::dvec3> rgb;        // width * height; (0, 0, 0) where not covered
  std::vector<std::uint8_t> covered;  // 1 where the object covers the pixel (and its barycentrics are finite)
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

struct BumpReferenceParams {
  std::string height;     // a 2D texture of the scene: H = its first component / 255
  double strength = 1.0;  // s of the normal map the DOT3 techniques use
  double time = 0.0;      // animation phase (light orbit, spin), as RenderOptions::time
};

// The object's triangles drawn once through raster's draw() with the techniques' matrices,
// viewport, culling and depth test, each triangle's index in its colour: per pixel (file order)
// the index of the triangle that won, or -1. Exposed for tests (coverage equals a render's).
std::vector<std::int64_t> triangle_ids(const Scene& scene, const Object& object, int width, int height, double time = 0.0);

// Throws std::invalid_argument when the height or base texture is missing, not 2D, or wraps with
// CLAMP or CLAMP_TO_BORDER (the reference samples without a border colour), or when the mesh
// has no texture coordinates.
ReferenceImage bump_reference(const Scene& scene, const Object& object, const BumpReferenceParams& params, int width,
                              int height);

// The bilinear height (first component / 255) of level 0 at (s, t) and its gradient in height
// units per texel along s and t (GL's LINEAR: u = s W - 1/2; the gradient is that of the bilinear
// patch the point falls in). Exposed for tests.
struct HeightSample {
  double h = 0, dh_du = 0, dh_dv = 0;
};
HeightSample bilinear_height(const TexImage& level, const SamplerState& sampler, double s, double t);

}  // namespace ffr
