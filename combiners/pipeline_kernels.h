// combiners/pipeline_kernels.h — the bodies of FragmentPipeline's chunk kernels, compiled once
// per instruction set by pipeline_<isa>.cpp into namespace ffr::FFR_ISA_NS (per-file flags in
// combiners/CMakeLists.txt; combiners/isa.h picks one at run time). Integer arithmetic only,
// written as branch-free loops over a chunk so each compiler target vectorises them its own way:
// the same bytes on every instruction set (tests/combiners_pipeline_test runs each against
// ref::run).
#include <algorithm>
#include <cstring>

#include "combiners/blend.h"
#include "combiners/combine.h"
#include "combiners/pipeline.h"
#include "combiners/texenv.h"

#ifndef FFR_ISA_NS
#error "pipeline_kernels.h is included by pipeline_<isa>.cpp, which define FFR_ISA_NS"
#endif

namespace ffr::FFR_ISA_NS {
namespace {

constexpr std::size_t kChunk = kPipelineChunk;

// Chunk buffers are scratch that every stage writes before it reads, so they are left
// uninitialised: Rgba8's default member initialisers would zero-fill each buffer per chunk.
// Rgba8 is an aggregate, hence an implicit-lifetime type: the byte storage creates its objects.
struct Chunk {
  alignas(32) unsigned char raw[kChunk * sizeof(Rgba8)];
  Rgba8* data() { return reinterpret_cast<Rgba8*>(raw); }
  const Rgba8* data() const { return reinterpret_cast<const Rgba8*>(raw); }
  Rgba8& operator[](std::size_t i) { return data()[i]; }
  const Rgba8& operator[](std::size_t i) const { return data()[i]; }
};
using AlphaChunk = std::array<std::uint8_t, kChunk>;

// The source a crossbar argument naming a disabled unit reads: (0,0,0,0).
constexpr Rgba8 kZeroChunk[kChunk]{};

constexpr std::uint8_t u8(Chan v) { return static_cast<std::uint8_t>(v); }

// Byte-wise kernels over 4·n channel bytes (or n pixels), written with 16-bit lane arithmetic
// and no branches so the compiler vectorises them. Rgba8 is four bytes, so a span of Rgba8 is
// a span of channel bytes (access through unsigned char is always allowed).
using Byte = std::uint8_t;
const Byte* bytes(const Rgba8* p) { return reinterpret_cast<const Byte*>(p); }
Byte* bytes(Rgba8* p) { return reinterpret_cast<Byte*>(p); }

// round(t / 255) as a multiply-shift: equal to div255_round(t) = floor((t + 127) / 255) for
// every 0 <= t <= 65,152 (checked exhaustively by the static_asserts below; no ties exist,
// unorm8.h's lemma), so for any product of two 8-bit values and for s·a + d·(255 - a), both at
// most 255² = 65,025. Every intermediate fits in 16 bits (in wider integers the same formula
// holds up to 65,662; t + 128 wraps in 16 bits from 65,408, and from 65,153 on the result is
// 256, which a byte cannot hold anyway).
constexpr Byte div255_u16(std::uint16_t t) {
  const std::uint16_t u = static_cast<std::uint16_t>(t + 128);
  return static_cast<Byte>(static_cast<std::uint16_t>(u + (u >> 8)) >> 8);
}

// The exhaustive check over [lo, hi], in slices small enough for clang's default
// -fconstexpr-steps.
constexpr bool div255_u16_exact(std::uint32_t lo, std::uint32_t hi) {
  for (std::uint32_t t = lo; t <= hi; ++t)
    if (div255_u16(static_cast<std::uint16_t>(t)) != div255_round(static_cast<Chan>(t))) return false;
  return true;
}
static_assert(div255_u16_exact(0, 16383));
static_assert(div255_u16_exact(16384, 32767));
static_assert(div255_u16_exact(32768, 49151));
static_assert(div255_u16_exact(49152, 65152));
static_assert(div255_u16(65025) == 255 && div255_u16(65152) == 255);

// out[j] = mul8(a[j], b[j]) for j < m.
void mul8_bytes(const Byte* __restrict__ a, const Byte* __restrict__ b, Byte* __restrict__ out, std::size_t m) {
  for (std::size_t j = 0; j < m; ++j) out[j] = div255_u16(static_cast<std::uint16_t>(a[j] * b[j]));
}

// Four bytes of a pixel as one 32-bit word and back (memcpy: no aliasing assumptions).
inline std::uint32_t load32(const Rgba8* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline void store32(Rgba8* p, std::uint32_t v) { std::memcpy(static_cast<void*>(p), &v, 4); }

// texenv.h expand_texel() on pixel words (r in the low byte, a in the high one): masks,
// shifts and a multiply that replicates a byte, which vectorise in 32-bit lanes (per-member
// Rgba8 stores interleaved bytes).
template <BaseFormat F>
void expand_words(const Rgba8* in, Rgba8* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t w = load32(&in[i]), r = w & 0xFFu, a = w & 0xFF000000u;
    std::uint32_t e = w;
    if constexpr (F == BaseFormat::Alpha) e = a;
    if constexpr (F == BaseFormat::Luminance) e = r * 0x00010101u | 0xFF000000u;
    if constexpr (F == BaseFormat::LuminanceAlpha) e = r * 0x00010101u | a;
    if constexpr (F == BaseFormat::Intensity) e = r * 0x01010101u;
    if constexpr (F == BaseFormat::Rgb) e = w | 0xFF000000u;
    store32(&out[i], e);
  }
}

void expand_chunk(BaseFormat format, const Rgba8* in, Rgba8* out, std::size_t n) {
  switch (format) {
    case BaseFormat::Alpha: return expand_words<BaseFormat::Alpha>(in, out, n);
    case BaseFormat::Luminance: return expand_words<BaseFormat::Luminance>(in, out, n);
    case BaseFormat::LuminanceAlpha: return expand_words<BaseFormat::LuminanceAlpha>(in, out, n);
    case BaseFormat::Intensity: return expand_words<BaseFormat::Intensity>(in, out, n);
    case BaseFormat::Rgb: return expand_words<BaseFormat::Rgb>(in, out, n);
    case BaseFormat::Rgba: return expand_words<BaseFormat::Rgba>(in, out, n);
  }
}

// RGB argument: operand applied to a source chunk; alpha of the result is unused.
void rgb_operand(Operand op, const Rgba8* src, Rgba8* out, std::size_t n) {
  switch (op) {
    case Operand::SrcColor:
      for (std::size_t i = 0; i < n; ++i) out[i] = src[i];
      break;
    case Operand::OneMinusSrcColor:
      for (std::size_t i = 0; i < n; ++i) out[i] = {u8(inv8(src[i].r)), u8(inv8(src[i].g)), u8(inv8(src[i].b)), 0};
      break;
    case Operand::SrcAlpha:
      for (std::size_t i = 0; i < n; ++i) out[i] = {src[i].a, src[i].a, src[i].a, 0};
      break;
    case Operand::OneMinusSrcAlpha:
      for (std::size_t i = 0; i < n; ++i) {
        const auto v = u8(inv8(src[i].a));
        out[i] = {v, v, v, 0};
      }
      break;
  }
}

void alpha_operand(Operand op, const Rgba8* src, std::uint8_t* out, std::size_t n) {
  if (op == Operand::OneMinusSrcAlpha) {
    for (std::size_t i = 0; i < n; ++i) out[i] = u8(inv8(src[i].a));
  } else {
    for (std::size_t i = 0; i < n; ++i) out[i] = src[i].a;
  }
}

template <CombineFunc F>
void rgb_func(const Chunk* arg, Chan scale, Rgba8* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const Rgba8 a0 = arg[0][i], a1 = arg[1][i], a2 = arg[2][i];
    out[i].r = u8(combine_channel<F>(a0.r, a1.r, a2.r, scale));
    out[i].g = u8(combine_channel<F>(a0.g, a1.g, a2.g, scale));
    out[i].b = u8(combine_channel<F>(a0.b, a1.b, a2.b, scale));
  }
}

template <CombineFunc F>
void alpha_func(const AlphaChunk* arg, Chan scale, Rgba8* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i].a = u8(combine_channel<F>(arg[0][i], arg[1][i], arg[2][i], scale));
}

