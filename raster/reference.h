// raster/reference.h — the reference paths' shared step: one fragment through the per-fragment
// operations by the combiners' rational reference (draw_reference() and the pixel rectangles'
// reference, raster/pixel_rect.h).
// In: the draw's ShadeState, a fragment's values and window depth. Out: the framebuffer's pixel,
// depth and stencil values, the passed-samples count.
#pragma once

#include <cstdint>

#include "combiners/reference.h"
#include "raster/fragment.h"
#include "raster/framebuffer.h"

namespace ffr {

void reference_fragment(const ShadeState& sh, Framebuffer& fb, int px, int py, std::uint32_t z, const ref::Fragment& f,
                        std::uint64_t* samples_passed);

}  // namespace ffr
