// combiners/reference.cpp — the exact rational reference. Read it beside the GL 1.5 spec;
// every switch follows one table.
#include "combiners/reference.h"

#include <cstdlib>

namespace ffr::ref {
namespace {

// Checked arithmetic: the reference never wraps silently.
Wide checked_mul(Wide a, Wide b) {
  Wide r;
  if (__builtin_mul_overflow(a, b, &r)) std::abort();
  return r;
}
Wide checked_add(Wide a, Wide b) {
  Wide r;
  if (__builtin_add_overflow(a, b, &r)) std::abort();
  return r;
}
Wide checked_sub(Wide a, Wide b) {
  Wide r;
  if (__builtin_sub_overflow(a, b, &r)) std::abort();
  return r;
}

Wide gcd(Wide a, Wide b) {
  a = a < 0 ? -a : a;
  while (b != 0) {
    const Wide t = a % b;
    a = b;
    b = t;
  }
  return a;
}

// Keeps numbers small; the pipeline's denominators are products of 255 and 2 and stay far
// below the limit, so this rarely does anything.
Q reduce(Q x) {
  if (x.d > (Wide{1} << 30)) {
    const Wide g = gcd(x.n, x.d);
    if (g > 1) x = {x.n / g, x.d / g};
  }
  return x;
}

Q half() { return q(1, 2); }
Q one() { return q(1); }

}  // namespace

Q q(std::int64_t n, std::int64_t d) { return Q{n, d}; }
Q operator+(Q a, Q b) {
  if (a.d == b.d) return {checked_add(a.n, b.n), a.d};
  return reduce({checked_add(checked_mul(a.n, b.d), checked_mul(b.n, a.d)), checked_mul(a.d, b.d)});
}
Q operator-(Q a, Q b) {
  if (a.d == b.d) return {checked_sub(a.n, b.n), a.d};
  return reduce({checked_sub(checked_mul(a.n, b.d), checked_mul(b.n, a.d)), checked_mul(a.d, b.d)});
}
Q operator*(Q a, Q b) { return reduce({checked_mul(a.n, b.n), checked_mul(a.d, b.d)}); }
bool operator<(Q a, Q b) { return checked_mul(a.n, b.d) < checked_mul(b.n, a.d); }
bool operator==(Q a, Q b) { return checked_mul(a.n, b.d) == checked_mul(b.n, a.d); }
Q min(Q a, Q b) { return b < a ? b : a; }
Q max(Q a, Q b) { return a < b ? b : a; }
// d > 0 always, so the sign of n and n against d decide the comparisons with 0 and 1.
Q clamp01(Q x) { return x.n <= 0 ? q(0) : (x.n >= x.d ? one() : x); }

std::uint8_t to_unorm8(Q x) {
  const Q v = clamp01(x) * q(255);
  const Wide k = v.n / v.d;                    // floor: 0 <= v <= 255
  const Wide twice_rem = 2 * (v.n - k * v.d);  // 2·frac·d, in [0, 2d)
  Wide r = k;
  if (twice_rem > v.d || (twice_rem == v.d && (k & 1) != 0)) r = k + 1;  // nearest; ties to even
  return static_cast<std::uint8_t>(r);
}

namespace {

struct Colour {
  Q r, g, b, a;
};

Colour unorm(Rgba8 c) { return {ref::unorm(c.r), ref::unorm(c.g), ref::unorm(c.b), ref::unorm(c.a)}; }
Rgba8 round_colour(const Colour& c) { return {to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b), to_unorm8(c.a)}; }

// GL 1.5 table 3.21: the texture source colour (Cs, As) from the texel's components, stored
// with L and I in r and A in a.
Colour texture_source(BaseFormat f, Rgba8 t) {
  const Colour c = unorm(t);
  switch (f) {
    case BaseFormat::Alpha: return {q(0), q(0), q(0), c.a};
    case BaseFormat::Luminance: return {c.r, c.r, c.r, one()};
    case BaseFormat::LuminanceAlpha: return {c.r, c.r, c.r, c.a};
    case BaseFormat::Intensity: return {c.r, c.r, c.r, c.r};
    case BaseFormat::Rgb: return {c.r, c.g, c.b, one()};
    case BaseFormat::Rgba: return c;
  }
  std::abort();
}

// GL 1.5 tables 3.22 and 3.23, ADD with ARB_texture_env_add's min(1, ...). Cf = incoming,
// Cs = texture source, Cc = environment colour.
Colour legacy(TexEnvMode mode, BaseFormat f, const Colour& cf, const Colour& cs, const Colour& cc) {
  using F = BaseFormat;
  auto each = [](const Colour& x, const Colour& y, auto op, Q alpha) { return Colour{op(x.r, y.r), op(x.g, y.g), op(x.b, y.b), alpha}; };
  auto mul = [](Q x, Q y) { return x * y; };
  auto add = [](Q x, Q y) { return min(one(), x + y); };
  auto blend = [&](Q f_, Q s_, Q c_) { return f_ * (one() - s_) + c_ * s_; };
  switch (mode) {
    case TexEnvMode::Replace:
      switch (f) {
        case F::Alpha: return {cf.r, cf.g, cf.b, cs.a};
        case F::Luminance: case F::Rgb: return {cs.r, cs.g, cs.b, cf.a};
        default: return cs;  // LUMINANCE_ALPHA, INTENSITY, RGBA
      }
    case TexEnvMode::Modulate:
      switch (f) {
        case F::Alpha: return {cf.r, cf.g, cf.b, cf.a * cs.a};
        case F::Luminance: case F::Rgb: return each(cf, cs, mul, cf.a);
        default: return each(cf, cs, mul, cf.a * cs.a);
      }
    case TexEnvMode::Decal:
      switch (f) {
        case F::Rgb: return {cs.r, cs.g, cs.b, cf.a};
        case F::Rgba:
          return {cf.r * (one() - cs.a) + cs.r * cs.a, cf.g * (one() - cs.a) + cs.g * cs.a, cf.b * (one() - cs.a) + cs.b * cs.a, cf.a};
        default: return cf;  // undefined in GL; passes the incoming colour (docs/datapath.md §5)
      }
    case TexEnvMode::Blend: {
      const Colour rgb{blend(cf.r, cs.r, cc.r), blend(cf.g, cs.g, cc.g), blend(cf.b, cs.b, cc.b), q(0)};
      switch (f) {
        case F::Alpha: return {cf.r, cf.g, cf.b, cf.a * cs.a};
        case F::Luminance: case F::Rgb: return {rgb.r, rgb.g, rgb.b, cf.a};
        case F::Intensity: return {rgb.r, rgb.g, rgb.b, blend(cf.a, cs.a, cc.a)};
        default: return {rgb.r, rgb.g, rgb.b, cf.a * cs.a};
      }
    }
    case TexEnvMode::Add:
      switch (f) {
        case F::Alpha: return {cf.r, cf.g, cf.b, cf.a * cs.a};
        case F::Luminance: case F::Rgb: return each(cf, cs, add, cf.a);
        case F::Intensity: return each(cf, cs, add, add(cf.a, cs.a));
        default: return each(cf, cs, add, cf.a * cs.a);
      }
    case TexEnvMode::Combine: break;
  }
  std::abort();
}

struct UnitInputs {
  const FragmentState& state;
  int unit;
  Colour previous, primary;
  const Fragment& f;
};

// GL 1.5 table 3.25 (with ARB_texture_env_crossbar): the colour a source names. A crossbar
// source naming a disabled unit reads (0,0,0,0), as llvmpipe does (docs/datapath.md §3).
Colour source_colour(Source s, const UnitInputs& in) {
  switch (s) {
    case Source::Texture: return texture_source(in.state.units[in.unit].format, in.f.texel[in.unit]);
    case Source::Constant: return unorm(in.state.units[in.unit].env.env_color);
    case Source::PrimaryColor: return in.primary;
    case Source::Previous: return in.previous;
    default: {
      const int k = crossbar_unit(s);
      if (!in.state.units[k].enabled) return {q(0), q(0), q(0), q(0)};
      return texture_source(in.state.units[k].format, in.f.texel[k]);
    }
  }
}

// Table 3.26: operands. An RGB argument is a triple; an alpha argument is a scalar.
Colour rgb_argument(Operand op, const Colour& c) {
  switch (op) {
    case Operand::SrcColor: return c;
    case Operand::OneMinusSrcColor: return {one() - c.r, one() - c.g, one() - c.b, q(0)};
    case Operand::SrcAlpha: return {c.a, c.a, c.a, q(0)};
    case Operand::OneMinusSrcAlpha: return {one() - c.a, one() - c.a, one() - c.a, q(0)};
  }
  std::abort();
}

Q alpha_argument(Operand op, const Colour& c) { return op == Operand::OneMinusSrcAlpha ? one() - c.a : c.a; }

// Table 3.24 on one component.
Q combine_function(CombineFunc f, Q a0, Q a1, Q a2) {
  switch (f) {
    case CombineFunc::Replace: return a0;
    case CombineFunc::Modulate: return a0 * a1;
    case CombineFunc::Add: return a0 + a1;
    case CombineFunc::AddSigned: return a0 + a1 - half();
    case CombineFunc::Interpolate: return a0 * a2 + a1 * (one() - a2);
    case CombineFunc::Subtract: return a0 - a1;
    default: std::abort();
  }
}

Q dot3_value(const Colour& a0, const Colour& a1) {
  return q(4) * ((a0.r - half()) * (a1.r - half()) + (a0.g - half()) * (a1.g - half()) + (a0.b - half()) * (a1.b - half()));
}

bool compare(CompareFunc f, int a, int ref) {
  switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return a < ref;
    case CompareFunc::Equal: return a == ref;
    case CompareFunc::Lequal: return a <= ref;
    case CompareFunc::Greater: return a > ref;
    case CompareFunc::Notequal: return a != ref;
    case CompareFunc::Gequal: return a >= ref;
    case CompareFunc::Always: return true;
  }
  std::abort();
}

