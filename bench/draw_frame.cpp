// bench/draw_frame.cpp — BM_Frame's whole frame (the default scene of scenes/default_scene.h:
// clear + every pass's draw call) N times on one thread, for profilers, with a checksum of the
// framebuffer. perf and valgrind work on it (bench/README.md).
//   draw_frame [frames=1] [width=1920] [height=1080]
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "raster/draw.h"
#include "scenes/default_scene.h"
#include "scenes/scene.h"

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 1;
  const int w = argc > 2 ? std::atoi(argv[2]) : 1920, h = argc > 3 ? std::atoi(argv[3]) : 1080;
  if (frames < 0 || w <= 0 || h <= 0 || w > 16384 || h > 16384) {
    std::fprintf(stderr, "usage: draw_frame [frames] [width] [height]\n");
    return 2;
  }
  const ffr::Scene scene = ffr::default_scene();
  const std::vector<ffr::Pass> passes = ffr::expand_passes(scene, w, h, 0.0);
  ffr::Framebuffer fb(w, h);
  ffr::DrawOptions o;
  o.threads = 1;
  for (int i = 0; i < frames; ++i) {
    fb.clear_color(scene.clear_color);
    fb.clear_depth(scene.clear_depth);
    for (const ffr::Pass& p : passes) ffr::draw(fb, p.geometry->arrays, p.geometry->indices, p.state, o);
  }
  std::uint64_t sum = 1469598103934665603ull;
  for (const ffr::Rgba8 p : fb.color()) sum = (sum ^ (p.r | p.g << 8 | p.b << 16 | std::uint64_t{p.a} << 24)) * 1099511628211ull;
  std::printf("frame %dx%d x%d: %016llx\n", w, h, frames, static_cast<unsigned long long>(sum));
  return 0;
}
