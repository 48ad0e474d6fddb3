// raster/shade_chunk_impl.h — the chunk shader (span_kernels.h): one chunk of a triangle's
// fragments under a draw's span program (fragment.h ShadeState), compiled once per instruction
// set after span_kernels_impl.h, whose kernels it calls directly. Each stage is a loop over the
// chunk with its decision taken before the loop: edge values, depth and the depth test, weights,
// colours (a constant colour is a fill), the fog factor, each program step's texel fetch, the
// FragmentPipeline, the depth write. Per-fragment arithmetic is interpolate.h's, shared with the
// reference; the kernels compute the same bits (span_kernels_impl.h says why).
#include "raster/fragment.h"

#ifndef FFR_ISA_NS
#error "shade_chunk_impl.h is included by span_kernels_<isa>.cpp, which define FFR_ISA_NS"
#endif

namespace ffr::FFR_ISA_NS {
namespace {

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

// The general fetch of a Linear or Nearest unit from the s/q, t/q in m.s, m.t (a chunk outside
// the kernels' range): a 2D lookup without λ reads neither r nor the derivatives.
void sample_st_general(const ShadeState& s, int u, SpanScratch& m, int n) {
  for (int i = 0; i < n; ++i) {
    m.tc[i] = TexCoord{};
    m.tc[i].s = m.s[i];
    m.tc[i].t = m.t[i];
  }
  sample_span(*s.textures[u], s.samplers[u], m.tc, static_cast<std::size_t>(n), m.texel[u]);
}

// Where a chunk's fragments lie on the anchor grid (interpolate.h kAnchorCols x kAnchorRows),
// found once per chunk of an affine triangle and shared by its colour and coordinate planes. A
// gathered chunk gets each fragment's column and row offsets in its own block (m.col, m.rowr).
struct ChunkAnchors {
  bool single = true;  // every piece in the block of (xb, yb)
  int xb = 0, yb = 0;
  double e1 = 0, e2 = 0;  // edge values 1 and 2 at the centre of the anchor pixel (xb, yb)
};

ChunkAnchors find_anchors(const TriangleSetup& t, const RowPiece* pieces, int count, SpanScratch& m) {
  ChunkAnchors a;
  a.xb = anchor_col(pieces[0].x);
  a.yb = anchor_row(pieces[0].y);
  a.e1 = static_cast<double>(t.edge[1].at(a.xb, a.yb));
  a.e2 = static_cast<double>(t.edge[2].at(a.xb, a.yb));
  if (count == 1) return a;
  int o = 0;
  for (int q = 0; q < count; ++q) {
    const RowPiece& r = pieces[q];
    const int xb = anchor_col(r.x), yb = anchor_row(r.y);
    a.single = a.single && xb == a.xb && yb == a.yb;
    const float j0 = static_cast<float>(r.x - xb), rr = static_cast<float>(r.y - yb);
    // Whole blocks of 16 (the arrays have the room): no scalar tail per piece; what lands past
    // the piece is rewritten by the next.
    const int n16 = (r.n + 15) & ~15;
    for (int k = 0; k < n16; ++k) {
      m.col[o + k] = j0 + kStepsF[static_cast<std::size_t>(k)];
      m.rowr[o + k] = rr;
    }
    o += r.n;
  }
  return a;
}

// The anchored planes `planes` (K of them: anchor value A and slopes Dx, Dy each) evaluated at
// the chunk's fragments, each plane's values through `out(k)`: a chunk of one row or of one
// block by the block kernels; pieces in several blocks get their row values per fragment.
// anchor(k, e1, e2) is plane k's A at an anchor with those edge values.
template <int K, class Anchor, class RowKernel, class BlockKernel, class GivenKernel>
void eval_anchored(const TriangleSetup& t, const RowPiece* pieces, int count, const ChunkAnchors& a, const float* dy, Anchor anchor,
                   RowKernel row_kernel, BlockKernel block_kernel, GivenKernel given_kernel, SpanScratch& m) {
  float A[K], row[K];
  // Each row value from its anchor in a register: a vector load of A just written as scalars
  // would wait for the stores (no store forwarding from four narrow stores to a wide load).
  const int r0 = pieces[0].y - a.yb;
  for (int k = 0; k < K; ++k) {
    const float v = anchor(k, a.e1, a.e2);
    A[k] = v;
    row[k] = anchored_row(v, dy[k], r0);
  }
  if (count == 1) {
    row_kernel(row, static_cast<float>(pieces[0].x - a.xb));
    return;
  }
  if (a.single) return block_kernel(A);
  // Pieces in several blocks: the anchor values of each block once (pieces come row by row).
  int o = 0, bx = a.xb, by = a.yb;
  for (int q = 0; q < count; ++q) {
    const RowPiece& r = pieces[q];
    const int xb = anchor_col(r.x), yb = anchor_row(r.y);
    if (xb != bx || yb != by) {
      bx = xb, by = yb;
      const double e1 = static_cast<double>(t.edge[1].at(xb, yb)), e2 = static_cast<double>(t.edge[2].at(xb, yb));
      for (int k = 0; k < K; ++k) A[k] = anchor(k, e1, e2);
    }
    for (int k = 0; k < K; ++k) std::fill_n(m.rowc[k] + o, r.n, anchored_row(A[k], dy[k], r.y - yb));
    o += r.n;
  }
  given_kernel();
}

// The colours of an affine triangle's chunk from its four colour planes p (interpolate.h
// colour_anchor() ... colour_at()).
void affine_colours(const Plane* p, const TriangleSetup& t, const RowPiece* pieces, int count, const ChunkAnchors& a, int n, Rgba8* out,
                    SpanScratch& m) {
  const double inv = t.inv_area2;
  const double ax1 = static_cast<double>(t.edge[1].a), ax2 = static_cast<double>(t.edge[2].a);
  const double ay1 = static_cast<double>(t.edge[1].b), ay2 = static_cast<double>(t.edge[2].b);
  ColourSlopes slopes;
  float dy[4];
  for (int ch = 0; ch < 4; ++ch) {
    slopes.dx[ch] = colour_slope(p[ch], ax1, ax2, inv);
    dy[ch] = colour_slope(p[ch], ay1, ay2, inv);
  }
  eval_anchored<4>(
      t, pieces, count, a, dy, [&](int k, double e1, double e2) { return colour_anchor(p[k], e1, e2, inv); },
      [&](const float* row, float j0) { anchored_colours_row(row, slopes, j0, n, out); },
      [&](const float* A) { anchored_colours_block(A, dy, slopes, m.col, m.rowr, n, out); },
      [&] { anchored_colours_given(m.rowc[0], m.rowc[1], m.rowc[2], m.rowc[3], slopes, m.col, n, out); }, m);
}

// The anchored s/q, t/q of an affine triangle whose q is constant (p: its planes s, t, r, q;
// interpolate.h coord_anchor()) into s_out, t_out (m.rowc[0..1] serve as scratch).
void anchored_st(const Plane* p, const TriangleSetup& t, const RowPiece* pieces, int count, const ChunkAnchors& a, int n, SpanScratch& m,
                 float* s_out, float* t_out) {
  const double iq = 1.0 / p[3].a0, inv = t.inv_area2;
  const double ax1 = static_cast<double>(t.edge[1].a), ax2 = static_cast<double>(t.edge[2].a);
  const double ay1 = static_cast<double>(t.edge[1].b), ay2 = static_cast<double>(t.edge[2].b);
  const float dx[2] = {coord_slope(p[0], iq, ax1, ax2, inv), coord_slope(p[1], iq, ax1, ax2, inv)};
  const float dy[2] = {coord_slope(p[0], iq, ay1, ay2, inv), coord_slope(p[1], iq, ay1, ay2, inv)};
  eval_anchored<2>(
      t, pieces, count, a, dy, [&](int k, double e1, double e2) { return coord_anchor(p[k], iq, e1, e2, inv); },
      [&](const float* row, float j0) { anchored_st_row(row[0], row[1], dx[0], dx[1], j0, n, s_out, t_out); },
      [&](const float* A) { anchored_st_block(A[0], A[1], dy[0], dy[1], dx[0], dx[1], m.col, m.rowr, n, s_out, t_out); },
      [&] { anchored_st_given(m.rowc[0], m.rowc[1], dx[0], dx[1], m.col, n, s_out, t_out); }, m);
}

// project_chunk()'s coordinates replaced by the anchored s/q, t/q, r/q of an affine triangle
// whose q is constant (the general path: one fragment at a time, as sample() takes them).
void anchor_projected(const Plane* p, const TriangleSetup& t, const RowPiece* pieces, int count, SpanScratch& m) {
  const double sx1 = static_cast<double>(t.edge[1].a), sx2 = static_cast<double>(t.edge[2].a);
  const double sy1 = static_cast<double>(t.edge[1].b), sy2 = static_cast<double>(t.edge[2].b);
  int o = 0;
  for (int q = 0; q < count; ++q) {
    const RowPiece& r = pieces[q];
    const int xb = anchor_col(r.x), yb = anchor_row(r.y);
    const double e1 = static_cast<double>(t.edge[1].at(xb, yb)), e2 = static_cast<double>(t.edge[2].at(xb, yb));
    for (int k = 0; k < r.n; ++k) anchored_texcoord(p, e1, e2, sx1, sx2, sy1, sy2, t.inv_area2, r.x + k - xb, r.y - yb, m.tc[o + k]);
    o += r.n;
  }
}

// The n fragments of a chunk whose edge values `e` gives (RowEdges along one row, GivenEdges
// gathered from several), at the `count` row pieces `pieces`, their colours and stored depths at
// crow and drow (stencil values at srow). Returns false when it wrote nothing (every fragment
// failed the depth test, and no stencil operation can change the buffer).
// edges_ready() makes e's values available: a gathered chunk's are formed only when the depth
// test or the weights read them (an affine triangle's anchored planes do not). Stencil: the
// draw's stencil test is on (s.stencil), compiled apart so that draws without it carry none of it.
template <bool Stencil, class Edges, class EdgesReady>
bool shade(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Edges& e, const EdgesReady& edges_ready,
           const RowPiece* pieces, int count, int n, Rgba8* crow, std::uint32_t* drow, std::uint8_t* srow, SpanScratch& m) {
  const AttributeLayout& L = s.layout;
  const Plane* planes = chunk.planes.data() + t.planes;
  bool any = true;
  if (s.depth_test) {
    edges_ready();
    const double dp[3] = {t.depth.z0, t.depth.g1, t.depth.g2};
    any = depth_test(dp, e, n, s.depth_func, drow, m.z, m.live);
  }
  const StencilState& st = s.stencil_state;
  const std::uint8_t ref = st.clamped_ref();
  if constexpr (Stencil) {
    // The stencil test beside the depth test, neither with a side effect yet: live = S and Z.
    for (int i = 0; i < n; ++i) {
      m.zpass[i] = s.depth_test ? m.live[i] : 1;
      m.spass[i] = stencil_passes(st.func, ref, st.value_mask, srow[i]) ? 1 : 0;
      m.live[i] = m.zpass[i] & m.spass[i];
    }
  } else if (!any) {
    return false;
  }

  // Weights, structure of arrays so the attribute loops below vectorise: filled only once
  // something needs them (an affine triangle's colours and constant-q coordinates are anchored
  // planes and need none). Whole vectors of 16: the trilinear kernel reads that padding.
  bool weights = false;
  auto need_weights = [&] {
    if (weights) return;
    weights = true;
    edges_ready();
    const int nw = std::min(kSpanChunk, (n + 15) & ~15);
    if (t.affine) {
      affine_weights_loop(e, t.inv_area2, nw, m.l1, m.l2);
      if (s.needs_inv_p) std::fill_n(m.ip, nw, t.inv_area2);
    } else {
      perspective_weights_loop(e, t.inv_w.data(), nw, m.l1, m.l2, m.ip);
    }
  };
  if (!t.affine) need_weights();
  auto eval_at = [&](const Plane& p, int i) { return eval(p, Weights{m.l1[i], m.l2[i], m.ip[i]}); };
  // Whether a colour set or a unit's coordinates take the anchored float planes
  // (interpolate.h colours_anchored(), coords_anchored()): affine, and within the slope limits.
  const double sx1 = static_cast<double>(t.edge[1].a), sx2 = static_cast<double>(t.edge[2].a);
  const double sy1 = static_cast<double>(t.edge[1].b), sy2 = static_cast<double>(t.edge[2].b);
  auto colours_float = [&](const Plane* p) { return t.affine && colours_anchored(p, sx1, sx2, sy1, sy2, t.inv_area2); };
  auto coords_float = [&](const Plane* p) { return t.affine && coords_anchored(p, sx1, sx2, sy1, sy2, t.inv_area2); };
  bool anchored = false;
  ChunkAnchors anchors;
  auto anchors_found = [&]() -> const ChunkAnchors& {
    if (!anchored) anchors = find_anchors(t, pieces, count, m), anchored = true;
    return anchors;
  };
  // Four colour planes to 8-bit colours: a constant colour is a fill (eval() of a constant plane
  // is exactly a0, and colour_anchor() of one is to_unorm8_unit(a0)); else anchored float
  // planes on an affine triangle within the slope limit, eval() on the weights otherwise.
  auto colours = [&](const Plane* p, bool constant, Rgba8* out) {
    if (constant) {
      std::fill(out, out + n, Rgba8{to_unorm8_unit(p[0].a0), to_unorm8_unit(p[1].a0), to_unorm8_unit(p[2].a0), to_unorm8_unit(p[3].a0)});
    } else if (colours_float(p)) {
      affine_colours(p, t, pieces, count, anchors_found(), n, out, m);
    } else {
      need_weights();
      eval_colours(p, m.l1, m.l2, n, out);
    }
  };

  if (s.writes_primary) {
    colours(planes + L.primary, t.primary_constant, crow);
    if (s.count_samples) m.samples += static_cast<std::uint64_t>(n);  // no test can fail
    return true;
  }
  colours(planes + L.primary, t.primary_constant, m.primary);
  if (L.secondary >= 0) colours(planes + L.secondary, t.secondary_constant, m.secondary);
  if (L.fog >= 0) {
    need_weights();
    const Plane& p = planes[L.fog];
    for (int i = 0; i < n; ++i) m.fog[i] = fog_factor(s.fog, eval_at(p, i));
  }

  FragmentSpan& span = m.span;
  for (int i = 0; i < s.step_count; ++i) {
    const TexStep& k = s.steps[static_cast<std::size_t>(i)];
    const int u = k.unit, v = k.pair;
    const Plane* p = planes + L.texcoord[u];
    span.texel[u] = m.texel[u];
    switch (k.fetch) {
      case TexFetch::Linear:
      case TexFetch::Nearest: {
        // s/q and t/q exactly as project_texcoord() computes them.
        if (k.st_held) {
          // m.s, m.t already hold this unit's coordinates.
        } else if (p[3].constant()) {
          if (coords_float(p)) {
            anchored_st(p, t, pieces, count, anchors_found(), n, m, m.s, m.t);
          } else {
            need_weights();
            eval_st(p, 1.0 / p[3].a0, m.l1, m.l2, n, m.s, m.t);
          }
        } else {
          need_weights();
          for (int j = 0; j < n; ++j) {
            const double iq = 1.0 / eval_at(p[3], j);
            m.s[j] = tex_value(eval_at(p[0], j) * iq);
            m.t[j] = tex_value(eval_at(p[1], j) * iq);
          }
        }
        const bool linear = k.fetch == TexFetch::Linear;
        if (v >= 0 && (linear ? sample_linear_repeat_pot2(s.tex_level[u], s.tex_level[v], m.s, m.t, n, m.texel[u], m.texel[v])
                              : sample_nearest_repeat_pot2(s.tex_level[u], s.tex_level[v], m.s, m.t, n, m.texel[u], m.texel[v]))) {
          span.texel[v] = m.texel[v];
          ++i;  // the next step, v's, is done
          break;
        }
        if (!(linear ? sample_linear_repeat_pot(s.tex_level[u], m.s, m.t, n, m.texel[u])
                     : sample_nearest_repeat_pot(s.tex_level[u], m.s, m.t, n, m.texel[u])))
          sample_st_general(s, u, m, n);
        break;
      }
      case TexFetch::Trilinear: {
        need_weights();
        const TexGradient& g = chunk.gradients[t.gradients + L.gradient[u]];
        // Anchored s/q, t/q into m.rowc[2..3], leaving m.s, m.t to the Linear and Nearest steps.
        const bool given = coords_float(p);
        if (given) anchored_st(p, t, pieces, count, anchors_found(), n, m, m.rowc[2], m.rowc[3]);
        const float* st = given ? m.rowc[2] : nullptr;
        if (v >= 0 && sample_trilinear_repeat_pot2(s.tex_chain[u], s.tex_chain[v].texels, p, g, m.l1, m.l2, m.ip, st, n, m.texel[u], m.texel[v])) {
          span.texel[v] = m.texel[v];
          ++i;
          break;
        }
        if (!sample_trilinear_repeat_pot(s.tex_chain[u], p, g, m.l1, m.l2, m.ip, st, n, m.texel[u])) {
          project_chunk(p, g, true, m, n);
          if (given) anchor_projected(p, t, pieces, count, m);
          sample_span(*s.textures[u], s.samplers[u], m.tc, static_cast<std::size_t>(n), m.texel[u]);
        }
        break;
      }
      case TexFetch::General: {
        need_weights();
        project_chunk(p, chunk.gradients[t.gradients + L.gradient[u]], s.derivatives[u], m, n);
        if (coords_float(p)) anchor_projected(p, t, pieces, count, m);
        sample_span(*s.textures[u], s.samplers[u], m.tc, static_cast<std::size_t>(n), m.texel[u]);
        break;
      }
    }
  }

  span.count = static_cast<std::size_t>(n);
  span.primary = m.primary;
  span.secondary = L.secondary >= 0 ? m.secondary : nullptr;
  span.fog = L.fog >= 0 ? m.fog : nullptr;
  span.live = s.depth_test || Stencil ? m.live : nullptr;
  span.color = crow;
  span.passed = s.depth_write || Stencil || s.count_samples ? m.passed : nullptr;
  if (Stencil && s.stencil_probe) {
    // Which fragments pass the alpha test, live or not: a run over a copy of the colours.
    std::memcpy(m.probe, crow, sizeof(Rgba8) * static_cast<std::size_t>(n));
    FragmentSpan probe = span;
    probe.live = nullptr;
    probe.color = m.probe;
    probe.passed = m.apass;
    s.pipeline.run(probe);
  }
  s.pipeline.run(span);
  if (s.count_samples) {
    // passed: live (stencil and depth) and through the alpha test.
    unsigned k = 0;
    for (int i = 0; i < n; ++i) k += m.passed[i];
    m.samples += k;
  }
  if (s.depth_write) write_passed(m.passed, m.z, n, drow);
  if constexpr (Stencil)
    for (int i = 0; i < n; ++i) {
      // A fragment the alpha test discards changes nothing (without the probe, a fragment that is
      // not live can only meet KEEP, or the alpha test is off).
      const bool alpha = s.stencil_probe ? m.apass[i] != 0 : (m.live[i] ? m.passed[i] != 0 : true);
      const StencilOp op = !m.spass[i] ? st.fail : !m.zpass[i] ? st.depth_fail : st.depth_pass;
      if (alpha) srow[i] = stencil_apply(op, srow[i], ref, st.write_mask);
    }
  return true;
}

// One chunk: a single piece is read and written in place in the framebuffer, with edge values
// E + k·a along the row; several pieces (short spans of a small triangle, fragment.h
// shade_spans()) are gathered into m.dst and m.zs, with their edge values per fragment in m.e,
// and scattered back after the pipeline. Every per-fragment formula is the same either way, so
// the bytes are too.
void shade_chunk(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const RowPiece* pieces, int count, int n,
                 Framebuffer& fb, SpanScratch& m) {
  // Edge values: exact integers below 2^51 at every covered pixel, so E(x) + i·a is exact in
  // double as well and needs no integer-to-double conversion per pixel.
  const double a[3] = {static_cast<double>(t.edge[0].a), static_cast<double>(t.edge[1].a), static_cast<double>(t.edge[2].a)};
  if (count == 1) {
    const int y = pieces[0].y, x = pieces[0].x;
    const double E[3] = {static_cast<double>(t.edge[0].at(x, y)), static_cast<double>(t.edge[1].at(x, y)),
                         static_cast<double>(t.edge[2].at(x, y))};
    if (s.stencil) shade<true>(s, t, chunk, RowEdges(E, a), [] {}, pieces, 1, n, fb.color_row(y) + x, fb.depth_row(y) + x, fb.stencil_row(y) + x, m);
    else shade<false>(s, t, chunk, RowEdges(E, a), [] {}, pieces, 1, n, fb.color_row(y) + x, fb.depth_row(y) + x, nullptr, m);
    return;
  }
  double Ep[3 * kMaxPieces];
  int len[kMaxPieces];
  int o = 0;
  for (int p = 0; p < count; ++p) {
    const RowPiece& r = pieces[p];
    for (int j = 0; j < 3; ++j) Ep[3 * p + j] = static_cast<double>(t.edge[j].at(r.x, r.y));
    len[p] = r.n;
    std::memcpy(m.dst + o, fb.color_row(r.y) + r.x, sizeof(Rgba8) * static_cast<std::size_t>(r.n));
    if (s.depth_test) std::memcpy(m.zs + o, fb.depth_row(r.y) + r.x, sizeof(std::uint32_t) * static_cast<std::size_t>(r.n));
    if (s.stencil) std::memcpy(m.ss + o, fb.stencil_row(r.y) + r.x, static_cast<std::size_t>(r.n));
    o += r.n;
  }
  bool filled = false;
  auto edges_ready = [&] {
    if (filled) return;
    filled = true;
    double* const e[3] = {m.e[0], m.e[1], m.e[2]};
    // e0 only for the perspective weights.
    const int j0 = t.affine ? 1 : 0;
    fill_edges(Ep, len, count, a, j0, e);
    // The padding the weight loops compute: finite values, read by no result.
    for (int j = j0; j < 3; ++j) std::fill(m.e[j] + n, m.e[j] + std::min(kSpanChunk, (n + 15) & ~15), 1.0);
  };
  const GivenEdges given{m.e[0], m.e[1], m.e[2]};
  if (!(s.stencil ? shade<true>(s, t, chunk, given, edges_ready, pieces, count, n, m.dst, m.zs, m.ss, m)
                  : shade<false>(s, t, chunk, given, edges_ready, pieces, count, n, m.dst, m.zs, nullptr, m)))
    return;
  // The colours and depths of the pieces back into their rows.
  o = 0;
  for (int p = 0; p < count; ++p) {
    const RowPiece& r = pieces[p];
    std::memcpy(fb.color_row(r.y) + r.x, m.dst + o, sizeof(Rgba8) * static_cast<std::size_t>(r.n));
    if (s.depth_write) std::memcpy(fb.depth_row(r.y) + r.x, m.zs + o, sizeof(std::uint32_t) * static_cast<std::size_t>(r.n));
    if (s.stencil) std::memcpy(fb.stencil_row(r.y) + r.x, m.ss + o, static_cast<std::size_t>(r.n));
    o += r.n;
  }
}

}  // namespace

extern const ChunkShader kChunkShader;
const ChunkShader kChunkShader = shade_chunk;

}  // namespace ffr::FFR_ISA_NS
