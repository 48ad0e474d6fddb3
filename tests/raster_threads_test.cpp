// tests/raster_threads_test.cpp — parallelism: a busy multi-pass,
// multi-texture, blended scene and a set of large random draws render to the same bytes with
// 1, 2, 3 and 7 threads (DrawOptions::threads and omp_set_num_threads), and equal the serial
// reference path. One thread runs draw()'s fused loop (each chunk shaded right after its setup),
// more threads the chunk and band loops: many chunks of small overlapping triangles, blended and
// traced, compare the two.
#include <gtest/gtest.h>

#include <cstdio>
#include <algorithm>
#include <cstring>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <glm/gtc/matrix_transform.hpp>

#include "raster/draw.h"
#include "raster/parallel.h"
#include "random_case.h"

namespace {

using namespace ffr;

Texture noise_texture(int n, BaseFormat format, std::uint64_t seed) {
  gen::Rng r(seed);
  TexImage img;
  img.width = img.height = n;
  img.texels.resize(static_cast<std::size_t>(n * n));
  for (auto& t : img.texels) t = {r.byte(), r.byte(), r.byte(), r.byte()};
  Texture t = Texture::make_2d(format, {img});
  t.generate_mipmaps();
  return t;
}

struct Scene {
  std::vector<gen::Pass> passes;
  Texture base = noise_texture(64, BaseFormat::Rgba, 1);
  Texture bump = noise_texture(32, BaseFormat::Rgb, 2);
  Texture lum = noise_texture(16, BaseFormat::Luminance, 3);

  Scene() {
    gen::Rng r(99);
    // A perspective view of a jittered 24x24 mesh (1152 triangles) tilted away from the eye.
    gen::Pass mesh;
    gen::random_mesh(r, mesh, 24, 0.4, 0.0f);
    for (auto& p : mesh.vertices.positions) p.z = 0.3f * std::sin(4 * p.x) * std::cos(3 * p.y);
    for (const auto& p : mesh.vertices.positions) {
      mesh.vertices.colors.push_back({0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, 0.7f, 1.0f});
      mesh.vertices.secondary_colors.push_back({0.1f, 0.05f, 0.2f, 0.0f});
      mesh.vertices.texcoords[0].push_back({2 * p.x, 2 * p.y, 0, 1});
      mesh.vertices.texcoords[1].push_back({3 * p.x + 0.25f, 3 * p.y, 0, 1});
      mesh.vertices.texcoords[2].push_back({p.x, -p.y, 0, 1});
    }
    DrawState& s = mesh.state;
    s.projection = glm::perspective(0.9f, 4.0f / 3.0f, 0.5f, 20.0f);
    s.modelview = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2.2f)), -0.9f, glm::vec3(1, 0.2f, 0));
    s.depth.test = true;
    s.depth.func = CompareFunc::Less;
    for (int u = 0; u < 3; ++u) {
      s.fragment.units[u].enabled = true;
      s.samplers[u].min_filter = u == 0 ? Filter::LinearMipmapLinear : Filter::NearestMipmapLinear;
      s.samplers[u].mag_filter = Filter::Linear;
    }
    s.textures = {&base, &bump, &lum};
    TexEnv& e1 = s.fragment.units[1].env;
    e1.mode = TexEnvMode::Combine;
    e1.combine_rgb = CombineFunc::Dot3Rgb;
    e1.source_rgb = {Source::Texture, Source::Previous, Source::Constant};
    s.fragment.units[2].env.mode = TexEnvMode::Add;
    s.fragment.color_sum = true;
    s.fragment.fog = true;
    s.fragment.fog_color = {40, 60, 80, 255};
    s.fog = {FogMode::Linear, FogSource::FragmentDepth, 1.0f, 1.5f, 4.0f};
    passes.push_back(mesh);

    // Pass 2: the same geometry, depth EQUAL, emboss-style additive blend with another texture.
    gen::Pass second = mesh;
    DrawState& s2 = second.state;
    s2.depth.func = CompareFunc::Equal;
    s2.depth.mask = false;
    s2.fragment.units[1].enabled = s2.fragment.units[2].enabled = false;
    s2.textures[0] = &bump;
    s2.fragment.units[0].env.mode = TexEnvMode::Modulate;
    s2.fragment.fog = false;
    s2.fragment.blend.enabled = true;
    s2.fragment.blend.src_rgb = s2.fragment.blend.src_alpha = BlendFactor::DstColor;
    s2.fragment.blend.dst_rgb = s2.fragment.blend.dst_alpha = BlendFactor::SrcColor;
    passes.push_back(second);

    // Pass 3: translucent random triangles over everything, alpha test and SRC_ALPHA blending.
    gen::Pass glass;
    gen::random_triangles(r, glass, 300, 200, 150, false);
    for (std::size_t i = 0; i < glass.vertices.positions.size(); ++i) glass.vertices.colors.push_back(gen::random_colour(r));
    glass.state.fragment.alpha_test = {true, CompareFunc::Greater, 40};
    glass.state.fragment.blend.enabled = true;
    glass.state.fragment.blend.src_rgb = glass.state.fragment.blend.src_alpha = BlendFactor::SrcAlpha;
    glass.state.fragment.blend.dst_rgb = glass.state.fragment.blend.dst_alpha = BlendFactor::OneMinusSrcAlpha;
    glass.state.depth.test = true;
    glass.state.depth.func = CompareFunc::Lequal;
    glass.state.depth.mask = false;
    passes.push_back(glass);
  }

  Framebuffer render(int threads, bool reference = false, Schedule schedule = Schedule::Auto) const {
    Framebuffer fb(200, 150);
    fb.clear_color({10, 20, 30, 128});
    fb.clear_depth(1.0);
    DrawOptions o;
    o.threads = threads;
    o.schedule = schedule;
    for (const gen::Pass& p : passes) {
      if (reference) draw_reference(fb, p.vertices, p.indices, p.state);
      else draw(fb, p.vertices, p.indices, p.state, o);
    }
    return fb;
  }
};