void apply_rgb(CombineFunc f, const Chunk* arg, Chan scale, Rgba8* out, std::size_t n) {
  switch (f) {
    case CombineFunc::Replace: return rgb_func<CombineFunc::Replace>(arg, scale, out, n);
    case CombineFunc::Modulate: return rgb_func<CombineFunc::Modulate>(arg, scale, out, n);
    case CombineFunc::Add: return rgb_func<CombineFunc::Add>(arg, scale, out, n);
    case CombineFunc::AddSigned: return rgb_func<CombineFunc::AddSigned>(arg, scale, out, n);
    case CombineFunc::Interpolate: return rgb_func<CombineFunc::Interpolate>(arg, scale, out, n);
    case CombineFunc::Subtract: return rgb_func<CombineFunc::Subtract>(arg, scale, out, n);
    default:
      for (std::size_t i = 0; i < n; ++i) {
        const auto d = u8(dot3(arg[0][i], arg[1][i], scale));
        out[i].r = out[i].g = out[i].b = d;
      }
  }
}

void apply_alpha(CombineFunc f, const AlphaChunk* arg, Chan scale, Rgba8* out, std::size_t n) {
  switch (f) {
    case CombineFunc::Replace: return alpha_func<CombineFunc::Replace>(arg, scale, out, n);
    case CombineFunc::Modulate: return alpha_func<CombineFunc::Modulate>(arg, scale, out, n);
    case CombineFunc::Add: return alpha_func<CombineFunc::Add>(arg, scale, out, n);
    case CombineFunc::AddSigned: return alpha_func<CombineFunc::AddSigned>(arg, scale, out, n);
    case CombineFunc::Interpolate: return alpha_func<CombineFunc::Interpolate>(arg, scale, out, n);
    case CombineFunc::Subtract: return alpha_func<CombineFunc::Subtract>(arg, scale, out, n);
    default: break;  // validate() rejects DOT3 for COMBINE_ALPHA
  }
}

