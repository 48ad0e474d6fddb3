// raster/texture_ref.h — the reference texel lookup: GL 1.5 §3.8.6-§3.8.9 written out one
// equation at a time, slow and obviously right, the oracle for raster/texture.cpp.
// In: a complete Texture, its SamplerState, one TexCoord. Out: the filtered texel.
// It applies the same declared quantisation (raster/README.md "Texture sampling": texel
// coordinates and weights in 1/256, λ in 1/256, one rounding of the filtered value, ties to
// even) but shares no code with the fast path: coordinates are exact 2^-64 fixed point in
// 128-bit integers, wraps are GL's formulas on s, λ comes from std::log2, and the filter is a
// loop over texels with double weights (exact: every weight is a multiple of 2^-24). Depth
// textures: sums of integer weights times D_t in 128 bits, and r in depth units from the exact
// product r·2^64·(2^32 − 1) (the fast path shifts a 56-bit product by r's exponent).
#pragma once

#include <array>
#include <cstdint>

#include "raster/texture.h"

namespace ffr::ref {

// λ in 1/256 units for a 2D level-base size and derivatives of s and t (eq. 3.18 with the
// exact ρ, bias and clamps not applied): round(256·log2 ρ), ±2^26 for ρ = 0 or infinite.
std::int32_t texture_lambda_fx(double dsdx, double dtdx, double dsdy, double dtdy, int width, int height);
// The same for a 3D level: dx = (∂s/∂x, ∂t/∂x, ∂r/∂x), dy likewise, ρ with the w = depth·r terms.
std::int32_t texture_lambda_fx_3d(const std::array<double, 3>& dx, const std::array<double, 3>& dy, int width, int height, int depth);

// The texel sample() must return for this fragment.
Rgba8 sample_texture(const Texture& tex, const SamplerState& s, const TexCoord& tc);

}  // namespace ffr::ref
