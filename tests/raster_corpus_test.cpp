// tests/raster_corpus_test.cpp — the fast scanline path against the per-pixel reference on a
// seeded corpus of random draws (tests/random_case.h): random triangles of every kind (on pixel
// centres, slivers, shared-edge meshes, huge, off-screen, crossing the near plane, behind the
// eye, NaN/inf/1e30), random states (culling, flat shading, the 8 depth functions and the mask,
// depth range, viewports, up to 8 textured units with random environments and samplers, colour
// sum, fog, alpha test, blending, colour masks) and multi-pass draws over the same geometry.
// Requirement: identical colour and depth buffers, byte for byte — no tolerance.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstring>

#include "random_case.h"

namespace {

using namespace ffr;

struct Outcome {
  std::size_t triangles = 0, fragments_differ = 0;
  bool equal = true;
  std::string first;
};

void render(const gen::RandomCase& c, Framebuffer& fb, bool reference) {
  fb.clear_color(c.clear_color);
  fb.clear_depth(c.clear_depth);
  for (const gen::Pass& p : c.passes) {
    if (reference) draw_reference(fb, p.vertices, p.indices, p.state);
    else {
      DrawOptions o;
      o.threads = 1;
      draw(fb, p.vertices, p.indices, p.state, o);
    }
  }
}

std::string describe_first_difference(const Framebuffer& a, const Framebuffer& b) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Rgba8 p = a.pixel(x, y), q = b.pixel(x, y);
      if (!(p == q) || a.depth_at(x, y) != b.depth_at(x, y)) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "pixel (%d,%d): fast (%d,%d,%d,%d) depth %u, reference (%d,%d,%d,%d) depth %u", x, y, p.r, p.g, p.b,
                      p.a, a.depth_at(x, y), q.r, q.g, q.b, q.a, b.depth_at(x, y));
        return buf;
      }
    }
  return {};
}

void run_corpus(std::uint64_t first_seed, int cases, const gen::CaseOptions& options, std::size_t min_triangles) {
  std::size_t triangles = 0, changed = 0, textured = 0;
  int failures = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::uint64_t> seeds = gen::corpus_seeds(first_seed, static_cast<std::uint64_t>(cases));
  for (const std::uint64_t seed : seeds) {
    const gen::RandomCase c = gen::random_case(seed, options);
    gen::print_replayed(seed, c);
    triangles += c.triangle_count();
    Framebuffer fast(c.width, c.height), ref(c.width, c.height);
    render(c, fast, false);
    render(c, ref, true);
    for (Rgba8 p : fast.color()) changed += !(p == c.clear_color);
    for (const gen::Pass& p : c.passes)
      for (int u = 0; u < kMaxTextureUnits; ++u)
        textured += p.state.fragment.units[u].enabled && p.state.textures[u] && p.state.textures[u]->complete(p.state.samplers[u]);
    const bool equal = std::memcmp(fast.color().data(), ref.color().data(), fast.color().size_bytes()) == 0 &&
                       std::memcmp(fast.depth().data(), ref.depth().data(), fast.depth().size_bytes()) == 0;
    if (!equal) {
      ADD_FAILURE() << "seed " << seed << " (" << c.width << "x" << c.height << ", " << c.passes.size() << " passes, " << c.triangle_count()
                    << " triangles): " << describe_first_difference(fast, ref) << "\n  state of pass 0: " << to_string(c.passes[0].state.fragment)
                    << "\n  replay it: FFRASTER_SEED=" << seed;
      if (++failures >= 5) break;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("corpus from seed %llu: %zu cases, %zu triangles, %zu pixels changed, %zu textured units, %.2f s\n",
              static_cast<unsigned long long>(seeds.front()), seeds.size(), triangles, changed, textured, s);
  if (!gen::replaying()) {
    EXPECT_GE(triangles, min_triangles);
  }
}

TEST(RasterCorpus, FastEqualsReferenceFullStates) {
  run_corpus(1, 8000, {}, 100000);
}

TEST(RasterCorpus, FastEqualsReferenceVertexStageStates) {
  gen::CaseOptions o;
  o.lighting = true;
  o.texgen = true;
  o.clip_planes = true;
  o.lines = true;
  o.stencil = true;
  run_corpus(0x4C000000, 3000, o, 30000);
}

TEST(RasterCorpus, FastEqualsReferenceCoverageAndDepthOnly) {
  gen::CaseOptions o;
  o.textures = false;
  o.fragment_ops = false;
  o.max_size = 64;
  o.max_triangles = 16;
  run_corpus(1000000, 4000, o, 100000);
}

}  // namespace
