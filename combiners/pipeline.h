// combiners/pipeline.h — the span API: the whole per-fragment colour pipeline on N fragments.
// Stages in GL order (GL 1.5 fig. 3.11, §3.9, §3.10, §4.1): texture units 0..7 chained through
// PREVIOUS -> colour sum -> fog -> coverage -> alpha test -> blending -> colour mask.
// In: per-fragment primary colours, per-unit texels, optional secondary colours and fog factors,
// destination pixels. Out: the destination pixels, updated where the fragment survives.
// FragmentPipeline::compile() makes every state decision once; run() is a loop over the span.
// reference_run() in reference.h is the same contract computed in exact rational arithmetic.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "combiners/isa.h"
#include "combiners/state.h"
#include "combiners/unorm8.h"

namespace ffr {

struct FragmentSpan {
  std::size_t count = 0;
  const Rgba8* primary = nullptr;    // primary colour per fragment (always read)
  const Rgba8* secondary = nullptr;  // secondary colour, read when FragmentState::color_sum
  const std::uint8_t* fog = nullptr; // fog factor f as 8 bits (255 = no fog), read when ::fog
  const std::uint8_t* coverage = nullptr;  // coverage c as 8 bits (255 = full), read when ::coverage
  // Texels per enabled unit, as sampled: components at their GL places (texenv.h); expanded to
  // (Cs, As) by the unit's base format inside the pipeline. Units that are disabled are not read.
  std::array<const Rgba8*, kMaxTextureUnits> texel{};
  // Optional: 0 marks a fragment already discarded (coverage, depth test); nullptr = all live.
  const std::uint8_t* live = nullptr;
  // Destination pixels in, results out. A fragment that is not live or fails the alpha test
  // leaves its pixel unchanged.
  Rgba8* color = nullptr;
  // Optional out: 1 where the fragment was live and passed the alpha test, else 0. raster/
  // writes depth only for these.
  std::uint8_t* passed = nullptr;
};

// Which kernel compile() chose; reported by traces and benchmarks.
enum class PipelineKernel : std::uint8_t {
  Generic,        // stage by stage over chunks, any valid state
  Passthrough,    // no texture unit: the primary colour
  Modulate,       // one unit: MODULATE(TEXTURE, PREVIOUS) on RGB and alpha, scale 1, either
                  // argument order (legacy MODULATE on LUMINANCE_ALPHA, INTENSITY, RGBA too)
  Replace,        // one unit: REPLACE on RGB and alpha, scale 1, each half from TEXTURE or the
                  // primary colour (legacy REPLACE on every format)
  Dot3Modulate,   // two units: DOT3_RGB(TEXTURE, PRIMARY_COLOR) x1 with alpha MODULATE(TEXTURE,
                  // PRIMARY_COLOR) x1, then MODULATE(TEXTURE, PREVIOUS) as above
};

enum class BlendKernel : std::uint8_t {
  Generic,
  Off,            // blending disabled: write the fragment colour
  OneOne,         // FUNC_ADD, ONE, ONE (emboss pass 2)
  DstColorSrcColor,  // FUNC_ADD, DST_COLOR, SRC_COLOR (emboss base pass, 2·s·d)
  DstColorZero,   // FUNC_ADD, DST_COLOR, ZERO (DOT3 colour pass, s·d)
  SrcAlphaOneMinusSrcAlpha,  // FUNC_ADD, SRC_ALPHA, ONE_MINUS_SRC_ALPHA (transparency)
  LogicOp,        // the colour logic op, in place of blending
};

const char* name(PipelineKernel k);
const char* name(BlendKernel k);

// Fragments per chunk (raster's span chunk too): a chunk buffer is 1 KB, and a kernel uses a few.
inline constexpr std::size_t kPipelineChunk = 256;

class FragmentPipeline {
 public:
  // Canonicalises the state (legacy modes become COMBINE states, disabled units are dropped,
  // crossbar reads of disabled units become zero) and picks the kernels. `state` must be valid
  // (validate() returns ""); throws std::invalid_argument otherwise, or when this CPU cannot
  // run `isa` (combiners/isa.h; every instruction set gives the same bytes).
  static FragmentPipeline compile(const FragmentState& state, Isa isa = Isa::Auto);

  // Switches to the kernels of another instruction set; false (nothing changed) when this CPU
  // cannot run them.
  bool select_isa(Isa isa);
  Isa isa() const { return isa_; }

  // Runs the pipeline over the span. No allocation; no state decision inside the loop.
  void run(const FragmentSpan& span) const;

  // Runs the generic kernels whatever compile() chose: the fast path's own oracle, used by the
  // tests to show the specialised kernels and the generic path produce the same bytes.
  void run_generic(const FragmentSpan& span) const;

  // Whether every live fragment's pixel becomes its primary colour unchanged (no texture unit,
  // colour sum, fog, alpha test or blending; all channels written): callers may then write the
  // primary colours themselves.
  bool writes_primary() const {
    return prog_.kernel == PipelineKernel::Passthrough && prog_.blend_kernel == BlendKernel::Off && !prog_.state.color_sum && !prog_.state.fog &&
           !prog_.state.coverage &&
           !prog_.state.alpha_test.enabled && prog_.color_mask_all;
  }
  PipelineKernel kernel() const { return prog_.kernel; }
  BlendKernel blend_kernel() const { return prog_.blend_kernel; }
  const FragmentState& state() const { return prog_.state; }

  // A unit after canonicalisation, as the generic kernels execute it.
  struct Stage {
    int unit = 0;                       // the texture unit this stage belongs to
    BaseFormat format = BaseFormat::Rgba;
    TexEnv env;                         // mode Combine; sources of read arguments resolved
                                        // (TEXTUREn of itself -> TEXTURE; PREVIOUS at the first
                                        // stage -> PRIMARY_COLOR)
    std::array<bool, 3> zero_rgb{};     // argument i of RGB reads a disabled unit: (0,0,0,0)
    std::array<bool, 3> zero_alpha{};
  };

  // Everything compile() decided, as the chunk kernels of every instruction set read it.
  struct Program {
    FragmentState state;
    std::array<Stage, kMaxTextureUnits> stages{};
    int stage_count = 0;
    PipelineKernel kernel = PipelineKernel::Generic;
    BlendKernel blend_kernel = BlendKernel::Generic;
    bool color_mask_all = true;
    std::uint32_t replace_texture_bits = 0xFFFFFFFFu;  // Replace: the bits (r in the low byte) taken from the texel
  };
  // One chunk of at most kPipelineChunk fragments from `begin`; `generic` forces the generic
  // kernels (run_generic()).
  using ChunkFn = void (*)(const Program& prog, const FragmentSpan& span, std::size_t begin, std::size_t n, bool generic);

 private:
  Program prog_;
  Isa isa_ = Isa::Sse2;
  ChunkFn run_chunk_ = nullptr;
};

}  // namespace ffr
