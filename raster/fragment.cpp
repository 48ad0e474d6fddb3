// raster/fragment.cpp — spans into chunks. A span is cut into chunks at the edges of the anchor
// blocks (interpolate.h kAnchorCols, = kSpanChunk); the short spans of a small triangle are
// gathered into chunks across its rows, each piece within one block. Each chunk is
// shaded by the draw's chunk shader (span_kernels.h), which runs the draw's span program
// (ShadeState) with the instruction set's kernels.
#include "raster/fragment.h"

#include <algorithm>
#include <cstring>

#include "raster/smooth.h"

namespace ffr {
namespace {

// A stippled polygon's spans: the runs of kept pixels become the pieces of chunks (at most
// kMaxPieces pieces and kSpanChunk fragments each, every piece within one anchor block).
void shade_stippled(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span* spans, int count, Framebuffer& fb,
                    SpanScratch& scratch) {
  RowPiece* pieces = scratch.pieces;
  int np = 0, n = 0;
  for (int i = 0; i < count; ++i) {
    const Span& sp = spans[i];
    const std::uint32_t row = s.stipple_rows[static_cast<std::size_t>(sp.y & 31)];
    for (int x = sp.x0; x < sp.x1;) {
      if (((row >> (x & 31)) & 1u) == 0) {
        ++x;
        continue;
      }
      int end = x + 1;
      const int limit = std::min({sp.x1, x + (kSpanChunk - n), anchor_col(x) + kAnchorCols});
      while (end < limit && ((row >> (end & 31)) & 1u) != 0) ++end;
      pieces[np++] = {sp.y, x, end - x};
      n += end - x;
      x = end;
      if (n == kSpanChunk || np == kMaxPieces) {
        s.shade_chunk(s, t, chunk, pieces, np, n, fb, scratch);
        np = n = 0;
      }
    }
  }
  if (n > 0) s.shade_chunk(s, t, chunk, pieces, np, n, fb, scratch);
}

// A smooth primitive's spans: the runs of pixels with a sample inside (and, for a filled polygon,
// kept by the polygon stipple) become the pieces of chunks, their coverage in scratch.cov in
// fragment order, where the chunk shader hands it to the pipeline.
[[gnu::noinline]] void shade_smooth(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span* spans, int count,
                                    Framebuffer& fb, SpanScratch& scratch) {
  const SmoothRegion r = smooth_region(t);
  RowPiece* pieces = scratch.pieces;
  std::uint16_t cnt[kSpanChunk];
  int np = 0, n = 0;
  for (int i = 0; i < count; ++i) {
    const Span& sp = spans[i];
    for (int xb = sp.x0; xb < sp.x1; xb += kSpanChunk) {
      const int len = std::min(kSpanChunk, sp.x1 - xb);
      smooth_counts(r, sp.y, xb, len, cnt);
      const auto kept = [&](int x) { return cnt[x - xb] != 0 && !s.stippled_out(t, x, sp.y); };
      for (int x = xb; x < xb + len;) {
        if (!kept(x)) {
          ++x;
          continue;
        }
        int end = x + 1;
        const int limit = std::min({xb + len, x + (kSpanChunk - n), anchor_col(x) + kAnchorCols});
        while (end < limit && kept(end)) ++end;
        for (int k = x; k < end; ++k) scratch.cov[n + (k - x)] = coverage8(cnt[k - xb]);
        pieces[np++] = {sp.y, x, end - x};
        n += end - x;
        x = end;
        if (n == kSpanChunk || np == kMaxPieces) {
          s.shade_chunk(s, t, chunk, pieces, np, n, fb, scratch);
          np = n = 0;
        }
      }
    }
  }
  if (n > 0) s.shade_chunk(s, t, chunk, pieces, np, n, fb, scratch);
}

// A draw with smooth primitives or the polygon stipple (ShadeState::cut_spans): true when the
// spans were shaded here. The coverage the pipeline reads is scratch.cov: a smooth primitive's,
// or whole pixels for the draw's other triangles.
[[gnu::noinline, gnu::cold]] bool cut_spans(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span* spans,
                                            int count, Framebuffer& fb, SpanScratch& scratch) {
  if (s.fragment.coverage) {
    scratch.span.coverage = scratch.cov;
    if (smooth_kind(t.line.kind)) {
      shade_smooth(s, t, chunk, spans, count, fb, scratch);
      return true;
    }
    std::memset(scratch.cov, 255, sizeof scratch.cov);
  }
  if (!(s.stipple && t.filled)) return false;
  shade_stippled(s, t, chunk, spans, count, fb, scratch);
  return true;
}

}  // namespace

void shade_span(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span& span, Framebuffer& fb,
                SpanScratch& scratch) {
  if (s.cut_spans) [[unlikely]]
    if (cut_spans(s, t, chunk, &span, 1, fb, scratch)) return;
  for (int x = span.x0; x < span.x1;) {
    const RowPiece p{span.y, x, std::min(anchor_col(x) + kAnchorCols, span.x1) - x};
    s.shade_chunk(s, t, chunk, &p, 1, p.n, fb, scratch);
    x += p.n;
  }
}

void shade_spans(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span* spans, int count, Framebuffer& fb,
                 SpanScratch& scratch) {
  if (s.cut_spans) [[unlikely]]
    if (cut_spans(s, t, chunk, spans, count, fb, scratch)) return;
  int total = 0;
  for (int i = 0; i < count; ++i) total += spans[i].x1 - spans[i].x0;
  if (count < 2 || total >= kGatherBelow * count) {
    for (int i = 0; i < count; ++i) shade_span(s, t, chunk, spans[i], fb, scratch);
    return;
  }
  // Chunks of up to kSpanChunk fragments across the rows; a span that does not fit continues in
  // the next chunk. Each span adds at most two pieces to a chunk (cut at a block's edge), so a
  // chunk has at most 2·count <= kMaxPieces.
  RowPiece* pieces = scratch.pieces;
  int np = 0, n = 0;
  for (int i = 0; i < count; ++i) {
    for (int x = spans[i].x0; x < spans[i].x1;) {
      const int take = std::min({spans[i].x1 - x, kSpanChunk - n, anchor_col(x) + kAnchorCols - x});
      pieces[np++] = {spans[i].y, x, take};
      n += take;
      x += take;
      if (n == kSpanChunk) {
        s.shade_chunk(s, t, chunk, pieces, np, n, fb, scratch);
        np = n = 0;
      }
    }
  }
  if (n > 0) s.shade_chunk(s, t, chunk, pieces, np, n, fb, scratch);
}

}  // namespace ffr
