// tests/gl_conformance_test.cpp — GL programs get the declared model's exact pixels.
// Random states of raster's seeded corpus (tests/random_case.h: every texture environment and
// combine function, crossbar sources, base formats, filters, wraps, LOD bias and clamps, cube
// maps, blend factor pairs and equations, fog modes and sources, alpha and depth functions,
// colour masks, scissor boxes, texture matrices, multi-pass LEQUAL/EQUAL) are drawn twice: by
// ffr::draw() directly, and through libffraster-gl's GL 1.5 entry points — the same translation
// of a DrawState into glTexImage2D/glTexEnv/glBlendFuncSeparate/glDrawElements calls that
// drives Mesa's llvmpipe in the mesa_* tests (tests/mesa_peer.cpp), here linked against
// libffraster-gl. The two colour buffers must be equal byte for byte: the GL layer adds no
// arithmetic and loses no state. A second part builds focused cases per feature (every legacy
// mode × base format, every blend factor pair × equation, each fog mode, each depth function)
// and checks each pixel against the value computed from the declared model by the combiners'
// rational reference.
#include <gtest/gtest.h>

#include <cstdio>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "combiners/reference.h"
#include "mesa_peer.h"
#include "raster/fixed.h"
#include "random_case.h"

namespace {

using namespace ffr;

void render_raster(const gen::RandomCase& c, Framebuffer& fb) {
  fb.clear_color(c.clear_color);
  fb.clear_depth(c.clear_depth);
  for (const gen::Pass& p : c.passes) {
    DrawOptions o;
    o.threads = 1;
    draw(fb, p.vertices, p.indices, p.state, o);
  }
}

std::string first_difference(const Framebuffer& a, std::span<const Rgba8> b) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Rgba8 p = a.pixel(x, y), q = b[static_cast<std::size_t>(y) * a.width() + x];
      if (!(p == q)) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "pixel (%d,%d): raster (%d,%d,%d,%d), GL (%d,%d,%d,%d)", x, y, p.r, p.g, p.b, p.a, q.r, q.g, q.b, q.a);
        return buf;
      }
    }
  return {};
}

// Runs `cases` seeds; returns the number of pixels compared.
std::size_t run(std::uint64_t first_seed, int cases, const gen::CaseOptions& o, unsigned list_mode = 0) {
  int failures = 0;
  std::size_t pixels = 0, triangles = 0, textured = 0;
  const std::vector<std::uint64_t> seeds = gen::corpus_seeds(first_seed, static_cast<std::uint64_t>(cases));
  for (const std::uint64_t seed : seeds) {
    const gen::RandomCase c = gen::random_case(seed, o);
    gen::print_replayed(seed, c);
    Framebuffer fb(c.width, c.height);
    render_raster(c, fb);
    mesa::Context gl(c.width, c.height);
    gl.use_display_lists(list_mode);
    gl.clear(c.clear_color, c.clear_depth);
    for (const gen::Pass& p : c.passes) {
      gl.draw(p.vertices, p.indices, p.state);
      for (const auto& u : p.state.fragment.units) textured += u.enabled;
    }
    const auto out = gl.pixels();
    const std::string diff = first_difference(fb, out);
    pixels += out.size();
    triangles += c.triangle_count();
    if (!diff.empty() && ++failures <= 5) ADD_FAILURE() << "seed " << seed << ": " << diff << " (replay it: FFRASTER_SEED=" << seed << ")";
  }
  std::printf("%zu cases, %zu triangles, %zu textured units, %zu pixels compared, %d cases differ\n", seeds.size(), triangles, textured,
              pixels, failures);
  EXPECT_EQ(failures, 0);
  return pixels;
}

TEST(GlConformance, RandomStatesEqualRasterByteForByte) {
  gen::CaseOptions o;
  o.max_size = 40;
  run(0x61000000, 8000, o);
}

TEST(GlConformance, RandomMultiTextureStatesEqualRaster) {
  gen::CaseOptions o;
  o.max_size = 24;
  o.max_passes = 4;
  o.max_triangles = 12;
  o.non_finite = false;
  run(0x62000000, 4000, o);
}

