// raster/trace.cpp — the traced fragment. It is computed with the same interpolate.h formulas
// and the same FragmentPipeline as every other fragment (so the pixel gets the same bytes), and
// the intermediate values are recomputed beside it with the combiners' reference
// (ref::texture_unit per unit, ref::shade on reduced states for colour sum and fog,
// ref::blend), which tests hold equal to the pipeline.
#include <cstdio>
#include <string>

#include "combiners/reference.h"
#include "combiners/texenv.h"
#include "raster/fragment.h"
#include "raster/smooth.h"

namespace ffr {
namespace {

Rgba8 source_value(const FragmentState& st, int unit, Source src, Rgba8 previous, const ref::Fragment& f) {
  switch (src) {
    case Source::Texture: return expand_texel(st.units[unit].format, f.texel[unit]);
    case Source::Constant: return st.units[unit].env.env_color;
    case Source::PrimaryColor: return f.primary;
    case Source::Previous: return previous;
    default: {
      const int k = crossbar_unit(src);
      return st.units[k].enabled ? expand_texel(st.units[k].format, f.texel[k]) : Rgba8{0, 0, 0, 0};
    }
  }
}

Rgba8 rgb_operand(Operand op, Rgba8 c) {
  const auto inv = [](std::uint8_t v) { return static_cast<std::uint8_t>(255 - v); };
  switch (op) {
    case Operand::SrcColor: return c;
    case Operand::OneMinusSrcColor: return {inv(c.r), inv(c.g), inv(c.b), 0};
    case Operand::SrcAlpha: return {c.a, c.a, c.a, 0};
    case Operand::OneMinusSrcAlpha: return {inv(c.a), inv(c.a), inv(c.a), 0};
  }
  return c;
}

std::uint8_t alpha_operand(Operand op, Rgba8 c) { return op == Operand::OneMinusSrcAlpha ? static_cast<std::uint8_t>(255 - c.a) : c.a; }

std::string rgba(Rgba8 c) {
  char b[32];
  std::snprintf(b, sizeof b, "(%d,%d,%d,%d)", c.r, c.g, c.b, c.a);
  return b;
}

}  // namespace

void shade_traced(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, int x, int y, Framebuffer& fb,
                  std::vector<FragmentTrace>& out) {
  if (s.stippled_out(t, x, y)) return;  // the polygon stipple produces no fragment there
  std::uint8_t coverage = 255;
  if (smooth_kind(t.line.kind)) {
    std::uint16_t c;
    smooth_counts(smooth_region(t), y, x, 1, &c);
    if (c == 0) return;  // no sample of the smooth primitive's region in the pixel: no fragment
    coverage = coverage8(c);
  }
  const AttributeLayout& L = s.layout;
  const Plane* planes = chunk.planes.data() + t.planes;
  FragmentTrace tr;
  tr.triangle = t.source;
  tr.x = x;
  tr.y = y;
  for (int i = 0; i < 3; ++i) tr.edge[i] = t.edge[i].at(x, y);
  const double e0 = static_cast<double>(tr.edge[0]), e1 = static_cast<double>(tr.edge[1]), e2 = static_cast<double>(tr.edge[2]);
  const std::uint32_t z = eval_depth(t.depth, e1, e2);
  tr.depth = z;
  tr.depth_tested = s.depth_test;
  tr.depth_stored = fb.depth_row(y)[x];
  tr.depth_passed = !s.depth_test || compare(s.depth_func, z, tr.depth_stored);

  const Weights w = perspective_weights(e0, e1, e2, t.inv_w);
  tr.weight = {1.0 - w.l1 - w.l2, w.l1, w.l2};
  ref::Fragment f;
  f.coverage = tr.coverage = coverage;
  // An affine triangle's colours (and coordinates, for a constant q) are anchored float planes
  // (interpolate.h colour_anchor(), coord_anchor()).
  const int xb = anchor_col(x), yb = anchor_row(y);
  const double a1 = static_cast<double>(t.edge[1].at(xb, yb)), a2 = static_cast<double>(t.edge[2].at(xb, yb));
  const double sx1 = static_cast<double>(t.edge[1].a), sx2 = static_cast<double>(t.edge[2].a);
  const double sy1 = static_cast<double>(t.edge[1].b), sy2 = static_cast<double>(t.edge[2].b);
  auto colour = [&](int first) {
    if (!t.affine || !colours_anchored(planes + first, sx1, sx2, sy1, sy2, t.inv_area2))
      return eval_colour(planes + first, w);
    std::uint8_t k[4];
    for (int c = 0; c < 4; ++c) {
      const Plane& p = planes[first + c];
      const float dx = colour_slope(p, sx1, sx2, t.inv_area2), dy = colour_slope(p, sy1, sy2, t.inv_area2);
      k[c] = colour_at(anchored_row(colour_anchor(p, a1, a2, t.inv_area2), dy, y - yb), dx, x - xb);
    }
    return Rgba8{k[0], k[1], k[2], k[3]};
  };
  f.primary = tr.primary = colour(L.primary);
  if (L.secondary >= 0) f.secondary = tr.secondary = colour(L.secondary);
  if (L.fog >= 0) {
    tr.fog_coord = eval(planes[L.fog], w);
    f.fog = tr.fog_factor = fog_factor(s.fog, tr.fog_coord);
  }
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (L.texcoord[u] < 0) continue;
    UnitTrace& ut = tr.units[u];
    ut.enabled = true;
    ut.format = s.fragment.units[u].format;
    const Plane* tp = planes + L.texcoord[u];
    ut.coord = eval_texcoord(tp, chunk.gradients[t.gradients + L.gradient[u]], w, &ut.q);
    if (t.affine && coords_anchored(tp, sx1, sx2, sy1, sy2, t.inv_area2)) anchored_texcoord(tp, a1, a2, sx1, sx2, sy1, sy2, t.inv_area2, x - xb, y - yb, ut.coord);
    f.texel[u] = ut.texel = sample(*s.textures[u], s.samplers[u], ut.coord);
  }

