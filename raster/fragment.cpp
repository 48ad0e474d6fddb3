// raster/fragment.cpp — the span shader. A span is cut into chunks of kSpanChunk fragments; each
// stage is a loop over the chunk with its state decision taken before the loop: edge values by
// integer steps, depth and the depth test, weights, colours (a constant colour is a fill),
// the fog factor, texture coordinates and sample_span() per enabled unit, the FragmentPipeline,
// the depth write. Per-fragment arithmetic is raster/interpolate.h's, shared with the reference.
#include "raster/fragment.h"

#include <algorithm>
#include <cstring>

namespace ffr {
namespace {

// Four colour planes to 8-bit colours (the span kernel of the draw's ISA). A constant colour
// is a fill: eval() of a constant plane is exactly a0.
void eval_colours(const SpanKernels& k, const Plane* p, bool constant, const double* l1, const double* l2, int n, Rgba8* out) {
  if (constant) {
    const Rgba8 c{to_unorm8_unit(p[0].a0), to_unorm8_unit(p[1].a0), to_unorm8_unit(p[2].a0), to_unorm8_unit(p[3].a0)};
    std::fill(out, out + n, c);
    return;
  }
  ColourPlanes cp;
  for (int c = 0; c < 4; ++c) cp.a0[c] = p[c].a0, cp.d1[c] = p[c].d1, cp.d2[c] = p[c].d2;
  k.eval_colours(cp, l1, l2, n, out);
}

// Texture coordinates with derivatives for sample_span() (the general texel fetch).
void project_chunk(const Plane* p, const TexGradient& g, bool d, SpanScratch& m, int n) {
  auto eval_at = [&](const Plane& q, int i) { return eval(q, Weights{m.l1[i], m.l2[i], m.ip[i]}); };
  if (p[3].constant()) {
    // q = a0 at every fragment, so 1/q is one division for the chunk (the same bits).
    const double iq = 1.0 / p[3].a0;
    for (int i = 0; i < n; ++i) m.tc[i] = project_texcoord(eval_at(p[0], i), eval_at(p[1], i), eval_at(p[2], i), iq, m.ip[i], g, d);
  } else {
    for (int i = 0; i < n; ++i)
      m.tc[i] = project_texcoord(eval_at(p[0], i), eval_at(p[1], i), eval_at(p[2], i), 1.0 / eval_at(p[3], i), m.ip[i], g, d);
  }
}

// One chunk of n fragments of triangle t: the pixels of `count` row pieces, in order. A single
// piece is read and written in place in the framebuffer, with edge values E + k·a along the row;
// several pieces (short spans of a small triangle, shade_spans()) are gathered into m.dst and
// m.zs, with their edge values per fragment in m.e, and scattered back after the pipeline. Every
// per-fragment formula is the same either way, so the bytes are too.
void shade_chunk(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const RowPiece* pieces, int count, int n,
                 Framebuffer& fb, SpanScratch& m) {
  const AttributeLayout& L = s.layout;
  const Plane* planes = chunk.planes.data() + t.planes;
  const bool rows = count > 1;
  const int y = pieces[0].y, x = pieces[0].x;
  std::uint32_t* drow = rows ? m.zs : fb.depth_row(y) + x;
  Rgba8* crow = rows ? m.dst : fb.color_row(y) + x;

  // Edge values: exact integers below 2^51 at every covered pixel, so E(x) + i·a is exact in
  // double as well and needs no integer-to-double conversion per pixel.
  const double E[3] = {static_cast<double>(t.edge[0].at(x, y)), static_cast<double>(t.edge[1].at(x, y)),
                       static_cast<double>(t.edge[2].at(x, y))};
  const double a[3] = {static_cast<double>(t.edge[0].a), static_cast<double>(t.edge[1].a), static_cast<double>(t.edge[2].a)};
  double* const e[3] = {m.e[0], m.e[1], m.e[2]};
  if (rows) {
    double Ep[3 * kBandRows];
    int len[kBandRows];
    int o = 0;
    for (int p = 0; p < count; ++p) {
      const RowPiece& r = pieces[p];
      for (int j = 0; j < 3; ++j) Ep[3 * p + j] = static_cast<double>(t.edge[j].at(r.x, r.y));
      len[p] = r.n;
      std::memcpy(m.dst + o, fb.color_row(r.y) + r.x, sizeof(Rgba8) * static_cast<std::size_t>(r.n));
      if (s.depth_test) std::memcpy(m.zs + o, fb.depth_row(r.y) + r.x, sizeof(std::uint32_t) * static_cast<std::size_t>(r.n));
      o += r.n;
    }
    s.kernels->fill_edges(Ep, len, count, a, e);
    // The padding the weight kernels compute (below): finite values, read by no result.
    for (int j = 0; j < 3; ++j) std::fill(m.e[j] + n, m.e[j] + std::min(kSpanChunk, (n + 15) & ~15), 1.0);
  }
  // The colours or depths of the pieces back into their rows.
  auto scatter = [&](bool depth) {
    int o = 0;
    for (int p = 0; p < count; ++p) {
      const RowPiece& r = pieces[p];
      if (depth) std::memcpy(fb.depth_row(r.y) + r.x, m.zs + o, sizeof(std::uint32_t) * static_cast<std::size_t>(r.n));
      else std::memcpy(fb.color_row(r.y) + r.x, m.dst + o, sizeof(Rgba8) * static_cast<std::size_t>(r.n));
      o += r.n;
    }
  };

  if (s.depth_test) {
    const double dp[3] = {t.depth.z0, t.depth.g1, t.depth.g2};
    const bool any = rows ? s.kernels->depth_test_given(dp, e, n, s.depth_func, drow, m.z, m.live)
                          : s.kernels->depth_test(dp, E, a, n, s.depth_func, drow, m.z, m.live);
    if (!any) return;
  }

  // Weights, structure of arrays so the attribute loops below vectorise. Affine triangles form
  // them inline in the colour and s/t kernels (the same bits); the arrays are filled only once
  // something else needs them.
  bool weights = false;
  auto need_weights = [&] {
    if (weights) return;
    weights = true;
    // Whole vectors of 16: the trilinear kernel reads that padding (span_kernels.h).
    const int nw = std::min(kSpanChunk, (n + 15) & ~15);
    if (t.affine) {
      if (rows) s.kernels->affine_weights_given(e, t.inv_area2, nw, m.l1, m.l2);
      else s.kernels->affine_weights(E, a, t.inv_area2, nw, m.l1, m.l2);
      if (s.needs_inv_p) std::fill_n(m.ip, nw, t.inv_area2);
    } else if (rows) {
      s.kernels->perspective_weights_given(e, t.inv_w.data(), nw, m.l1, m.l2, m.ip);
    } else {
      s.kernels->perspective_weights(E, a, t.inv_w.data(), nw, m.l1, m.l2, m.ip);
    }
  };
  // The kernels that form the weights inline step along one row.
  if (!t.affine || rows) need_weights();
  auto eval_at = [&](const Plane& p, int i) { return eval(p, Weights{m.l1[i], m.l2[i], m.ip[i]}); };
  auto colours = [&](const Plane* p, bool constant, Rgba8* out) {
    if (constant || weights) {
      eval_colours(*s.kernels, p, constant, m.l1, m.l2, n, out);
    } else {
      ColourPlanes cp;
      for (int c = 0; c < 4; ++c) cp.a0[c] = p[c].a0, cp.d1[c] = p[c].d1, cp.d2[c] = p[c].d2;
      s.kernels->eval_colours_affine(cp, E, a, t.inv_area2, n, out);
    }
  };

  if (!s.depth_test && s.pipeline.writes_primary()) {
    // The pixels are the primary colours: written in place, no pipeline call (Gouraud fill).
    colours(planes + L.primary, t.primary_constant, crow);
    if (rows) scatter(false);
    return;
  }
  // The planes whose s/q, t/q m.s and m.t hold: units fed the same coordinates (a normal map
  // and a base texture on one set of UVs, as in DOT3 bump mapping) evaluate them once. Planes
  // are compared bit for bit, so the reused values are the ones eval_st() would write.
  const Plane* st_of = nullptr;
  const int fu = s.first_fast_unit;
  if (fu >= 0 && !weights && !t.primary_constant && planes[L.texcoord[fu] + 3].constant()) {
    // The first unit's coordinates in the colour loop.
    const Plane* p = planes + L.texcoord[fu];
    const Plane* c = planes + L.primary;
    ColourPlanes cp;
    for (int k = 0; k < 4; ++k) cp.a0[k] = c[k].a0, cp.d1[k] = c[k].d1, cp.d2[k] = c[k].d2;
    const StPlanes st{{p[0].a0, p[1].a0}, {p[0].d1, p[1].d1}, {p[0].d2, p[1].d2}};
    s.kernels->eval_colours_st_affine(cp, st, 1.0 / p[3].a0, E, a, t.inv_area2, n, m.primary, m.s, m.t);
    st_of = p;
  } else {
    colours(planes + L.primary, t.primary_constant, m.primary);
  }
  if (L.secondary >= 0) colours(planes + L.secondary, t.secondary_constant, m.secondary);
  if (L.fog >= 0) {
    need_weights();
    const Plane& p = planes[L.fog];
    for (int i = 0; i < n; ++i) m.fog[i] = fog_factor(s.fog, eval_at(p, i));
  }

  FragmentSpan& span = m.span;
  auto same_st = [](const Plane* a, const Plane* b) {
    return a && std::memcmp(a, b, sizeof(Plane) * 2) == 0 && std::memcmp(a + 3, b + 3, sizeof(Plane)) == 0;
  };
  int paired = -1;  // a unit whose texels a pair kernel has already written
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (L.texcoord[u] < 0) continue;
    if (u == paired) {
      span.texel[u] = m.texel[u];
      continue;
    }
    const Plane* p = planes + L.texcoord[u];
    const TexGradient& g = chunk.gradients[t.gradients + L.gradient[u]];
    const bool d = s.derivatives[u];
    if (s.tex_kernel[u] == ShadeState::TexKernel::TrilinearRepeatPot || s.tex_kernel[u] == ShadeState::TexKernel::General) need_weights();
    if (s.tex_kernel[u] == ShadeState::TexKernel::TrilinearRepeatPot) {
      TexPlanes tp;
      for (int k = 0; k < 3; ++k) {
        const Plane& q = p[k == 2 ? 3 : k];  // s, t, q
        tp.a0[k] = q.a0, tp.d1[k] = q.d1, tp.d2[k] = q.d2;
        tp.gx[k] = g.gx[k == 2 ? 3 : k], tp.gy[k] = g.gy[k == 2 ? 3 : k];
      }
      tp.q_constant = p[3].constant();
      const int v = s.tex_pair[u];
      if (v >= 0 && same_st(p, planes + L.texcoord[v]) &&
          std::memcmp(&g, &chunk.gradients[t.gradients + L.gradient[v]], sizeof(TexGradient)) == 0) {
        if (s.kernels->sample_trilinear_repeat_pot2(s.tex_chain[u], s.tex_chain[v].texels, tp, m.l1, m.l2, m.ip, n, m.texel[u], m.texel[v])) {
          paired = v;
          span.texel[u] = m.texel[u];
          continue;
        }
      }
      if (!s.kernels->sample_trilinear_repeat_pot(s.tex_chain[u], tp, m.l1, m.l2, m.ip, n, m.texel[u])) {
        project_chunk(p, g, d, m, n);
        sample_span(*s.textures[u], s.samplers[u], m.tc, static_cast<std::size_t>(n), m.texel[u]);
      }
    } else if (s.tex_kernel[u] != ShadeState::TexKernel::General) {
      // s/q and t/q exactly as project_texcoord() computes them; a 2D lookup without λ reads
      // neither r nor the derivatives.
      if (same_st(st_of, p)) {
        // m.s, m.t already hold this unit's coordinates.
      } else if (p[3].constant()) {
        const StPlanes st{{p[0].a0, p[1].a0}, {p[0].d1, p[1].d1}, {p[0].d2, p[1].d2}};
        if (weights) s.kernels->eval_st(st, 1.0 / p[3].a0, m.l1, m.l2, n, m.s, m.t);
        else s.kernels->eval_st_affine(st, 1.0 / p[3].a0, E, a, t.inv_area2, n, m.s, m.t);
      } else {
        need_weights();
        for (int i = 0; i < n; ++i) {
          const double iq = 1.0 / eval_at(p[3], i);
          m.s[i] = tex_value(eval_at(p[0], i) * iq);
          m.t[i] = tex_value(eval_at(p[1], i) * iq);
        }
      }
      st_of = p;
      const bool linear = s.tex_kernel[u] == ShadeState::TexKernel::LinearRepeatPot;
      const int v = s.tex_pair[u];
      if (v >= 0 && same_st(p, planes + L.texcoord[v])) {
        const bool both = linear ? s.kernels->sample_linear_repeat_pot2(s.tex_level[u], s.tex_level[v], m.s, m.t, n, m.texel[u], m.texel[v])
                                 : s.kernels->sample_nearest_repeat_pot2(s.tex_level[u], s.tex_level[v], m.s, m.t, n, m.texel[u], m.texel[v]);
        if (both) {
          paired = v;
          span.texel[u] = m.texel[u];
          continue;
        }
      }
      const bool done = linear ? s.kernels->sample_linear_repeat_pot(s.tex_level[u], m.s, m.t, n, m.texel[u])
                               : s.kernels->sample_nearest_repeat_pot(s.tex_level[u], m.s, m.t, n, m.texel[u]);
      if (!done) {
        for (int i = 0; i < n; ++i) {
          m.tc[i] = TexCoord{};
          m.tc[i].s = m.s[i];
          m.tc[i].t = m.t[i];
        }
        sample_span(*s.textures[u], s.samplers[u], m.tc, static_cast<std::size_t>(n), m.texel[u]);
      }
    } else {
      project_chunk(p, g, d, m, n);
      sample_span(*s.textures[u], s.samplers[u], m.tc, static_cast<std::size_t>(n), m.texel[u]);
    }
    span.texel[u] = m.texel[u];
  }