// GL 1.5 table 4.1.
Q factor(BlendFactor f, int channel, const Colour& s, const Colour& d, const Colour& c) {
  auto pick = [channel](const Colour& x) { return channel == 0 ? x.r : channel == 1 ? x.g : channel == 2 ? x.b : x.a; };
  switch (f) {
    case BlendFactor::Zero: return q(0);
    case BlendFactor::One: return one();
    case BlendFactor::SrcColor: return pick(s);
    case BlendFactor::OneMinusSrcColor: return one() - pick(s);
    case BlendFactor::DstColor: return pick(d);
    case BlendFactor::OneMinusDstColor: return one() - pick(d);
    case BlendFactor::SrcAlpha: return s.a;
    case BlendFactor::OneMinusSrcAlpha: return one() - s.a;
    case BlendFactor::DstAlpha: return d.a;
    case BlendFactor::OneMinusDstAlpha: return one() - d.a;
    case BlendFactor::ConstantColor: return pick(c);
    case BlendFactor::OneMinusConstantColor: return one() - pick(c);
    case BlendFactor::ConstantAlpha: return c.a;
    case BlendFactor::OneMinusConstantAlpha: return one() - c.a;
    case BlendFactor::SrcAlphaSaturate: return channel == 3 ? one() : min(s.a, one() - d.a);
  }
  std::abort();
}

