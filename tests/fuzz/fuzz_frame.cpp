// tests/fuzz/fuzz_frame.cpp — libFuzzer target for raster::Frame: the input steers the random
// case generator of the differential tests (tests/random_case.h: textured multi-unit states
// with every environment and sampler, blending, alpha test, fog, depth functions and masks,
// triangles of every kind including NaN, infinite and 1e30 coordinates, multi-pass draws over
// the same geometry) and adds scissored, masked colour and depth clears between the passes, on
// one thread or two, with either schedule (draw.h Schedule); the contract: never
// undefined behaviour, never a hang, and the frame's bytes equal the per-pixel reference's
// (draw_reference() and the Framebuffer clears one after another) byte for byte.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>

#include "raster/frame.h"
#include "random_case.h"

namespace {

struct Clear {
  bool depth = false;
  ffr::Rgba8 color{};
  std::array<bool, 4> mask{};
  double value = 1.0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

Clear random_clear(ffr::gen::Rng& r, int w, int h) {
  Clear c;
  c.depth = r.chance(40);
  c.color = ffr::gen::random_rgba(r);
  for (bool& m : c.mask) m = r.chance(70);
  c.value = r.unit();
  c.x0 = r.range(-4, w), c.y0 = r.range(-4, h);
  c.x1 = c.x0 + r.range(0, w + 8), c.y1 = c.y0 + r.range(0, h + 8);
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ffr;
  gen::Rng r(std::span<const std::uint8_t>(data, size));
  gen::CaseOptions o;
  o.max_size = 40;       // up to three bands of kBandRows rows
  o.max_passes = 4;
  o.max_triangles = 6;   // the reference tests every pixel of each bounding box
  o.lighting = o.texgen = o.clip_planes = o.lines = o.stencil = true;  // the vertex stage, lines, polygon modes, stencil
  const gen::RandomCase c = gen::random_case(r, o);
  std::vector<std::vector<Clear>> clears(c.passes.size() + 1);
  for (auto& list : clears)
    while (list.size() < 2 && r.chance(30)) list.push_back(random_clear(r, c.width, c.height));

  Framebuffer frame_fb(c.width, c.height), ref(c.width, c.height);
  for (Framebuffer* fb : {&frame_fb, &ref}) {
    fb->clear_color(c.clear_color);
    fb->clear_depth(c.clear_depth);
  }
  // One thread (each draw at once), or two with either schedule: the bands (draws recorded,
  // executed at flush()) or the owners (each draw at once, in stripes of rows per thread).
  FrameOptions fo;
  const int mode = r.range(0, 2);
  fo.threads = mode == 0 ? 1 : 2;
  fo.schedule = mode == 2 ? Schedule::Owners : Schedule::Bands;
  Frame frame(frame_fb, fo);
  for (std::size_t i = 0; i <= c.passes.size(); ++i) {
    for (const Clear& k : clears[i]) {
      if (k.depth) {
        frame.clear_depth(k.value, k.x0, k.y0, k.x1, k.y1);
        ref.clear_depth(k.value, k.x0, k.y0, k.x1, k.y1);
      } else {
        frame.clear_color(k.color, k.mask, k.x0, k.y0, k.x1, k.y1);
        ref.clear_color(k.color, k.mask, k.x0, k.y0, k.x1, k.y1);
        if (k.mask[3]) {  // and the stencil, with the colour's red as value and green as write mask
          frame.clear_stencil(k.color.r, k.color.g, k.x0, k.y0, k.x1, k.y1);
          ref.clear_stencil(k.color.r, k.color.g, k.x0, k.y0, k.x1, k.y1);
        }
      }
    }
    if (i == c.passes.size()) break;
    const gen::Pass& p = c.passes[i];
    frame.draw(p.vertices, p.indices, p.state);
    draw_reference(ref, p.vertices, p.indices, p.state);
  }
  frame.flush();
  if (std::memcmp(frame_fb.color().data(), ref.color().data(), ref.color().size_bytes()) != 0 ||
      std::memcmp(frame_fb.depth().data(), ref.depth().data(), ref.depth().size_bytes()) != 0 ||
      std::memcmp(frame_fb.stencil().data(), ref.stencil().data(), ref.stencil().size_bytes()) != 0)
    std::abort();  // the frame and the reference disagree
  return 0;
}