  span.count = static_cast<std::size_t>(n);
  span.primary = m.primary;
  span.secondary = L.secondary >= 0 ? m.secondary : nullptr;
  span.fog = L.fog >= 0 ? m.fog : nullptr;
  span.live = s.depth_test ? m.live : nullptr;
  span.color = crow;
  span.passed = s.depth_write ? m.passed : nullptr;
  s.pipeline.run(span);

  if (rows) {
    scatter(false);
    if (s.depth_write) {
      // A select over the whole chunk (it vectorises), then the rows.
      s.kernels->write_passed(m.passed, m.z, n, m.zs);
      scatter(true);
    }
  } else if (s.depth_write) {
    s.kernels->write_passed(m.passed, m.z, n, drow);
  }
}

}  // namespace

void shade_span(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span& span, Framebuffer& fb,
                SpanScratch& scratch) {
  for (int x = span.x0; x < span.x1; x += kSpanChunk) {
    const RowPiece p{span.y, x, std::min(kSpanChunk, span.x1 - x)};
    shade_chunk(s, t, chunk, &p, 1, p.n, fb, scratch);
  }
}

void shade_spans(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span* spans, int count, Framebuffer& fb,
                 SpanScratch& scratch) {
  int total = 0;
  for (int i = 0; i < count; ++i) total += spans[i].x1 - spans[i].x0;
  if (count < 2 || total >= kGatherBelow * count) {
    for (int i = 0; i < count; ++i) shade_span(s, t, chunk, spans[i], fb, scratch);
    return;
  }
  // Chunks of up to kSpanChunk fragments across the rows; a span that does not fit continues in
  // the next chunk. Each span adds at most one piece to a chunk, so a chunk has at most `count`.
  RowPiece* pieces = scratch.pieces;
  int np = 0, n = 0;
  for (int i = 0; i < count; ++i) {
    for (int x = spans[i].x0; x < spans[i].x1;) {
      const int take = std::min(spans[i].x1 - x, kSpanChunk - n);
      pieces[np++] = {spans[i].y, x, take};
      n += take;
      x += take;
      if (n == kSpanChunk) {
        shade_chunk(s, t, chunk, pieces, np, n, fb, scratch);
        np = n = 0;
      }
    }
  }
  if (n > 0) shade_chunk(s, t, chunk, pieces, np, n, fb, scratch);
}

}  // namespace ffr