template <BlendFactor F>
void factor_loop(int c, const Rgba8* src, const Rgba8* dst, Rgba8 k, std::uint8_t* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = u8(blend_factor(F, c, src[i], dst[i], k));
}

void blend_factors(BlendFactor f, int c, const Rgba8* src, const Rgba8* dst, Rgba8 k, std::uint8_t* out, std::size_t n) {
  switch (f) {
#define FFR_FACTOR(F) \
  case BlendFactor::F: return factor_loop<BlendFactor::F>(c, src, dst, k, out, n);
    FFR_FACTOR(Zero)
    FFR_FACTOR(One)
    FFR_FACTOR(SrcColor)
    FFR_FACTOR(OneMinusSrcColor)
    FFR_FACTOR(DstColor)
    FFR_FACTOR(OneMinusDstColor)
    FFR_FACTOR(SrcAlpha)
    FFR_FACTOR(OneMinusSrcAlpha)
    FFR_FACTOR(DstAlpha)
    FFR_FACTOR(OneMinusDstAlpha)
    FFR_FACTOR(ConstantColor)
    FFR_FACTOR(OneMinusConstantColor)
    FFR_FACTOR(ConstantAlpha)
    FFR_FACTOR(OneMinusConstantAlpha)
    FFR_FACTOR(SrcAlphaSaturate)
#undef FFR_FACTOR
  }
}