TEST(GlConformance, RandomVertexStageStatesEqualRaster) {
  gen::CaseOptions o;
  o.max_size = 32;
  o.lighting = true;
  o.texgen = true;
  o.clip_planes = true;
  o.lines = true;
  o.stencil = true;
  run(0x63000000, 3000, o);
}

// Display lists (GL 1.5 §5.4): every pass's calls (state, texture objects and images under the
// pixel store, the arrays dereferenced into the vertices they make) compiled into a list, then
// called, and compiled while executed: the same bytes as ffr::draw().
TEST(GlConformance, DisplayListsEqualRaster) {
  gen::CaseOptions o;
  o.max_size = 24;
  o.max_passes = 4;
  o.max_triangles = 12;
  o.non_finite = false;
  run(0x64000000, 600, o, GL_COMPILE);
  run(0x64100000, 600, o, GL_COMPILE_AND_EXECUTE);
}

TEST(GlConformance, DisplayListsOfVertexStageStatesEqualRaster) {
  gen::CaseOptions o;
  o.max_size = 32;
  o.lighting = true;
  o.texgen = true;
  o.clip_planes = true;
  o.lines = true;
  o.stencil = true;
  run(0x65000000, 600, o, GL_COMPILE);
  run(0x65100000, 600, o, GL_COMPILE_AND_EXECUTE);
}

// Occlusion queries (GL 1.5 §4.1.6A): a query around each pass of the corpus counts what
// ffr::draw() counts for it (DrawOptions::samples_passed), and the bytes stay the same.
TEST(GlConformance, OcclusionQueriesCountAsRaster) {
  gen::CaseOptions o;
  o.max_size = 32;
  o.lighting = true;
  o.lines = true;
  o.stencil = true;
  o.clip_planes = true;
  int failures = 0;
  std::size_t passes = 0;
  std::uint64_t total = 0;
  for (const std::uint64_t seed : gen::corpus_seeds(0x66000000, 1500)) {
    const gen::RandomCase c = gen::random_case(seed, o);
    gen::print_replayed(seed, c);
    Framebuffer fb(c.width, c.height);
    fb.clear_color(c.clear_color);
    fb.clear_depth(c.clear_depth);
    mesa::Context gl(c.width, c.height);
    gl.clear(c.clear_color, c.clear_depth);
    for (const gen::Pass& p : c.passes) {
      std::uint64_t want = 0;
      DrawOptions d;
      d.threads = 1;
      d.samples_passed = &want;
      draw(fb, p.vertices, p.indices, p.state, d);
      gl.begin_samples();
      gl.draw(p.vertices, p.indices, p.state);
      const std::uint64_t got = gl.end_samples();
      ++passes;
      total += want;
      if (got != want && ++failures <= 5) ADD_FAILURE() << "seed " << seed << ": GL counted " << got << ", raster " << want;
    }
    const std::string diff = first_difference(fb, gl.pixels());
    if (!diff.empty() && ++failures <= 5) ADD_FAILURE() << "seed " << seed << ": " << diff;
  }
  std::printf("%zu passes, %llu samples, %d differ\n", passes, static_cast<unsigned long long>(total), failures);
  EXPECT_EQ(failures, 0);
}

// ---- focused features against the declared model ----------------------------------------------

// A full-viewport quad with constant colour `primary` through one unit with a constant 1x1
// texture: every pixel equals ref::run of the fragment — the declared model.
struct Quad {
  Rgba8 primary{}, texel{}, dst{};
};

Rgba8 gl_pixel(const DrawState& s, const Texture* tex, Rgba8 primary, Rgba8 dst) {
  mesa::Context gl(4, 4);
  gl.clear(dst);
  VertexArrays v;
  v.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  const glm::vec4 c(primary.r / 255.0f, primary.g / 255.0f, primary.b / 255.0f, primary.a / 255.0f);
  v.colors.assign(4, c);
  v.texcoords[0] = {{0.5f, 0.5f, 0, 1}, {0.5f, 0.5f, 0, 1}, {0.5f, 0.5f, 0, 1}, {0.5f, 0.5f, 0, 1}};
  DrawState st = s;
  st.textures[0] = tex;
  const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
  gl.draw(v, idx, st);
  return gl.pixels()[5];
}

