// combiners/isa.cpp — CPU feature checks for combiners/isa.h.
#include "combiners/isa.h"

#include <cstdlib>
#include <cstring>

namespace ffr {
namespace {

Isa detect() {
  if (const char* env = std::getenv("FFRASTER_ISA")) {
    for (Isa isa : kIsas)
      if (std::strcmp(env, name(isa)) == 0 && isa_supported(isa)) return isa;
  }
  if (isa_supported(Isa::Avx512)) return Isa::Avx512;
  if (isa_supported(Isa::Avx2)) return Isa::Avx2;
  return Isa::Sse2;
}

}  // namespace

bool isa_supported(Isa isa) {
  switch (isa) {
    case Isa::Auto:
    case Isa::Sse2: return true;  // x86-64 baseline
    case Isa::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2");
    case Isa::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("bmi2");
  }
  return false;
}

const char* name(Isa isa) {
  switch (isa) {
    case Isa::Auto: return "auto";
    case Isa::Sse2: return "sse2";
    case Isa::Avx2: return "avx2";
    case Isa::Avx512: return "avx512";
  }
  return "?";
}

Isa auto_isa() {
  static const Isa isa = detect();
  return isa;
}

}  // namespace ffr
