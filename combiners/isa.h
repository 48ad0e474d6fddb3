// combiners/isa.h — the instruction sets ffraster's kernels are compiled for (one translation
// unit per set, per-file flags, MOC style) and the run-time choice among them. Every set
// produces the same bytes; Auto picks the best this CPU supports, or the one the environment
// variable FFRASTER_ISA names (sse2, avx2, avx512) when the CPU supports it. Used by the
// combiners' pipeline kernels and raster's span kernels alike.
#pragma once

#include <cstdint>

namespace ffr {

enum class Isa : std::uint8_t { Auto, Sse2, Avx2, Avx512 };
inline constexpr Isa kIsas[] = {Isa::Sse2, Isa::Avx2, Isa::Avx512};

const char* name(Isa isa);
// Whether this CPU can run code compiled for `isa` (Auto and Sse2: always, the x86-64 baseline).
bool isa_supported(Isa isa);
// What Isa::Auto resolves to on this machine (decided once).
Isa auto_isa();
// `isa` with Auto resolved.
inline Isa resolve(Isa isa) { return isa == Isa::Auto ? auto_isa() : isa; }

}  // namespace ffr
