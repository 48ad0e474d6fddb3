// bench/fillrate.cpp — fill rate of the canonical states (bench/canonical.h), ffraster beside
// Mesa's llvmpipe in the same binary, plus a triangle-size sweep.
//   BM_Fill/<state>   ffraster draw() into a 1920×1080 framebuffer, threads from OMP_NUM_THREADS
//   BM_Mesa/<state>   the same through OSMesa, LP_NUM_THREADS set from OMP_NUM_THREADS
//   BM_TriangleSize/<pixels>  random triangles of about that many pixels (modulate state)
//   BM_Frame          the default scene (scenes/default_scene.h: DOT3 and emboss bump mapping)
//                     at 1920×1080, frames per second: clear + every pass in one raster Frame
//   BM_FrameByDraw    the same with each pass a draw() of its own
//   BM_MesaFrame      the same draw calls through OSMesa
// items_per_second counts pixels; the sweep also reports triangles per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <string_view>

#include "bench/canonical.h"
#include "raster/draw.h"
#include "raster/frame.h"
#ifdef FFRASTER_HAVE_SCENES
#include "scenes/default_scene.h"
#include "scenes/scene.h"
#endif
#ifdef FFRASTER_HAVE_OSMESA
#include "mesa_peer.h"
#endif

namespace {

using namespace ffr;

int thread_count() {
  const char* v = std::getenv("OMP_NUM_THREADS");
  const int n = v ? std::atoi(v) : 1;
  return n > 0 ? n : 1;
}

// Draws per flush in the fill benchmarks: a frame of many draws, as a real one reaches the
// rasterizer (llvmpipe bins a whole scene before it rasterizes; a flush per quad would charge it
// its per-scene cost every time).
constexpr int kDrawsPerFlush = 40;

void BM_Fill(benchmark::State& st, const char* name) {
  bench::Canonical c(name);
  Framebuffer fb(bench::kWidth, bench::kHeight);
  fb.clear_color({0, 0, 0, 0});
  FrameOptions fo;
  fo.threads = thread_count();
  auto frame = [&] {
    ffr::Frame f(fb, fo);
    for (int i = 0; i < kDrawsPerFlush; ++i) f.draw(c.vertices, c.indices, c.state);
    f.flush();
  };
  frame();  // warm-up
  for (auto _ : st) {
    frame();
    benchmark::DoNotOptimize(fb.color().data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations() * kDrawsPerFlush * bench::kWidth * bench::kHeight);
  st.counters["threads"] = thread_count();
  st.counters["draws/flush"] = kDrawsPerFlush;
}

#ifdef FFRASTER_HAVE_OSMESA
mesa::Context& mesa_context() {
  static std::unique_ptr<mesa::Context> ctx = [] {
    mesa::set_threads(thread_count());
    auto c = std::make_unique<mesa::Context>(bench::kWidth, bench::kHeight);
    c->cache_textures_by_address(true);  // the benchmarks' textures never change
    return c;
  }();
  return *ctx;
}

void BM_Mesa(benchmark::State& st, const char* name) {
  bench::Canonical c(name);
  mesa::Context& ctx = mesa_context();
  ctx.clear({0, 0, 0, 0});
  ctx.draw(c.vertices, c.indices, c.state);  // the first draw of a state compiles its shader
  ctx.pixels();
  for (auto _ : st) {
    for (int i = 0; i < kDrawsPerFlush; ++i) ctx.draw(c.vertices, c.indices, c.state);
    benchmark::DoNotOptimize(ctx.pixels().data());  // glFinish
  }
  st.SetItemsProcessed(st.iterations() * kDrawsPerFlush * bench::kWidth * bench::kHeight);
  st.counters["threads"] = thread_count();
  st.counters["draws/flush"] = kDrawsPerFlush;
  st.SetLabel(ctx.renderer());
}
#endif

// 20,000 random triangles of roughly `area` pixels each, anywhere in the framebuffer, in one
// draw of the modulate state.
struct RandomTriangles {
  static constexpr int kCount = 20000;
  bench::Canonical c{"modulate"};
  VertexArrays v;
  std::vector<std::uint32_t> idx;
  explicit RandomTriangles(double area) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<float> pos(-0.9f, 0.9f), ang(0.0f, 6.2831853f);
    // An equilateral-ish triangle of the given area in pixels, converted to clip space.
    const float side = static_cast<float>(std::sqrt(4.0 * area / std::sqrt(3.0)));
    for (int i = 0; i < kCount; ++i) {
      const float cx = pos(rng), cy = pos(rng), a0 = ang(rng);
      for (int k = 0; k < 3; ++k) {
        const float a = a0 + static_cast<float>(k) * 2.0943951f;
        const float r = side / std::sqrt(3.0f);
        const glm::vec4 p{cx + r * std::cos(a) * 2.0f / bench::kWidth, cy + r * std::sin(a) * 2.0f / bench::kHeight, 0, 1};
        v.positions.push_back(p);
        v.colors.push_back({1, 1, 1, 1});
        // The canonical mapping: 4 repeats of the 256² texture across the screen.
        v.texcoords[0].push_back({2 * p.x + 2, 2 * p.y + 2, 0, 1});
        idx.push_back(static_cast<std::uint32_t>(idx.size()));
      }
    }
  }
};

void triangle_counters(benchmark::State& st, double area) {
  const double n = static_cast<double>(st.iterations()) * RandomTriangles::kCount;
  st.counters["Mtri/s"] = benchmark::Counter(n / 1e6, benchmark::Counter::kIsRate);
  st.counters["Mpix/s"] = benchmark::Counter(n * area / 1e6, benchmark::Counter::kIsRate);
  st.counters["threads"] = thread_count();
}

void BM_TriangleSize(benchmark::State& st) {
  const double area = static_cast<double>(st.range(0));
  const RandomTriangles t(area);
  Framebuffer fb(bench::kWidth, bench::kHeight);
  DrawOptions o;
  o.threads = thread_count();
  for (auto _ : st) {
    draw(fb, t.v, t.idx, t.c.state, o);
    benchmark::DoNotOptimize(fb.color().data());
  }
  triangle_counters(st, area);
}

#ifdef FFRASTER_HAVE_OSMESA
// The same triangles through OSMesa: one glDrawElements from client arrays, then glFinish.
void BM_MesaTriangleSize(benchmark::State& st) {
  const double area = static_cast<double>(st.range(0));
  const RandomTriangles t(area);
  mesa::Context& ctx = mesa_context();
  ctx.clear({0, 0, 0, 0});
  ctx.draw(t.v, t.idx, t.c.state);
  ctx.pixels();
  for (auto _ : st) {
    ctx.draw(t.v, t.idx, t.c.state);
    benchmark::DoNotOptimize(ctx.pixels().data());
  }
  triangle_counters(st, area);
  st.SetLabel(ctx.renderer());
}
#endif

#ifdef FFRASTER_HAVE_SCENES
// A DOT3 torus of 4,096 triangles (64 x 32 segments) filling most of a 1920×1080 frame:
// mipmapped bricks and their normal map, depth test, one pass per frame plus the clear.
constexpr std::string_view kTorusScene = R"json({
  "description": "bench: a DOT3 torus of 4,096 triangles at 1920x1080",
  "framebuffer": {"width": 1920, "height": 1080, "clear_color": [0.08, 0.08, 0.1, 1]},
  "textures": {
    "bricks": {"generator": {"pattern": "bricks", "size": 256}, "min_filter": "linear_mipmap_linear", "mag_filter": "linear"},
    "bricks_normal": {"generator": {"pattern": "bricks", "size": 256, "output": "height"}, "normal_map": {"strength": 3},
                      "min_filter": "linear_mipmap_linear", "mag_filter": "linear"}
  },
  "meshes": {"ring": {"builtin": "torus", "major_radius": 1.0, "minor_radius": 0.45, "major_segments": 64, "minor_segments": 32}},
  "camera": {"eye": [0, -1.2, 2.6], "target": [0, 0, 0], "fov_y": 50},
  "light": {"type": "point", "position": [-2.5, 2.0, 2.5]},
  "objects": [
    {"mesh": "ring", "technique": "dot3", "uv_scale": [8, 2], "textures": {"base": "bricks", "normal": "bricks_normal"}}
  ]
}
)json";
#endif