Q equation(BlendEquation e, Q s, Q sf, Q d, Q df) {
  switch (e) {
    case BlendEquation::FuncAdd: return s * sf + d * df;
    case BlendEquation::FuncSubtract: return s * sf - d * df;
    case BlendEquation::FuncReverseSubtract: return d * df - s * sf;
    case BlendEquation::Min: return min(s, d);
    case BlendEquation::Max: return max(s, d);
  }
  std::abort();
}

}  // namespace

Rgba8 texture_unit(const FragmentState& state, int unit, Rgba8 incoming, const Fragment& f) {
  const TextureUnit& u = state.units[unit];
  if (!u.enabled) return incoming;  // GL 1.5 §3.8.15: a disabled unit passes its input on
  const TexEnv& e = u.env;
  const UnitInputs in{state, unit, unorm(incoming), unorm(f.primary), f};
  if (e.mode != TexEnvMode::Combine)
    return round_colour(legacy(e.mode, u.format, in.previous, texture_source(u.format, f.texel[unit]), unorm(e.env_color)));

  Colour rgb[3];
  Q alpha[3];
  for (int i = 0; i < 3; ++i) {
    rgb[i] = rgb_argument(e.operand_rgb[i], source_colour(e.source_rgb[i], in));
    alpha[i] = alpha_argument(e.operand_alpha[i], source_colour(e.source_alpha[i], in));
  }
  const Q rgb_scale = q(e.rgb_scale), alpha_scale = q(e.alpha_scale);
  Rgba8 out;
  switch (e.combine_rgb) {
    case CombineFunc::Dot3Rgb:
    case CombineFunc::Dot3Rgba:
    case CombineFunc::Dot3RgbExt:
    case CombineFunc::Dot3RgbaExt: {
      const bool ext = e.combine_rgb == CombineFunc::Dot3RgbExt || e.combine_rgb == CombineFunc::Dot3RgbaExt;
      const bool rgba = e.combine_rgb == CombineFunc::Dot3Rgba || e.combine_rgb == CombineFunc::Dot3RgbaExt;
      const Q dot = dot3_value(rgb[0], rgb[1]);
      out.r = out.g = out.b = to_unorm8(dot * (ext ? one() : rgb_scale));
      // DOT3_RGBA writes the dot to alpha with ALPHA_SCALE (docs/datapath.md §4); DOT3_RGB leaves
      // alpha to COMBINE_ALPHA. The EXT tokens never scale the dot.
      out.a = rgba ? to_unorm8(dot * (ext ? one() : alpha_scale))
                   : to_unorm8(combine_function(e.combine_alpha, alpha[0], alpha[1], alpha[2]) * alpha_scale);
      return out;
    }
    default: break;
  }
  out.r = to_unorm8(combine_function(e.combine_rgb, rgb[0].r, rgb[1].r, rgb[2].r) * rgb_scale);
  out.g = to_unorm8(combine_function(e.combine_rgb, rgb[0].g, rgb[1].g, rgb[2].g) * rgb_scale);
  out.b = to_unorm8(combine_function(e.combine_rgb, rgb[0].b, rgb[1].b, rgb[2].b) * rgb_scale);
  out.a = to_unorm8(combine_function(e.combine_alpha, alpha[0], alpha[1], alpha[2]) * alpha_scale);
  return out;
}

