// raster/fragment.cpp — spans into chunks. A span is cut into chunks at the edges of the anchor
// blocks (interpolate.h kAnchorCols, = kSpanChunk); the short spans of a small triangle are
// gathered into chunks across its rows, each piece within one block. Each chunk is
// shaded by the draw's chunk shader (span_kernels.h), which runs the draw's span program
// (ShadeState) with the instruction set's kernels.
#include "raster/fragment.h"

#include <algorithm>

namespace ffr {

void shade_span(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span& span, Framebuffer& fb,
                SpanScratch& scratch) {
  for (int x = span.x0; x < span.x1;) {
    const RowPiece p{span.y, x, std::min(anchor_col(x) + kAnchorCols, span.x1) - x};
    s.shade_chunk(s, t, chunk, &p, 1, p.n, fb, scratch);
    x += p.n;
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