TEST(RasterThreads, BusySceneIsByteIdenticalForAnyThreadCount) {
  std::printf("OpenMP: %s\n", have_openmp() ? "yes" : "no (serial build)");
  const Scene scene;
  const Framebuffer one = scene.render(1);
  int drawn = 0;
  for (Rgba8 p : one.color()) drawn += !(p == Rgba8{10, 20, 30, 128});
  EXPECT_GT(drawn, 20000);
  for (int t : {2, 3, 7})
    for (const Schedule sc : {Schedule::Auto, Schedule::Bands, Schedule::Owners})
      EXPECT_TRUE(one == scene.render(t, false, sc)) << t << " threads, schedule " << int(sc);
#ifdef _OPENMP
  for (int t : {1, 2, 3, 7}) {
    omp_set_num_threads(t);
    EXPECT_TRUE(one == scene.render(0)) << "omp_set_num_threads(" << t << ")";
  }
#endif
  EXPECT_TRUE(one == scene.render(1, true)) << "reference path";
}

TEST(RasterThreads, LargeRandomDrawsAreByteIdenticalForAnyThreadCount) {
  gen::CaseOptions o;
  o.max_size = 300;
  o.max_triangles = 60;
  for (const std::uint64_t seed : gen::corpus_seeds(500, 30)) {
    const gen::RandomCase c = gen::random_case(seed, o);
    gen::print_replayed(seed, c);
    Framebuffer base(c.width, c.height);
    for (int t : {1, 2, 3, 7})
      for (const Schedule sc : {Schedule::Bands, Schedule::Owners}) {
        if (t == 1 && sc == Schedule::Owners) continue;
        Framebuffer fb(c.width, c.height);
        fb.clear_color(c.clear_color);
        fb.clear_depth(c.clear_depth);
        DrawOptions d;
        d.threads = t;
        d.schedule = sc;
        for (const gen::Pass& p : c.passes) draw(fb, p.vertices, p.indices, p.state, d);
        if (t == 1) base = fb;
        else EXPECT_TRUE(base == fb) << "seed " << seed << ", " << t << " threads, schedule " << int(sc) << " (replay it: FFRASTER_SEED=" << seed << ")";
      }
  }
}