std::uint8_t& channel(Rgba8& v, int c) { return c == 0 ? v.r : c == 1 ? v.g : c == 2 ? v.b : v.a; }
std::uint8_t channel(const Rgba8& v, int c) { return c == 0 ? v.r : c == 1 ? v.g : c == 2 ? v.b : v.a; }

template <BlendEquation E>
void equation_loop(int c, const Rgba8* src, const std::uint8_t* sf, const Rgba8* dst, const std::uint8_t* df, Rgba8* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) channel(out[i], c) = u8(blend_channel<E>(channel(src[i], c), sf[i], channel(dst[i], c), df[i]));
}

void blend_equation(BlendEquation e, int c, const Rgba8* src, const std::uint8_t* sf, const Rgba8* dst, const std::uint8_t* df, Rgba8* out,
                    std::size_t n) {
  switch (e) {
    case BlendEquation::FuncAdd: return equation_loop<BlendEquation::FuncAdd>(c, src, sf, dst, df, out, n);
    case BlendEquation::FuncSubtract: return equation_loop<BlendEquation::FuncSubtract>(c, src, sf, dst, df, out, n);
    case BlendEquation::FuncReverseSubtract: return equation_loop<BlendEquation::FuncReverseSubtract>(c, src, sf, dst, df, out, n);
    case BlendEquation::Min: return equation_loop<BlendEquation::Min>(c, src, sf, dst, df, out, n);
    case BlendEquation::Max: return equation_loop<BlendEquation::Max>(c, src, sf, dst, df, out, n);
  }
}

void blend_generic(const BlendState& b, const Rgba8* src, const Rgba8* dst, Rgba8* out, std::size_t n) {
  AlphaChunk sf, df;
  for (int c = 0; c < 4; ++c) {
    const bool alpha = c == 3;
    blend_factors(alpha ? b.src_alpha : b.src_rgb, c, src, dst, b.color, sf.data(), n);
    blend_factors(alpha ? b.dst_alpha : b.dst_rgb, c, src, dst, b.color, df.data(), n);
    blend_equation(alpha ? b.equation_alpha : b.equation_rgb, c, src, sf.data(), dst, df.data(), out, n);
  }
}

template <CompareFunc F>
void alpha_test_loop(const Rgba8* frag, Chan ref, std::uint8_t* pass, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) pass[i] = pass[i] & static_cast<std::uint8_t>(compare(F, frag[i].a, ref));
}

void alpha_test(const AlphaTest& t, const Rgba8* frag, std::uint8_t* pass, std::size_t n) {
  switch (t.func) {
#define FFR_ATEST(F) \
  case CompareFunc::F: return alpha_test_loop<CompareFunc::F>(frag, t.ref, pass, n);
    FFR_ATEST(Never)
    FFR_ATEST(Less)
    FFR_ATEST(Equal)
    FFR_ATEST(Lequal)
    FFR_ATEST(Greater)
    FFR_ATEST(Notequal)
    FFR_ATEST(Gequal)
    FFR_ATEST(Always)
#undef FFR_ATEST
  }
}

}  // namespace

