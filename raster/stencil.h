// raster/stencil.h — the stencil test and its operations (GL 1.5 §4.1.5, GL 1.4's wrapping
// INCR_WRAP and DECR_WRAP) on an 8-bit stencil buffer.
// In: the state of glStencilFunc, glStencilOp and glStencilMask, a stored value. Out: whether the
// test passes, and the value an operation stores.
// Order (GL 1.5 §4.1): alpha test, stencil test, depth test. A fragment failing the alpha test
// changes nothing; one failing the stencil test stores op(fail); one passing it and failing the
// depth test op(depth_fail); one passing both op(depth_pass) — each through the write mask.
// With the test disabled the buffer is neither tested nor written.
#pragma once

#include <cstdint>

#include "combiners/state.h"

namespace ffr {

enum class StencilOp : std::uint8_t { Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap };

struct StencilState {
  bool test = false;
  CompareFunc func = CompareFunc::Always;
  int ref = 0;  // clamped to [0, 255] (the buffer's range) when it is used
  std::uint8_t value_mask = 0xFF, write_mask = 0xFF;
  StencilOp fail = StencilOp::Keep, depth_fail = StencilOp::Keep, depth_pass = StencilOp::Keep;
  friend bool operator==(const StencilState&, const StencilState&) = default;
  std::uint8_t clamped_ref() const { return static_cast<std::uint8_t>(ref < 0 ? 0 : ref > 255 ? 255 : ref); }
};

// (ref & value_mask) func (stored & value_mask), the reference the incoming value.
constexpr bool stencil_passes(CompareFunc func, std::uint8_t ref, std::uint8_t value_mask, std::uint8_t stored) {
  return compare(func, ref & value_mask, stored & value_mask);
}

// What `op` stores over `old`: INCR and DECR saturate at 255 and 0, the WRAP forms wrap modulo
// 256, INVERT flips every bit; only the write mask's bits change.
constexpr std::uint8_t stencil_apply(StencilOp op, std::uint8_t old, std::uint8_t ref, std::uint8_t write_mask) {
  int v = old;
  switch (op) {
    case StencilOp::Keep: v = old; break;
    case StencilOp::Zero: v = 0; break;
    case StencilOp::Replace: v = ref; break;
    case StencilOp::Incr: v = old == 255 ? 255 : old + 1; break;
    case StencilOp::Decr: v = old == 0 ? 0 : old - 1; break;
    case StencilOp::Invert: v = ~old & 0xFF; break;
    case StencilOp::IncrWrap: v = (old + 1) & 0xFF; break;
    case StencilOp::DecrWrap: v = (old + 255) & 0xFF; break;
  }
  return static_cast<std::uint8_t>((old & ~write_mask) | (v & write_mask));
}

}  // namespace ffr