// The immediate-mode benchmark's kind of draw (bench/immediate.cpp): thousands of triangles of
// a few pixels piled on a small framebuffer, so every pixel is written by many triangles of
// many chunks (256 triangles each) and the order of the writes decides the bytes: blended,
// depth-tested with LEQUAL, textured, in chunks and bands of different triangles. The fused
// one-thread loop, the band loop and the owners' stripes must give the same colours, depths and
// pixel traces.
TEST(RasterThreads, SmallTrianglesFusedLoopEqualsBandLoop) {
  gen::Rng r(2024);
  const int w = 64, h = 48;
  gen::Pass p;
  for (int t = 0; t < 4000; ++t) {
    const double cx = r.uniform(-2, w + 2), cy = r.uniform(-2, h + 2), z = r.uniform(-1, 1);
    for (int k = 0; k < 3; ++k) {
      p.vertices.positions.push_back(gen::clip_at_window(cx + r.uniform(-3, 3), cy + r.uniform(-3, 3), z + r.uniform(-0.1, 0.1), w, h));
      p.vertices.colors.push_back(gen::random_colour(r));
      p.vertices.texcoords[0].push_back({r.f(0, 1), r.f(0, 1), 0, 1});
      p.indices.push_back(static_cast<std::uint32_t>(p.indices.size()));
    }
  }
  const Texture tex = noise_texture(16, BaseFormat::Rgba, 7);
  DrawState& s = p.state;
  s.fragment.units[0].enabled = true;
  s.textures[0] = &tex;
  s.samplers[0].min_filter = s.samplers[0].mag_filter = Filter::Linear;
  s.fragment.blend.enabled = true;
  s.fragment.blend.src_rgb = s.fragment.blend.src_alpha = BlendFactor::SrcAlpha;
  s.fragment.blend.dst_rgb = s.fragment.blend.dst_alpha = BlendFactor::OneMinusSrcAlpha;
  s.depth.test = true;
  s.depth.func = CompareFunc::Lequal;
  auto render = [&](int threads, std::string& trace_text, bool depth, Schedule schedule = Schedule::Auto) {
    Framebuffer fb(w, h);
    fb.clear_color({10, 20, 30, 255});
    fb.clear_depth(1.0);
    DrawState st = s;
    st.depth.test = depth;
    std::vector<FragmentTrace> trace;
    DrawOptions o;
    o.threads = threads;
    o.schedule = schedule;
    o.trace_pixel = std::array<int, 2>{21, 30};
    o.trace = &trace;
    draw(fb, p.vertices, p.indices, st, o);
    trace_text.clear();
    for (const FragmentTrace& t : trace) trace_text += to_string(t) + "\n";
    return fb;
  };
  for (const bool depth : {true, false}) {
    std::string one_trace, trace;
    const Framebuffer one = render(1, one_trace, depth);
    EXPECT_GT(std::count(one_trace.begin(), one_trace.end(), '\n'), 20) << "the traced pixel is drawn many times";
    for (int t : {2, 3})
      for (const Schedule sc : {Schedule::Auto, Schedule::Bands, Schedule::Owners}) {
        EXPECT_TRUE(one == render(t, trace, depth, sc)) << t << " threads, schedule " << int(sc) << ", depth test " << depth;
        EXPECT_EQ(one_trace, trace) << t << " threads, schedule " << int(sc) << ", depth test " << depth;
      }
    Framebuffer ref(w, h);
    ref.clear_color({10, 20, 30, 255});
    ref.clear_depth(1.0);
    DrawState st = s;
    st.depth.test = depth;
    draw_reference(ref, p.vertices, p.indices, st);
    EXPECT_TRUE(one == ref) << "reference path, depth test " << depth;
  }
}

}  // namespace
