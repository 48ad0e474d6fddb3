// combiners/pipeline.cpp — compile() canonicalises the fragment state, picks the kernels and the
// instruction set; run() walks the span in chunks of kPipelineChunk fragments through the chunk
// kernel of that instruction set (pipeline_kernels.h). Every stage is a loop over a chunk with
// the state decision (function, operand, factor) taken outside the loop.
#include "combiners/pipeline.h"

#include <algorithm>
#include <stdexcept>

#include "combiners/combine.h"
#include "combiners/texenv.h"

namespace ffr {
namespace isa_sse2 { extern const FragmentPipeline::ChunkFn kRunChunk; }
namespace isa_avx2 { extern const FragmentPipeline::ChunkFn kRunChunk; }
namespace isa_avx512 { extern const FragmentPipeline::ChunkFn kRunChunk; }

namespace {

bool is_func(const TexEnv& e, CombineFunc rgb, CombineFunc alpha) {
  return e.combine_rgb == rgb && e.combine_alpha == alpha && e.rgb_scale == 1 && e.alpha_scale == 1;
}

// Whether one half (RGB or alpha) of an env reads exactly TEXTURE and `other` as its first two
// arguments, in either order, both with the plain operand (SRC_COLOR for RGB, SRC_ALPHA for
// alpha). Used for MODULATE and DOT3, which are symmetric in those two arguments bit for bit
// (mul8(a, b) = mul8(b, a), dot3_term(a, b) = dot3_term(b, a)).
bool texture_and(const std::array<Source, 3>& src, const std::array<Operand, 3>& op, Operand plain, Source other) {
  return op[0] == plain && op[1] == plain &&
         ((src[0] == Source::Texture && src[1] == other) || (src[0] == other && src[1] == Source::Texture));
}

// MODULATE(TEXTURE, other) on RGB and alpha at scale 1.
bool modulate_texture(const TexEnv& e, Source other) {
  return is_func(e, CombineFunc::Modulate, CombineFunc::Modulate) && texture_and(e.source_rgb, e.operand_rgb, Operand::SrcColor, other) &&
         texture_and(e.source_alpha, e.operand_alpha, Operand::SrcAlpha, other);
}

bool simple_blend(const BlendState& b, BlendFactor s, BlendFactor d) {
  return b.src_rgb == s && b.src_alpha == s && b.dst_rgb == d && b.dst_alpha == d && b.equation_rgb == BlendEquation::FuncAdd &&
         b.equation_alpha == BlendEquation::FuncAdd;
}

}  // namespace

const char* name(PipelineKernel k) {
  static const char* const names[] = {"generic", "passthrough", "modulate", "replace", "dot3_modulate"};
  return names[static_cast<int>(k)];
}

const char* name(BlendKernel k) {
  static const char* const names[] = {"generic", "off", "one_one", "dst_color_src_color", "dst_color_zero", "src_alpha_one_minus_src_alpha",
                                      "logic_op"};
  return names[static_cast<int>(k)];
}

FragmentPipeline FragmentPipeline::compile(const FragmentState& state, Isa isa) {
  if (const std::string why = validate(state); !why.empty()) throw std::invalid_argument("invalid fragment state: " + why);
  FragmentPipeline p;
  if (!p.select_isa(isa)) throw std::invalid_argument(std::string("this CPU cannot run the pipeline kernels for ") + name(isa));
  Program& prog = p.prog_;
  prog.state = state;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnit& unit = state.units[u];
    if (!unit.enabled) continue;
    Stage& s = prog.stages[prog.stage_count++];
    s.unit = u;
    s.format = unit.format;
    s.env = to_combine(unit.env, unit.format);
    // Resolve the sources of the arguments the functions read: TEXTUREn naming this unit is
    // TEXTURE; at the first enabled unit PREVIOUS is the primary colour (GL 1.5 §3.8.13, a
    // disabled unit passes its input on); TEXTUREn naming a disabled unit reads (0,0,0,0)
    // (docs/datapath.md §3). Unread arguments keep their sources and never read zero, so
    // they cannot keep a kernel from matching.
    const int n_rgb = is_dot3(s.env.combine_rgb) ? 2 : combine_arg_count(s.env.combine_rgb);
    const int n_alpha = is_dot3_rgba(s.env.combine_rgb) ? 0 : combine_arg_count(s.env.combine_alpha);
    auto resolve = [&](Source& src, bool& zero) {
      if (src == texture_unit_source(u)) src = Source::Texture;
      if (src == Source::Previous && prog.stage_count == 1) src = Source::PrimaryColor;
      zero = is_crossbar(src) && !state.units[crossbar_unit(src)].enabled;
    };
    for (int i = 0; i < n_rgb; ++i) resolve(s.env.source_rgb[i], s.zero_rgb[i]);
    for (int i = 0; i < n_alpha; ++i) resolve(s.env.source_alpha[i], s.zero_alpha[i]);
  }
  prog.color_mask_all = state.color_mask == std::array<bool, 4>{true, true, true, true};