  // The fragment itself, through the same pipeline as its span neighbours.
  Rgba8* px = fb.color_row(y) + x;
  f.dst = tr.blend_dst = *px;
  std::uint8_t& sv = fb.stencil_row(y)[x];
  const StencilState& sst = s.stencil_state;
  tr.stencil_tested = s.stencil;
  tr.stencil_stored = tr.stencil_result = sv;
  tr.stencil_passed = !s.stencil || stencil_passes(sst.func, sst.clamped_ref(), sst.value_mask, sv);
  std::uint8_t live = tr.depth_passed && tr.stencil_passed ? 1 : 0, passed = 0;
  FragmentSpan span;
  span.count = 1;
  span.primary = &f.primary;
  span.secondary = &f.secondary;
  span.fog = &f.fog;
  for (int u = 0; u < kMaxTextureUnits; ++u) span.texel[u] = &f.texel[u];
  span.coverage = &f.coverage;
  span.live = &live;
  span.color = px;
  span.passed = &passed;
  bool alpha = true;  // the alpha test's verdict, live or not (for the stencil update)
  if (s.stencil && s.fragment.alpha_test.enabled) {
    Rgba8 copy = *px;
    std::uint8_t all = 1, probe = 0;
    FragmentSpan p = span;
    p.live = &all;
    p.color = &copy;
    p.passed = &probe;
    s.pipeline.run(p);
    alpha = probe != 0;
  }
  s.pipeline.run(span);
  tr.written = passed != 0;
  tr.result = *px;
  if (passed && s.depth_write) {
    fb.depth_row(y)[x] = z;
    tr.depth_written = true;
  }
  if (s.stencil && alpha)
    sv = tr.stencil_result = stencil_apply(!tr.stencil_passed ? sst.fail : !tr.depth_passed ? sst.depth_fail : sst.depth_pass, sv,
                                           sst.clamped_ref(), sst.write_mask);