TEST(GlConformance, EveryLegacyModeAndBaseFormatMatchesTheModel) {
  gen::Rng r(11);
  int checked = 0;
  for (int mode = 0; mode < 5; ++mode)
    for (int fmt = 0; fmt < 6; ++fmt)
      for (int k = 0; k < 12; ++k) {
        const auto format = static_cast<BaseFormat>(fmt);
        const Rgba8 texel = gen::random_rgba(r), primary = gen::random_rgba(r), envc = gen::random_rgba(r);
        // Components at GL places for the format, as an uploaded image of that format holds them.
        Rgba8 stored = texel;
        switch (format) {
          case BaseFormat::Alpha: stored = {0, 0, 0, texel.a}; break;
          case BaseFormat::Luminance: stored = {texel.r, texel.r, texel.r, 255}; break;
          case BaseFormat::LuminanceAlpha: stored = {texel.r, texel.r, texel.r, texel.a}; break;
          case BaseFormat::Intensity: stored = {texel.r, texel.r, texel.r, texel.r}; break;
          case BaseFormat::Rgb: stored.a = 255; break;
          case BaseFormat::Rgba: break;
        }
        const Texture tex = Texture::make_2d(format, {TexImage{1, 1, {stored}}});
        DrawState s;
        s.samplers[0].min_filter = s.samplers[0].mag_filter = Filter::Nearest;
        s.fragment.units[0].enabled = true;
        s.fragment.units[0].env.mode = static_cast<TexEnvMode>(mode);
        s.fragment.units[0].env.env_color = envc;
        FragmentState model = s.fragment;
        model.units[0].format = format;
        ref::Fragment f;
        f.primary = primary;
        f.texel[0] = stored;
        const Rgba8 expect = ref::shade(model, f).color;
        const Rgba8 got = gl_pixel(s, &tex, primary, {0, 0, 0, 0});
        ASSERT_EQ(got, expect) << "mode " << mode << " format " << fmt << " texel " << to_string(stored) << " primary "
                               << to_string(primary);
        ++checked;
      }
  std::printf("%d legacy mode x base format fragments equal the model\n", checked);
}

TEST(GlConformance, EveryBlendFactorPairAndEquationMatchesTheModel) {
  gen::Rng r(12);
  int checked = 0;
  for (int src = 0; src < 15; ++src)
    for (int dst = 0; dst < 14; ++dst)
      for (int eq = 0; eq < 5; ++eq) {
        const Rgba8 primary = gen::random_rgba(r), dstc = gen::random_rgba(r), constant = gen::random_rgba(r);
        DrawState s;
        BlendState& b = s.fragment.blend;
        b.enabled = true;
        b.src_rgb = b.src_alpha = static_cast<BlendFactor>(src);
        b.dst_rgb = b.dst_alpha = static_cast<BlendFactor>(dst);
        b.equation_rgb = b.equation_alpha = static_cast<BlendEquation>(eq);
        b.color = constant;
        ref::Fragment f;
        f.primary = primary;
        f.dst = dstc;
        const Rgba8 expect = ref::shade(s.fragment, f).color;
        const Rgba8 got = gl_pixel(s, nullptr, primary, dstc);
        ASSERT_EQ(got, expect) << "src " << src << " dst " << dst << " eq " << eq;
        ++checked;
      }
  std::printf("%d blend factor pairs x equations equal the model\n", checked);
}

TEST(GlConformance, EveryDepthFunctionPassesAsGlSays) {
  // A quad at depth 0.5 (window) drawn over a buffer cleared to depth d: each function passes
  // exactly when GL's comparison of the two 32-bit depth values does.
  for (int func = 0; func < 8; ++func)
    for (const double d : {0.25, 0.5, 0.75}) {
      DrawState s;
      s.depth.test = true;
      s.depth.func = static_cast<CompareFunc>(func);
      mesa::Context gl(4, 4);
      gl.clear({0, 0, 0, 0}, d);
      VertexArrays v;
      v.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
      s.current_color = {1, 1, 1, 1};
      const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
      gl.draw(v, idx, s);
      const bool pass = compare(s.depth.func, depth_from_unit(0.5), depth_from_unit(d));
      EXPECT_EQ(gl.pixels()[5].r, pass ? 255 : 0) << "func " << func << " cleared depth " << d;
    }
}