  // Kernel choice: the chains the bump-mapping techniques draw, else the generic stage loop.
  const auto no_zero = [](const Stage& s) {
    return s.zero_rgb == std::array<bool, 3>{} && s.zero_alpha == std::array<bool, 3>{};
  };
  if (prog.stage_count == 0) {
    prog.kernel = PipelineKernel::Passthrough;
  } else if (prog.stage_count == 1 && no_zero(prog.stages[0])) {
    const TexEnv& e = prog.stages[0].env;
    if (modulate_texture(e, Source::PrimaryColor))
      prog.kernel = PipelineKernel::Modulate;
    else if (is_func(e, CombineFunc::Replace, CombineFunc::Replace) && e.operand_rgb[0] == Operand::SrcColor &&
             e.operand_alpha[0] == Operand::SrcAlpha && (e.source_rgb[0] == Source::Texture || e.source_rgb[0] == Source::PrimaryColor) &&
             (e.source_alpha[0] == Source::Texture || e.source_alpha[0] == Source::PrimaryColor)) {
      // REPLACE of each half from the texture or the primary colour (PREVIOUS at the first
      // stage): legacy REPLACE on every format (LUMINANCE and RGB keep Af, ALPHA keeps Cf).
      prog.kernel = PipelineKernel::Replace;
      prog.replace_texture_bits = (e.source_rgb[0] == Source::Texture ? 0x00FFFFFFu : 0u) | (e.source_alpha[0] == Source::Texture ? 0xFF000000u : 0u);
    }
  } else if (prog.stage_count == 2 && no_zero(prog.stages[0]) && no_zero(prog.stages[1])) {
    const TexEnv& e0 = prog.stages[0].env;
    // The first stage's alpha is whatever COMBINE_ALPHA says; the kernel handles
    // MODULATE(TEXTURE, PRIMARY_COLOR) (the default, PREVIOUS being the primary colour) only.
    const bool dot0 = is_func(e0, CombineFunc::Dot3Rgb, CombineFunc::Modulate) &&
                      texture_and(e0.source_rgb, e0.operand_rgb, Operand::SrcColor, Source::PrimaryColor) &&
                      texture_and(e0.source_alpha, e0.operand_alpha, Operand::SrcAlpha, Source::PrimaryColor);
    if (dot0 && modulate_texture(prog.stages[1].env, Source::Previous)) prog.kernel = PipelineKernel::Dot3Modulate;
  }

  const BlendState& b = state.blend;
  if (state.logic_op_enabled) prog.blend_kernel = BlendKernel::LogicOp;
  else if (!b.enabled) prog.blend_kernel = BlendKernel::Off;
  else if (simple_blend(b, BlendFactor::One, BlendFactor::One)) prog.blend_kernel = BlendKernel::OneOne;
  else if (simple_blend(b, BlendFactor::DstColor, BlendFactor::SrcColor)) prog.blend_kernel = BlendKernel::DstColorSrcColor;
  else if (simple_blend(b, BlendFactor::DstColor, BlendFactor::Zero)) prog.blend_kernel = BlendKernel::DstColorZero;
  else if (simple_blend(b, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)) prog.blend_kernel = BlendKernel::SrcAlphaOneMinusSrcAlpha;
  return p;
}

bool FragmentPipeline::select_isa(Isa isa) {
  isa = resolve(isa);
  if (!isa_supported(isa)) return false;
  isa_ = isa;
  run_chunk_ = isa == Isa::Avx512 ? isa_avx512::kRunChunk : isa == Isa::Avx2 ? isa_avx2::kRunChunk : isa_sse2::kRunChunk;
  return true;
}

void FragmentPipeline::run(const FragmentSpan& span) const {
  for (std::size_t begin = 0; begin < span.count; begin += kPipelineChunk)
    run_chunk_(prog_, span, begin, std::min(kPipelineChunk, span.count - begin), false);
}

void FragmentPipeline::run_generic(const FragmentSpan& span) const {
  for (std::size_t begin = 0; begin < span.count; begin += kPipelineChunk)
    run_chunk_(prog_, span, begin, std::min(kPipelineChunk, span.count - begin), true);
}

}  // namespace ffr