  // The breakdown, from the reference.
  const FragmentState& st = s.fragment;
  Rgba8 c = f.primary;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    UnitTrace& ut = tr.units[u];
    ut.incoming = c;
    if (st.units[u].enabled) {
      const TexEnv e = to_combine(st.units[u].env, st.units[u].format);
      for (int i = 0; i < 3; ++i) {
        const Rgba8 rgb = rgb_operand(e.operand_rgb[i], source_value(st, u, e.source_rgb[i], c, f));
        ut.args[i] = {rgb.r, rgb.g, rgb.b, alpha_operand(e.operand_alpha[i], source_value(st, u, e.source_alpha[i], c, f))};
      }
    }
    c = ut.output = ref::texture_unit(st, u, c, f);
  }
  tr.after_texturing = c;
  FragmentState reduced = st;
  reduced.alpha_test.enabled = false;
  reduced.blend.enabled = false;
  reduced.color_mask = {true, true, true, true};
  reduced.fog = false;
  tr.after_color_sum = ref::shade(reduced, f).color;
  reduced.fog = st.fog;
  tr.after_fog = tr.blend_src = ref::shade(reduced, f).color;
  tr.alpha_passed = !st.alpha_test.enabled || compare(st.alpha_test.func, tr.after_fog.a, st.alpha_test.ref);
  tr.blend_result = st.blend.enabled ? ref::blend(st.blend, tr.blend_src, tr.blend_dst) : tr.blend_src;
  out.push_back(tr);
}

std::string to_string(const FragmentTrace& t) {
  char b[512];
  std::string s;
  std::snprintf(b, sizeof b, "fragment (%d,%d) of triangle %u: edges %lld %lld %lld, weights %.9g %.9g %.9g\n", t.x, t.y, t.triangle,
                static_cast<long long>(t.edge[0]), static_cast<long long>(t.edge[1]), static_cast<long long>(t.edge[2]), t.weight[0],
                t.weight[1], t.weight[2]);
  s += b;
  std::snprintf(b, sizeof b, "  depth %u (%.9f)  primary %s  secondary %s  fog c=%.9g f=%d\n", t.depth, t.depth / kDepthMax,
                rgba(t.primary).c_str(), rgba(t.secondary).c_str(), t.fog_coord, t.fog_factor);
  s += b;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const UnitTrace& ut = t.units[u];
    if (!ut.enabled) continue;
    std::snprintf(b, sizeof b,
                  "  unit %d (%s): st=(%.9g,%.9g,%.9g) q=%.9g d/dx=(%.6g,%.6g,%.6g) d/dy=(%.6g,%.6g,%.6g) texel %s\n"
                  "    in %s  args %s %s %s  out %s\n",
                  u, name(ut.format), ut.coord.s, ut.coord.t, ut.coord.r, ut.q, ut.coord.dsdx, ut.coord.dtdx, ut.coord.drdx,
                  ut.coord.dsdy, ut.coord.dtdy, ut.coord.drdy, rgba(ut.texel).c_str(), rgba(ut.incoming).c_str(),
                  rgba(ut.args[0]).c_str(), rgba(ut.args[1]).c_str(), rgba(ut.args[2]).c_str(), rgba(ut.output).c_str());
    s += b;
  }
  std::snprintf(b, sizeof b, "  texturing %s  colour sum %s  fog %s  alpha test %s\n", rgba(t.after_texturing).c_str(),
                rgba(t.after_color_sum).c_str(), rgba(t.after_fog).c_str(), t.alpha_passed ? "pass" : "FAIL");
  s += b;
  if (t.stencil_tested) {
    std::snprintf(b, sizeof b, "  stencil test vs stored %u: %s, stencil now %u\n", t.stencil_stored, t.stencil_passed ? "pass" : "FAIL",
                  t.stencil_result);
    s += b;
  }
  if (t.depth_tested) {
    std::snprintf(b, sizeof b, "  depth test %u vs stored %u: %s%s\n", t.depth, t.depth_stored, t.depth_passed ? "pass" : "FAIL",
                  t.depth_written ? ", written" : "");
    s += b;
  }
  std::snprintf(b, sizeof b, "  blend src %s dst %s -> %s; pixel %s%s\n", rgba(t.blend_src).c_str(), rgba(t.blend_dst).c_str(),
                rgba(t.blend_result).c_str(), rgba(t.result).c_str(), t.written ? "" : " (unchanged)");
  s += b;
  return s;
}

}  // namespace ffr