void run_chunk(const FragmentPipeline::Program& prog, const FragmentSpan& span, std::size_t begin, std::size_t n, bool generic) {
  const FragmentState& state_ = prog.state;
  const auto& stages_ = prog.stages;
  const int stage_count_ = prog.stage_count;
  const PipelineKernel kernel_ = prog.kernel;
  const BlendKernel blend_kernel_ = prog.blend_kernel;
  const bool color_mask_all_ = prog.color_mask_all;
  const Rgba8* primary = span.primary + begin;
  Chunk frag;

  // Texturing.
  const PipelineKernel kernel = generic ? PipelineKernel::Generic : kernel_;
  switch (kernel) {
    case PipelineKernel::Passthrough:
      // Read in place unless colour sum or fog will modify the fragment colours.
      if (state_.color_sum || state_.fog || state_.coverage) std::memcpy(frag.data(), primary, n * sizeof(Rgba8));
      break;
    case PipelineKernel::Modulate: {
      Chunk tex;
      const Rgba8* t = span.texel[stages_[0].unit] + begin;
      if (stages_[0].format != BaseFormat::Rgba) {  // RGBA's expansion is the identity
        expand_chunk(stages_[0].format, t, tex.data(), n);
        t = tex.data();
      }
      mul8_bytes(bytes(t), bytes(primary), bytes(frag.data()), 4 * n);
      break;
    }
    case PipelineKernel::Replace: {
      expand_chunk(stages_[0].format, span.texel[stages_[0].unit] + begin, frag.data(), n);
      const std::uint32_t m = prog.replace_texture_bits;
      if (m != 0xFFFFFFFFu)
        for (std::size_t i = 0; i < n; ++i) store32(&frag[i], (load32(&frag[i]) & m) | (load32(&primary[i]) & ~m));
      break;
    }
    case PipelineKernel::Dot3Modulate: {
      Chunk normal_buf, base_buf, factor;
      const Rgba8* normal = span.texel[stages_[0].unit] + begin;
      const Rgba8* base = span.texel[stages_[1].unit] + begin;
      if (stages_[0].format != BaseFormat::Rgba) {
        expand_chunk(stages_[0].format, normal, normal_buf.data(), n);
        normal = normal_buf.data();
      }
      if (stages_[1].format != BaseFormat::Rgba) {
        expand_chunk(stages_[1].format, base, base_buf.data(), n);
        base = base_buf.data();
      }
      // The first stage's result (d, d, d, a) as the factor pixel, then base × factor bytewise.
      Rgba8* f = factor.data();
      // dot3(n, p, 1) = div255_round_sat(S): S clamped to [0, 255²] first (S <= 0 gives 0,
      // S >= 255² gives 255), then the exact multiply-shift; no branch, so the loop vectorises.
      // Pixels as 32-bit words with the channels taken out by shifts: 32-bit lanes throughout,
      // which every target vectorises (per-member Rgba8 access made GCC interleave bytes).
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t nw = load32(&normal[i]), pw = load32(&primary[i]);
        const auto term = [](std::uint32_t a, std::uint32_t b, int shift) {
          return (2 * static_cast<std::int32_t>((a >> shift) & 255u) - 255) * (2 * static_cast<std::int32_t>((b >> shift) & 255u) - 255);
        };
        const std::int32_t sum = term(nw, pw, 0) + term(nw, pw, 8) + term(nw, pw, 16);  // Σ dot3_term
        const std::uint32_t d = div255_u16(static_cast<std::uint16_t>(std::clamp(sum, 0, 255 * 255)));
        const std::uint32_t a = div255_u16(static_cast<std::uint16_t>((nw >> 24) * (pw >> 24)));
        store32(&f[i], d * 0x00010101u | a << 24);
      }
      mul8_bytes(bytes(base), bytes(f), bytes(frag.data()), 4 * n);
      break;
    }
    case PipelineKernel::Generic: {
      std::memcpy(frag.data(), primary, n * sizeof(Rgba8));
      // Cs, As of every enabled unit, for TEXTURE and crossbar sources.
      std::array<Chunk, kMaxTextureUnits> tex;
      for (int s = 0; s < stage_count_; ++s) expand_chunk(stages_[s].format, span.texel[stages_[s].unit] + begin, tex[stages_[s].unit].data(), n);
      Chunk constant;
      for (int s = 0; s < stage_count_; ++s) {
        const FragmentPipeline::Stage& st = stages_[s];
        const TexEnv& e = st.env;
        std::fill_n(constant.data(), n, e.env_color);
        auto source = [&](Source src, bool is_zero) -> const Rgba8* {
          if (is_zero) return kZeroChunk;
          switch (src) {
            case Source::Texture: return tex[st.unit].data();
            case Source::Constant: return constant.data();
            case Source::PrimaryColor: return primary;
            case Source::Previous: return frag.data();
            default: return tex[crossbar_unit(src)].data();
          }
        };
        std::array<Chunk, 3> arg_rgb;
        std::array<AlphaChunk, 3> arg_a;
        const int nrgb = is_dot3(e.combine_rgb) ? 2 : combine_arg_count(e.combine_rgb);
        const int na = is_dot3_rgba(e.combine_rgb) ? 0 : combine_arg_count(e.combine_alpha);  // as in compile()
        for (int i = 0; i < nrgb; ++i) rgb_operand(e.operand_rgb[i], source(e.source_rgb[i], st.zero_rgb[i]), arg_rgb[i].data(), n);
        for (int i = 0; i < na; ++i) alpha_operand(e.operand_alpha[i], source(e.source_alpha[i], st.zero_alpha[i]), arg_a[i].data(), n);
        // The arguments are copies, so the results can overwrite PREVIOUS in place.
        const Chan dot_scale = is_dot3_ext(e.combine_rgb) ? 1 : e.rgb_scale;
        apply_rgb(e.combine_rgb, arg_rgb.data(), is_dot3(e.combine_rgb) ? dot_scale : e.rgb_scale, frag.data(), n);
        if (is_dot3_rgba(e.combine_rgb)) {
          const Chan alpha_dot_scale = is_dot3_ext(e.combine_rgb) ? 1 : e.alpha_scale;
          for (std::size_t i = 0; i < n; ++i) frag[i].a = u8(dot3(arg_rgb[0][i], arg_rgb[1][i], alpha_dot_scale));
        } else {
          apply_alpha(e.combine_alpha, arg_a.data(), e.alpha_scale, frag.data(), n);
        }
      }
      break;
    }
  }

  // Colour sum (GL 1.5 §3.9): RGB saturating add of the secondary colour, alpha untouched.
  if (state_.color_sum) {
    const Rgba8* sec = span.secondary + begin;
    for (std::size_t i = 0; i < n; ++i)
      frag[i] = {u8(sat8(frag[i].r + sec[i].r)), u8(sat8(frag[i].g + sec[i].g)), u8(sat8(frag[i].b + sec[i].b)), frag[i].a};
  }
  // Fog (§3.10): C = f·Cr + (1 - f)·Cf with the 8-bit factor, the INTERPOLATE rule.
  if (state_.fog) {
    const std::uint8_t* f = span.fog + begin;
    const Rgba8 fc = state_.fog_color;
    for (std::size_t i = 0; i < n; ++i)
      frag[i] = {u8(combine_channel<CombineFunc::Interpolate>(frag[i].r, fc.r, f[i], 1)),
                 u8(combine_channel<CombineFunc::Interpolate>(frag[i].g, fc.g, f[i], 1)),
                 u8(combine_channel<CombineFunc::Interpolate>(frag[i].b, fc.b, f[i], 1)), frag[i].a};
  }

  // Antialiasing application (§3.12): alpha times the coverage, MODULATE's rounding.
  if (state_.coverage) {
    const std::uint8_t* c = span.coverage + begin;
    for (std::size_t i = 0; i < n; ++i) frag[i].a = u8(mul8(frag[i].a, c[i]));
  }

  // The fragment colours from here on: in place in the primary colours for a passthrough.
  const Rgba8* fr = kernel == PipelineKernel::Passthrough && !state_.color_sum && !state_.fog && !state_.coverage ? primary : frag.data();

  // Which fragments survive: all of them without a live mask or alpha test (no per-fragment
  // flags then, unless the caller asks for them).
  const bool all_pass = !span.live && !state_.alpha_test.enabled;
  AlphaChunk pass;
  if (!all_pass) {
    if (span.live) std::memcpy(pass.data(), span.live + begin, n);
    else std::memset(pass.data(), 1, n);
    for (std::size_t i = 0; i < n; ++i) pass[i] = pass[i] != 0;
    if (state_.alpha_test.enabled) alpha_test(state_.alpha_test, fr, pass.data(), n);
  } else if (span.passed || !color_mask_all_) {
    std::memset(pass.data(), 1, n);
  }

  Rgba8* dst = span.color + begin;
  Chunk blended;
  const Rgba8* out = blended.data();
  const BlendKernel bk =
      generic && blend_kernel_ != BlendKernel::Off && blend_kernel_ != BlendKernel::LogicOp ? BlendKernel::Generic : blend_kernel_;
  switch (bk) {
    case BlendKernel::Off: out = fr; break;
    case BlendKernel::OneOne: {
      // sat8(s + d)
      const Byte* __restrict__ s = bytes(fr);
      const Byte* __restrict__ d = bytes(dst);
      Byte* __restrict__ o = bytes(blended.data());
      for (std::size_t j = 0; j < 4 * n; ++j) o[j] = static_cast<Byte>(std::min(s[j] + d[j], 255));
      break;
    }
    case BlendKernel::DstColorSrcColor: {
      // div255_round_sat(2·s·d): 2·s·d >= 255² saturates, and below it the multiply-shift is exact.
      const Byte* __restrict__ s = bytes(fr);
      const Byte* __restrict__ d = bytes(dst);
      Byte* __restrict__ o = bytes(blended.data());
      for (std::size_t j = 0; j < 4 * n; ++j) {
        const std::uint32_t t = 2u * s[j] * d[j];
        o[j] = div255_u16(static_cast<std::uint16_t>(std::min<std::uint32_t>(t, 255 * 255)));
      }
      break;
    }
    case BlendKernel::DstColorZero: mul8_bytes(bytes(fr), bytes(dst), bytes(blended.data()), 4 * n); break;
    case BlendKernel::SrcAlphaOneMinusSrcAlpha: {
      // div255_round(s·a + d·(255 - a)), at most 255²: the source alpha broadcast to four bytes,
      // then bytewise.
      Chunk alpha;
      for (std::size_t i = 0; i < n; ++i) store32(&alpha[i], fr[i].a * 0x01010101u);
      const Byte* __restrict__ s = bytes(fr);
      const Byte* __restrict__ a = bytes(alpha.data());
      const Byte* __restrict__ d = bytes(dst);
      Byte* __restrict__ o = bytes(blended.data());
      for (std::size_t j = 0; j < 4 * n; ++j)
        o[j] = div255_u16(static_cast<std::uint16_t>(s[j] * a[j] + d[j] * (255 - a[j])));
      break;
    }
    case BlendKernel::Generic: blend_generic(state_.blend, fr, dst, blended.data(), n); break;
    case BlendKernel::LogicOp: {
      const LogicOp op = state_.logic_op;
      const Byte* __restrict__ s = bytes(fr);
      const Byte* __restrict__ d = bytes(dst);
      Byte* __restrict__ o = bytes(blended.data());
      for (std::size_t j = 0; j < 4 * n; ++j) o[j] = logic_op(op, s[j], d[j]);
      break;
    }
  }

  if (color_mask_all_ && all_pass) {
    // Every fragment passes: a copy.
    if (out != dst) std::memcpy(static_cast<void*>(dst), out, n * sizeof(Rgba8));
  } else if (color_mask_all_) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t m = 0u - pass[i];  // pass is 0 or 1
      store32(&dst[i], (load32(&out[i]) & m) | (load32(&dst[i]) & ~m));
    }
  } else {
    const auto& m = state_.color_mask;
    for (std::size_t i = 0; i < n; ++i) {
      if (!pass[i]) continue;
      dst[i] = {m[0] ? out[i].r : dst[i].r, m[1] ? out[i].g : dst[i].g, m[2] ? out[i].b : dst[i].b, m[3] ? out[i].a : dst[i].a};
    }
  }
  if (span.passed) std::memcpy(span.passed + begin, pass.data(), n);
}


extern const FragmentPipeline::ChunkFn kRunChunk;
const FragmentPipeline::ChunkFn kRunChunk = run_chunk;

}  // namespace ffr::FFR_ISA_NS
