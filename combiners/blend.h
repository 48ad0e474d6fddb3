// combiners/blend.h — framebuffer blending (GL 1.5 §4.1.8; EXT_blend_color, EXT_blend_minmax,
// EXT_blend_subtract, EXT_blend_func_separate) on 8-bit source, destination and factors.
// Rounded once per equation (docs/datapath.md §6):
//   FUNC_ADD               (s·S + d·D)/255   min(255, div255_round(s·S + d·D))
//   FUNC_SUBTRACT          (s·S - d·D)/255   n <= 0 -> 0, else min(255, div255_round(n))
//   FUNC_REVERSE_SUBTRACT  (d·D - s·S)/255   likewise
//   MIN, MAX               min(s, d), max(s, d): exact, factors ignored
// No tie can occur (unorm8.h lemma).
#pragma once

#include "combiners/state.h"
#include "combiners/unorm8.h"

namespace ffr {

// The 8-bit factor for one channel. `c` is the channel index 0..3 (3 = alpha, which uses the
// alpha column of GL table 4.1). SRC_ALPHA_SATURATE is min(As, 255 - Ad) for RGB and 255 for A.
constexpr Chan blend_factor(BlendFactor f, int c, Rgba8 src, Rgba8 dst, Rgba8 constant) {
  auto chan = [c](Rgba8 v) -> Chan { return c == 0 ? v.r : c == 1 ? v.g : c == 2 ? v.b : v.a; };
  switch (f) {
    case BlendFactor::Zero: return 0;
    case BlendFactor::One: return 255;
    case BlendFactor::SrcColor: return chan(src);
    case BlendFactor::OneMinusSrcColor: return inv8(chan(src));
    case BlendFactor::DstColor: return chan(dst);
    case BlendFactor::OneMinusDstColor: return inv8(chan(dst));
    case BlendFactor::SrcAlpha: return src.a;
    case BlendFactor::OneMinusSrcAlpha: return inv8(src.a);
    case BlendFactor::DstAlpha: return dst.a;
    case BlendFactor::OneMinusDstAlpha: return inv8(dst.a);
    case BlendFactor::ConstantColor: return chan(constant);
    case BlendFactor::OneMinusConstantColor: return inv8(chan(constant));
    case BlendFactor::ConstantAlpha: return constant.a;
    case BlendFactor::OneMinusConstantAlpha: return inv8(constant.a);
    case BlendFactor::SrcAlphaSaturate: return c == 3 ? 255 : (src.a < inv8(dst.a) ? src.a : inv8(dst.a));
  }
  return 0;
}

// One channel of the blend equation on source s, destination d and their factors.
template <BlendEquation E>
constexpr Chan blend_channel(Chan s, Chan sf, Chan d, Chan df) {
  if constexpr (E == BlendEquation::FuncAdd) {
    const Chan n = s * sf + d * df;
    return n >= 255 * 255 ? 255 : div255_round(n);
  } else if constexpr (E == BlendEquation::FuncSubtract) {
    return div255_round_sat(s * sf - d * df);
  } else if constexpr (E == BlendEquation::FuncReverseSubtract) {
    return div255_round_sat(d * df - s * sf);
  } else if constexpr (E == BlendEquation::Min) {
    return s < d ? s : d;
  } else {
    return s > d ? s : d;
  }
}

}  // namespace ffr