Rgba8 texturing(const FragmentState& state, const Fragment& f) {
  Rgba8 c = f.primary;  // at unit 0, PREVIOUS is the primary colour
  for (int u = 0; u < kMaxTextureUnits; ++u) c = texture_unit(state, u, c, f);
  return c;
}

Rgba8 blend(const BlendState& b, Rgba8 src, Rgba8 dst) {
  const Colour s = unorm(src), d = unorm(dst), c = unorm(b.color);
  Rgba8 out;
  out.r = to_unorm8(equation(b.equation_rgb, s.r, factor(b.src_rgb, 0, s, d, c), d.r, factor(b.dst_rgb, 0, s, d, c)));
  out.g = to_unorm8(equation(b.equation_rgb, s.g, factor(b.src_rgb, 1, s, d, c), d.g, factor(b.dst_rgb, 1, s, d, c)));
  out.b = to_unorm8(equation(b.equation_rgb, s.b, factor(b.src_rgb, 2, s, d, c), d.b, factor(b.dst_rgb, 2, s, d, c)));
  out.a = to_unorm8(equation(b.equation_alpha, s.a, factor(b.src_alpha, 3, s, d, c), d.a, factor(b.dst_alpha, 3, s, d, c)));
  return out;
}

Result shade(const FragmentState& state, const Fragment& f) {
  if (!f.live) return {f.dst, false};
  Rgba8 c = texturing(state, f);
  if (state.color_sum) {  // GL 1.5 §3.9
    const Colour p = unorm(c), s = unorm(f.secondary);
    c = round_colour({p.r + s.r, p.g + s.g, p.b + s.b, p.a});
  }
  if (state.fog) {  // §3.10: C = f·Cr + (1 - f)·Cfog, alpha unchanged
    const Q fog = ref::unorm(f.fog);
    const Colour r = unorm(c), fc = unorm(state.fog_color);
    c = round_colour({fog * r.r + (one() - fog) * fc.r, fog * r.g + (one() - fog) * fc.g, fog * r.b + (one() - fog) * fc.b, r.a});
  }
  if (state.coverage) c.a = to_unorm8(unorm(c.a) * unorm(f.coverage));  // §3.12: alpha times coverage
  if (state.alpha_test.enabled && !compare(state.alpha_test.func, c.a, state.alpha_test.ref)) return {f.dst, false};
  // §4.1.10: the logic op, when enabled, takes blending's place (table 4.5, bitwise).
  const auto logic = [&](std::uint8_t s8, std::uint8_t d8) {
    const unsigned s = s8, d = d8;
    unsigned r = 0;
    switch (state.logic_op) {
      case LogicOp::Clear: r = 0; break;
      case LogicOp::And: r = s & d; break;
      case LogicOp::AndReverse: r = s & ~d; break;
      case LogicOp::Copy: r = s; break;
      case LogicOp::AndInverted: r = ~s & d; break;
      case LogicOp::Noop: r = d; break;
      case LogicOp::Xor: r = s ^ d; break;
      case LogicOp::Or: r = s | d; break;
      case LogicOp::Nor: r = ~(s | d); break;
      case LogicOp::Equiv: r = ~(s ^ d); break;
      case LogicOp::Invert: r = ~d; break;
      case LogicOp::OrReverse: r = s | ~d; break;
      case LogicOp::CopyInverted: r = ~s; break;
      case LogicOp::OrInverted: r = ~s | d; break;
      case LogicOp::Nand: r = ~(s & d); break;
      case LogicOp::Set: r = 0xFF; break;
    }
    return static_cast<std::uint8_t>(r & 0xFFu);
  };
  const Rgba8 blended = state.logic_op_enabled ? Rgba8{logic(c.r, f.dst.r), logic(c.g, f.dst.g), logic(c.b, f.dst.b), logic(c.a, f.dst.a)}
                        : state.blend.enabled  ? blend(state.blend, c, f.dst)
                                               : c;
  const auto& m = state.color_mask;
  return {{m[0] ? blended.r : f.dst.r, m[1] ? blended.g : f.dst.g, m[2] ? blended.b : f.dst.b, m[3] ? blended.a : f.dst.a}, true};
}

void run(const FragmentState& state, const FragmentSpan& span) {
  for (std::size_t i = 0; i < span.count; ++i) {
    Fragment f;
    f.primary = span.primary[i];
    if (state.color_sum) f.secondary = span.secondary[i];
    if (state.fog) f.fog = span.fog[i];
    if (state.coverage) f.coverage = span.coverage[i];
    for (int u = 0; u < kMaxTextureUnits; ++u)
      if (state.units[u].enabled) f.texel[u] = span.texel[u][i];
    f.dst = span.color[i];
    f.live = span.live == nullptr || span.live[i] != 0;
    const Result r = shade(state, f);
    span.color[i] = r.color;
    if (span.passed) span.passed[i] = r.passed ? 1 : 0;
  }
}

}  // namespace ffr::ref
