// tests/raster_pixel_rect_test.cpp — pixel rectangles (raster/pixel_rect.h: glDrawPixels,
// glCopyPixels, glBitmap):
//   * which window pixels an image pixel makes fragments for, by hand: zoom 1 at integer,
//     half-integer and other positions, zoom 2, 1/2 and 3/2, negative zooms (mirrored), a bitmap;
//   * draw_pixel_rectangle() == draw_pixel_rectangle_reference() byte for byte (colour, depth,
//     stencil) for random images (colours, depths, both), positions, zooms and bitmaps, and
//     draw_stencil_rectangle() == its reference, under the corpus's random states
//     (textures sampled at the raster position, fog, alpha, stencil and depth tests, blending,
//     logic ops, masks, scissor boxes), over framebuffers the corpus has drawn into.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <optional>
#include <random>

#include "raster/fixed.h"
#include "raster/pixel_rect.h"
#include "raster/pixels.h"
#include "random_case.h"

namespace {

using namespace ffr;

// A w × 1 image whose pixel i has red i + 1, drawn at (x, 0) with zoom z into a 16 × 1 buffer:
// the red of each window pixel (0 where no fragment came).
std::vector<int> reds(int w, double x, float z) {
  std::vector<Rgba8> img;
  for (int i = 0; i < w; ++i) img.push_back({static_cast<std::uint8_t>(i + 1), 0, 0, 255});
  Framebuffer fb(16, 1);
  PixelRectangle r;
  r.width = w;
  r.height = 1;
  r.colors = img;
  r.x = x;
  r.y = 0;
  r.zoom_x = z;
  draw_pixel_rectangle(fb, r, DrawState{});
  std::vector<int> out;
  for (int px = 0; px < 16; ++px) out.push_back(fb.pixel(px, 0).r);
  return out;
}

TEST(RasterPixelRect, WhichPixelsByHand) {
  using V = std::vector<int>;
  EXPECT_EQ(reds(3, 2.0, 1), (V{0, 0, 1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(reds(3, 2.5, 1), (V{0, 0, 1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));  // [2.5, 3.5) holds 2.5
  EXPECT_EQ(reds(3, 2.6, 1), (V{0, 0, 0, 1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(reds(3, 1.4, 1), (V{0, 1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(reds(3, 1.0, 2), (V{0, 1, 1, 2, 2, 3, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(reds(6, 0.0, 0.5f), (V{2, 4, 6, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));  // [0.5, 1), [1.5, 2), …
  EXPECT_EQ(reds(4, 0.0, 1.5f), (V{1, 2, 2, 3, 4, 4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(reds(3, 5.0, -1), (V{0, 0, 3, 2, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));  // pixel 0 covers [4, 5)
  EXPECT_EQ(reds(2, 6.0, -2), (V{0, 0, 2, 2, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(reds(3, -1.0, 1), (V{2, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));  // off the left edge
  // A bitmap: its 1 bits in the raster colour, zoom ignored.
  Framebuffer fb(8, 2);
  const std::uint8_t bits[8] = {1, 0, 1, 1, 0, 1, 0, 0};
  PixelRectangle b;
  b.width = 4;
  b.height = 2;
  b.bits = bits;
  b.x = 2;
  b.y = 0;
  b.zoom_x = 3;
  b.color = {0, 1, 0, 1};
  draw_pixel_rectangle(fb, b, DrawState{});
  std::string got;
  for (int y = 1; y >= 0; --y)
    for (int x = 0; x < 8; ++x) got += fb.pixel(x, y).g ? '#' : '.';
  EXPECT_EQ(got, "...#....""..#.##..");
}

// DEPTH_COMPONENT and STENCIL_INDEX images unpacked: every unsigned byte and short exactly
// k · (2^32 − 1)/(2^b − 1) (an integer), 32-bit values as they are, floats clamped and rounded,
// signed values by table 2.9; stencil indices' low 8 bits, floats rounded.
TEST(RasterPixelRect, DepthAndStencilUnpacking) {
  const pixels::Store st{false, 0, 0, 0, 1};
  std::vector<std::uint8_t> ub(256);
  for (int k = 0; k < 256; ++k) ub[k] = static_cast<std::uint8_t>(k);
  std::vector<std::uint32_t> d(65536);
  pixels::unpack_depth(pixels::Type::UnsignedByte, 256, 1, ub.data(), st, d.data());
  for (int k = 0; k < 256; ++k) ASSERT_EQ(d[k], static_cast<std::uint32_t>(k) * 16843009u) << k;
  std::vector<std::uint16_t> us(65536);
  for (int k = 0; k < 65536; ++k) us[k] = static_cast<std::uint16_t>(k);
  pixels::unpack_depth(pixels::Type::UnsignedShort, 65536, 1, us.data(), st, d.data());
  for (int k = 0; k < 65536; ++k) ASSERT_EQ(d[k], static_cast<std::uint32_t>(k) * 65537u) << k;
  const std::uint32_t ui[3] = {0, 123456789u, 0xFFFFFFFFu};
  pixels::unpack_depth(pixels::Type::UnsignedInt, 3, 1, ui, st, d.data());
  EXPECT_EQ(d[1], 123456789u);
  EXPECT_EQ(d[2], 0xFFFFFFFFu);
  const float f[5] = {-1.0f, 0.0f, 0.5f, 2.0f, std::numeric_limits<float>::quiet_NaN()};
  pixels::unpack_depth(pixels::Type::Float, 5, 1, f, st, d.data());
  EXPECT_EQ(d[0], 0u);
  EXPECT_EQ(d[2], depth_from_unit(0.5));
  EXPECT_EQ(d[3], 0xFFFFFFFFu);
  EXPECT_EQ(d[4], 0u);
  const std::int16_t ss[3] = {-32768, 0, 32767};  // (2c + 1)/(2^16 − 1): -1 -> 0, 0 -> 1/65535, 1
  pixels::unpack_depth(pixels::Type::Short, 3, 1, ss, st, d.data());
  EXPECT_EQ(d[0], 0u);
  EXPECT_EQ(d[1], depth_from_unit(1.0 / 65535.0));
  EXPECT_EQ(d[2], 0xFFFFFFFFu);
  const std::uint16_t si[3] = {0x1234, 0x00FF, 0xFF00};
  std::uint8_t out[3];
  pixels::unpack_stencil(pixels::Type::UnsignedShort, 3, 1, si, st, out);
  EXPECT_EQ(out[0], 0x34);
  EXPECT_EQ(out[1], 0xFF);
  EXPECT_EQ(out[2], 0x00);
  const float sf[3] = {2.5f, -1.0f, 300.4f};
  pixels::unpack_stencil(pixels::Type::Float, 3, 1, sf, st, out);
  EXPECT_EQ(out[0], 3);    // nearest, ties away from zero
  EXPECT_EQ(out[1], 255);  // -1's low 8 bits
  EXPECT_EQ(out[2], 44);   // 300's
}

// 3D images (GL 1.5 §3.8.1): image k begins (skip_images + k) image strides in, a stride being
// (image_height or h) rows of the 2D layout, rows aligned; extent_3d() ends at the last pixel.
TEST(RasterPixelRect, ImageStrideAndVolumeExtent) {
  using pixels::Format, pixels::Type;
  pixels::Store st;  // alignment 4
  // RGB bytes, 3 wide: rows of 9 bytes padded to 12.
  EXPECT_EQ(pixels::image_stride(Format::Rgb, Type::UnsignedByte, 3, 2, st), std::optional<std::size_t>(24));
  EXPECT_EQ(pixels::extent_3d(Format::Rgb, Type::UnsignedByte, 3, 2, 1, st), std::optional<std::size_t>(21));
  EXPECT_EQ(pixels::extent_3d(Format::Rgb, Type::UnsignedByte, 3, 2, 4, st), std::optional<std::size_t>(3 * 24 + 21));
  st.image_height = 5;  // five rows per image, of which two are read
  EXPECT_EQ(pixels::image_stride(Format::Rgb, Type::UnsignedByte, 3, 2, st), std::optional<std::size_t>(60));
  st.skip_images = 2, st.skip_rows = 1, st.skip_pixels = 1;
  EXPECT_EQ(pixels::extent_3d(Format::Rgb, Type::UnsignedByte, 3, 2, 3, st), std::optional<std::size_t>(4 * 60 + 12 + 3 + 21));
  st.row_length = 10;  // 30 bytes per row, padded to 32
  EXPECT_EQ(pixels::image_stride(Format::Rgb, Type::UnsignedByte, 3, 2, st), std::optional<std::size_t>(160));
  EXPECT_EQ(pixels::image_stride(Format::Rgba, Type::Float, 1, 1, pixels::Store{}), std::optional<std::size_t>(16));
  EXPECT_EQ(pixels::extent_3d(Format::Rgba, Type::UnsignedByte, 4, 4, 0, st), std::optional<std::size_t>(0));
  // Overflow is refused rather than wrapped.
  pixels::Store huge;
  huge.skip_images = 1 << 30, huge.image_height = 1 << 30, huge.row_length = 1 << 30;
  EXPECT_EQ(pixels::extent_3d(Format::Rgba, Type::Float, 4, 4, 1 << 30, huge), std::nullopt);
}

// Pixel transfer: the table path == the per-pixel formula for every 8-bit value of every
// component under random scales, biases and maps; indices shifted both ways and offset.
TEST(RasterPixelRect, PixelTransferTablesAndIndices) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<float> sc(-2, 3), bi(-1, 1), unit(0, 1);
  for (int trial = 0; trial < 60; ++trial) {
    pixels::PixelTransfer t;
    for (int c = 0; c < 4; ++c) t.scale[c] = sc(rng), t.bias[c] = bi(rng);
    t.map_color = trial % 2 == 1;
    for (auto& m : t.rgba_maps) {
      m.resize(1 + rng() % 256);
      for (float& v : m) v = unit(rng);
    }
    std::vector<Rgba8> px(256);
    for (int k = 0; k < 256; ++k) px[k] = {static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(255 - k), static_cast<std::uint8_t>(k * 7), static_cast<std::uint8_t>(k * 13)};
    std::vector<Rgba8> fast = px;
    pixels::transfer_colors(t, fast);
    for (int k = 0; k < 256; ++k) ASSERT_TRUE(fast[k] == pixels::transfer_color_reference(t, px[k])) << trial << " " << k;
    // The formula itself for red: (k/255)·scale + bias, clamped, (mapped), to 8 bits.
    for (int k = 0; k < 256; ++k) {
      float v = static_cast<float>(k) / 255.0f * t.scale[0] + t.bias[0];
      v = v > 0 ? (v < 1 ? v : 1) : 0;
      if (t.map_color) v = t.rgba_maps[0][static_cast<std::size_t>(std::nearbyint(static_cast<double>(v) * static_cast<double>(t.rgba_maps[0].size() - 1)))];
      ASSERT_EQ(fast[k].r, static_cast<std::uint8_t>(std::nearbyint(static_cast<double>(v) * 255.0))) << trial << " " << k;
    }
  }
  pixels::PixelTransfer t;
  t.index_shift = 3, t.index_offset = -2;
  EXPECT_EQ(pixels::shifted_index(t, 5), 38);
  t.index_shift = -2, t.index_offset = 1;
  EXPECT_EQ(pixels::shifted_index(t, 13), 4);
  EXPECT_EQ(pixels::shifted_index(t, -5), -1);  // arithmetic: -5 >> 2 = -2
  t.map_stencil = true;
  t.stencil_map = {10, 20, 30, 40};
  const long long k[2] = {12, 15};  // -> 4 and 4: & 3 = 0 -> 10
  std::uint8_t out[2];
  pixels::transfer_stencil(t, k, out);
  EXPECT_EQ(out[0], 10);
  EXPECT_EQ(out[1], 10);
}

TEST(RasterPixelRect, FastEqualsReferenceUnderRandomStates) {
  gen::CaseOptions o;
  o.max_size = 40;
  o.stencil = true;
  o.non_finite = false;
  std::mt19937_64 rng(9);
  const float zooms[] = {1, 1, 2, 0.5f, -1, 1.5f, -2.5f, 3, 0.75f, -0.5f};
  int failures = 0, cases = 0;
  long fragments_drawn = 0;
  std::uint64_t samples = 0;
  for (const std::uint64_t seed : gen::corpus_seeds(0x50000000, 4000)) {
    const gen::RandomCase c = gen::random_case(seed, o);
    gen::print_replayed(seed, c);
    Framebuffer fb(c.width, c.height);
    fb.clear_color(c.clear_color);
    fb.clear_depth(c.clear_depth);
    // The corpus's passes leave colour, depth and stencil to test against.
    for (std::size_t k = 0; k + 1 < c.passes.size(); ++k) draw(fb, c.passes[k].vertices, c.passes[k].indices, c.passes[k].state);
    const DrawState& state = c.passes.back().state;
    PixelRectangle r;
    r.width = 1 + static_cast<int>(rng() % 24);
    r.height = 1 + static_cast<int>(rng() % 24);
    std::vector<Rgba8> img(static_cast<std::size_t>(r.width * r.height));
    std::vector<std::uint8_t> bits(img.size()), stencil(img.size());
    std::vector<std::uint32_t> depths(img.size());
    for (auto& d : depths) d = static_cast<std::uint32_t>(rng());
    for (auto& s : stencil) s = static_cast<std::uint8_t>(rng());
    for (auto& p : img) p = {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
                             static_cast<std::uint8_t>(rng())};
    for (auto& b : bits) b = rng() % 3 != 0;
    // Colours (glDrawPixels of colour), bits (glBitmap), depths (of DEPTH_COMPONENT), or both.
    switch (rng() % 5) {
      case 0: r.bits = bits; break;
      case 1: r.depths = depths; break;
      case 2: r.depths = depths, r.colors = img; break;
      default: r.colors = img;
    }
    std::uniform_real_distribution<double> pos(-10, 45), unit(0, 1);
    r.x = rng() % 2 ? std::floor(pos(rng)) + (rng() % 2 ? 0.5 : 0.0) : pos(rng);
    r.y = rng() % 2 ? std::floor(pos(rng)) : pos(rng);
    r.zoom_x = zooms[rng() % 10];
    r.zoom_y = zooms[rng() % 10];
    r.depth = unit(rng);
    r.color = {unit(rng), unit(rng), unit(rng), unit(rng)};
    r.secondary = {unit(rng), unit(rng), unit(rng), 1};
    r.fog_coord = static_cast<float>(unit(rng) * 2);
    for (auto& t : r.texcoords) t = {unit(rng) * 3 - 1, unit(rng) * 3 - 1, unit(rng), rng() % 3 ? 1.0 : 0.5 + unit(rng)};
    Framebuffer a = fb, b = fb;
    std::uint64_t na = 0, nb = 0;
    draw_pixel_rectangle(a, r, state, &na);
    draw_pixel_rectangle_reference(b, r, state, &nb);
    if (na != nb && ++failures <= 5) ADD_FAILURE() << "seed " << seed << ": " << na << " samples passed, the reference " << nb;
    samples += na;
    // And the stencil indices of the same rectangle, through a random write mask.
    const auto mask = static_cast<std::uint8_t>(rng());
    draw_stencil_rectangle(a, r, stencil, mask, state);
    draw_stencil_rectangle_reference(b, r, stencil, mask, state);
    ++cases;
    for (std::size_t i = 0; i < fb.color().size(); ++i) fragments_drawn += !(a.color()[i] == fb.color()[i]);
    if (!(a == b) && ++failures <= 5) ADD_FAILURE() << "seed " << seed << ": fast and reference differ";
  }
  std::printf("%d rectangles, %ld pixels changed, %llu samples passed, %d differ\n", cases, fragments_drawn,
              static_cast<unsigned long long>(samples), failures);
  EXPECT_EQ(failures, 0);
  EXPECT_GT(fragments_drawn, 30000);
}

}  // namespace