#ifdef FFRASTER_HAVE_SCENES
// A scene's passes at 1920×1080, expanded once (vertex arrays and states); a frame is a colour
// and depth clear and the draw calls, as an application would submit them.
struct DefaultFrame {
  explicit DefaultFrame(const char* which)
      : scene(std::string_view(which) == "torus" ? parse_scene(kTorusScene, "<bench torus>", "") : default_scene()) {}
  Scene scene;
  std::vector<Pass> passes = expand_passes(scene, bench::kWidth, bench::kHeight, 0.0);
  std::size_t triangles() const {
    std::size_t n = 0;
    for (const Pass& p : passes) n += p.geometry->indices.size() / 3;
    return n;
  }
};

// by_draw: each pass a draw() of its own, sweeping the whole colour and depth buffers (the
// frame before raster::Frame); otherwise one Frame with every pass, executed band by band.
void frame_benchmark(benchmark::State& st, const char* which, bool by_draw) {
  const DefaultFrame f(which);
  Framebuffer fb(bench::kWidth, bench::kHeight);
  DrawOptions o;
  o.threads = thread_count();
  FrameOptions fo;
  fo.threads = thread_count();
  auto frame = [&] {
    fb.clear_color(f.scene.clear_color);
    fb.clear_depth(f.scene.clear_depth);
    if (by_draw) {
      for (const Pass& p : f.passes) draw(fb, p.geometry->arrays, p.geometry->indices, p.state, o);
      return;
    }
    ffr::Frame frame(fb, fo);
    for (const Pass& p : f.passes) frame.draw(p.geometry->arrays, p.geometry->indices, p.state);
    frame.flush();
  };
  frame();  // warm-up: the textures' packed levels are built on their first draw
  for (auto _ : st) {
    frame();
    benchmark::DoNotOptimize(fb.color().data());
    benchmark::ClobberMemory();
  }
  st.counters["frames/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["triangles"] = static_cast<double>(f.triangles());
  st.counters["passes"] = static_cast<double>(f.passes.size());
  st.counters["threads"] = thread_count();
}

void BM_Frame(benchmark::State& st, const char* which) { frame_benchmark(st, which, false); }
void BM_FrameByDraw(benchmark::State& st, const char* which) { frame_benchmark(st, which, true); }

#ifdef FFRASTER_HAVE_OSMESA
void BM_MesaFrame(benchmark::State& st, const char* which) {
  const DefaultFrame f(which);
  mesa::Context& ctx = mesa_context();
  auto frame = [&] {
    ctx.clear(f.scene.clear_color, f.scene.clear_depth);
    for (const Pass& p : f.passes) ctx.draw(p.geometry->arrays, p.geometry->indices, p.state);
    return ctx.pixels().data();
  };
  frame();  // compiles the shaders
  for (auto _ : st) benchmark::DoNotOptimize(frame());
  st.counters["frames/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["threads"] = thread_count();
  st.SetLabel(ctx.renderer());
}
#endif
#endif

const bool registered = [] {
  for (const char* s : bench::kStates) {
    benchmark::RegisterBenchmark((std::string("BM_Fill/") + s).c_str(), BM_Fill, s)->Unit(benchmark::kMillisecond)->UseRealTime();
#ifdef FFRASTER_HAVE_OSMESA
    benchmark::RegisterBenchmark((std::string("BM_Mesa/") + s).c_str(), BM_Mesa, s)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif
  }
  for (auto* reg : {benchmark::RegisterBenchmark("BM_TriangleSize", BM_TriangleSize),
#ifdef FFRASTER_HAVE_OSMESA
                     benchmark::RegisterBenchmark("BM_MesaTriangleSize", BM_MesaTriangleSize),
#endif
       })
    reg->Arg(8)->Arg(32)->Arg(128)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();
#ifdef FFRASTER_HAVE_SCENES
  for (const char* which : {"default", "torus"}) {
    const std::string w(which);
    benchmark::RegisterBenchmark(("BM_Frame/" + w).c_str(), BM_Frame, which)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("BM_FrameByDraw/" + w).c_str(), BM_FrameByDraw, which)->Unit(benchmark::kMillisecond)->UseRealTime();
#ifdef FFRASTER_HAVE_OSMESA
    benchmark::RegisterBenchmark(("BM_MesaFrame/" + w).c_str(), BM_MesaFrame, which)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif
  }
#endif
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