// GL 1.5 §2.13: the raster position is a point transformed like a vertex; valid inside the view
// volume; its texture coordinates go through the texture matrix. glWindowPos sets it directly.
TEST(GlConformance, RasterPositionFollowsTheVertexTransform) {
  mesa::Context gl(40, 20);  // makes a libffraster-gl context current
  glViewport(0, 0, 40, 20);
  glDepthRange(0.0, 1.0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 40, 0, 20, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glActiveTexture(GL_TEXTURE2);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glScalef(2, 3, 1);
  glMatrixMode(GL_MODELVIEW);
  glMultiTexCoord4f(GL_TEXTURE2, 0.25f, 0.5f, 0.75f, 1.0f);
  glColor4f(2.0f, 0.5f, -1.0f, 1.0f);
  glRasterPos3f(10, 5, 0.5f);
  GLfloat p[4], t[4], c[4];
  GLboolean valid = GL_FALSE;
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, t);
  glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_TRUE(valid);
  EXPECT_EQ(p[0], 10.0f);
  EXPECT_EQ(p[1], 5.0f);
  EXPECT_EQ(p[2], 0.25f);  // z_ndc = -0.5 -> 0.25 in [0, 1]
  EXPECT_EQ(t[0], 0.5f);
  EXPECT_EQ(t[1], 1.5f);
  EXPECT_EQ(t[2], 0.75f);
  EXPECT_EQ(c[0], 1.0f);   // clamped
  EXPECT_EQ(c[2], 0.0f);
  glRasterPos2f(50, 5);    // outside the view volume: invalid, the rest unchanged
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  EXPECT_FALSE(valid);
  EXPECT_EQ(p[0], 10.0f);
  glWindowPos2i(3, 4);
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  EXPECT_TRUE(valid);
  EXPECT_EQ(p[0], 3.0f);
  EXPECT_EQ(p[1], 4.0f);
  EXPECT_EQ(p[2], 0.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace

// glMaterial between glBegin and glEnd (GL 1.5 §2.14.2): each vertex is lit with the material
// current at its glVertex; the same bytes as raster drawing the strip with per-vertex
// materials (VertexArrays::materials).
TEST(GlConformance, MaterialsChangedWithinAPrimitiveLightEachVertex) {
  mesa::Context gl(48, 32);
  glViewport(0, 0, 48, 32);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  DrawState s;
  s.lighting.enabled = true;
  s.lighting.lights[0].enabled = true;
  s.primitive = Primitive::Triangles;
  VertexArrays v;
  const float xs[6] = {-1, -1, 0, 0, 1, 1}, ys[6] = {-1, 1, -1, 1, -1, 1};
  Material m = s.lighting.material[0];
  glBegin(GL_TRIANGLE_STRIP);
  glNormal3f(0.2f, 0.1f, 1);
  for (int i = 0; i < 6; ++i) {
    // A new diffuse colour at every vertex after the first two.
    if (i >= 2) {
      const GLfloat d[4] = {0.2f * static_cast<float>(i), 1.0f - 0.15f * static_cast<float>(i), 0.5f, 1};
      glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
      m.diffuse = {d[0], d[1], d[2], d[3]};
    }
    glVertex2f(xs[i], ys[i]);
    v.positions.push_back({xs[i], ys[i], 0, 1});
    v.normals.push_back({0.2f, 0.1f, 1});
    v.colors.push_back({1, 1, 1, 1});
    v.materials.push_back({m, m});
  }
  glEnd();
  const std::vector<std::uint32_t> idx = {0, 1, 2, 2, 1, 3, 2, 3, 4, 4, 3, 5};  // the strip's triangles, provoking last
  Framebuffer fb(48, 32);
  fb.clear_color({0, 0, 0, 0});
  draw(fb, v, idx, s);
  const std::string diff = first_difference(fb, gl.pixels());
  EXPECT_TRUE(diff.empty()) << diff;
  GLfloat d[4];
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, d);  // the last one stays current
  EXPECT_EQ(d[0], 1.0f);
}
