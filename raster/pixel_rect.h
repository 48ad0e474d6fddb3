// raster/pixel_rect.h — rectangles of fragments from the raster position: glDrawPixels' and
// glCopyPixels' zoomed images (GL 1.5 §3.6.5, §4.3.3) and glBitmap's bits (§3.7).
// In: the image (colours, or a bitmap's bits with one colour), where its lower-left corner lies
// in window coordinates, the zoom, the raster position's values, and the DrawState of the
// per-fragment operations. Out: the framebuffer, as a draw's fragments would leave it.
//
// Which fragments (the declared rule): image pixel (i, j) covers the window rectangle between
// x + zoom_x·i and x + zoom_x·(i + 1) in x, and likewise in y; a fragment is made for every
// window pixel whose centre lies in it, the interval closed at its lower end and open at its
// upper one (so adjacent image pixels never share a fragment, and zoom 1 at an integer-and-a-
// half position maps pixel for pixel). A bitmap is drawn at zoom 1 and makes fragments for its
// 1 bits only. Every fragment takes the raster position's depth (a depth image's own value),
// texture coordinates, fog coordinate and secondary colour (bitmaps' and depth images' fragments
// also its colour); texture units sample at those
// coordinates with zero derivatives. Then the fragment operations are a draw's (texturing, colour
// sum, fog, scissor, alpha, stencil and depth tests, blending or logic op, masks); the polygon
// stipple does not apply, nor does the viewport.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "raster/draw.h"

namespace ffr {

struct PixelRectangle {
  int width = 0, height = 0;
  std::span<const Rgba8> colors;        // width × height, row 0 at the bottom; empty: each takes `color`
  std::span<const std::uint8_t> bits;   // a bitmap: width × height, 1 where a fragment is made
  std::span<const std::uint32_t> depths;  // DEPTH_COMPONENT: width × height 32-bit depths; empty: `depth`
  double x = 0, y = 0;                 // window position of the image's lower-left corner
  float zoom_x = 1, zoom_y = 1;        // glPixelZoom (a bitmap's: 1)
  // The raster position's values, taken by every fragment (GL 1.5 §2.13).
  double depth = 0;                    // window z in [0, 1]
  glm::vec4 color{1, 1, 1, 1};         // a bitmap's fragments' colour
  glm::vec4 secondary{0, 0, 0, 1};
  float fog_coord = 0;                 // the raster position's distance, or its fog coordinate
  std::array<glm::vec4, kMaxTextureUnits> texcoords{};  // s, t, r, q
};

// The fast path: row by row, each row's fragments in chunks through the fragment pipeline.
// Throws std::invalid_argument for a state draw() would refuse.
// samples_passed, when set, has the fragments that pass the alpha, stencil and depth tests added
// (occlusion queries), in both paths.
void draw_pixel_rectangle(Framebuffer& fb, const PixelRectangle& r, const DrawState& state, std::uint64_t* samples_passed = nullptr);
// The reference: every window pixel of each image pixel's bounding box tested against its
// rectangle, each fragment through reference_fragment() (the combiners' rational reference).
void draw_pixel_rectangle_reference(Framebuffer& fb, const PixelRectangle& r, const DrawState& state,
                                    std::uint64_t* samples_passed = nullptr);

// glDrawPixels and glCopyPixels of stencil indices (GL 1.5 §4.3.1): the rectangle's pixels (the
// same rule, r's geometry and zoom) take `values` (width × height) through the write mask, within
// the scissor box; no other fragment operation applies. The reference tests each pixel.
void draw_stencil_rectangle(Framebuffer& fb, const PixelRectangle& r, std::span<const std::uint8_t> values, std::uint8_t write_mask,
                            const DrawState& state);
void draw_stencil_rectangle_reference(Framebuffer& fb, const PixelRectangle& r, std::span<const std::uint8_t> values,
                                      std::uint8_t write_mask, const DrawState& state);

}  // namespace ffr
