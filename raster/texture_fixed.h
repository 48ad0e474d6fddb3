// raster/texture_fixed.h — the fixed-point formats of texture sampling (GL 1.5 §3.8.8-§3.8.9)
// and the integer primitives the fast sampler is built from. In: doubles that are exact images
// of float inputs; out: integers in 1/256 units. The formats are declared in raster/README.md
// ("Texture sampling"); raster/texture_ref.cpp computes the same quantities independently
// (std::log2, std::nearbyint, double arithmetic) and the tests require equality.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace ffr::tex {

// Texel coordinates, bilinear weights, λ and its fraction all carry 8 fractional bits:
// u_fx = round(256·u), λ_fx = round(256·λ) (llvmpipe's weight precision).
inline constexpr int kFracBits = 8;
inline constexpr int kOne = 1 << kFracBits;
inline constexpr int kHalf = kOne / 2;
// λ of a zero (or infinite) scale factor ρ: below (above) every λ the clamps can produce.
inline constexpr std::int32_t kLambdaInf = 1 << 26;
// MIN_LOD, MAX_LOD are clamped to ±65536 before quantisation (±2^24 in 1/256 units), so λ
// arithmetic stays far inside int32 (|λ_fx| <= 2^26 + 2^24 + 16·256).
inline constexpr double kLodParamLimit = 65536.0;

// The integer nearest to x, ties to even, for |x| < 2^51. Adding 1.5·2^52 puts x in
// [2^52, 2^53), where the spacing of doubles is 1, so the addition itself rounds to an integer
// in the default rounding mode (nearest, ties to even) and the subtraction is exact.
// The whole library assumes the default floating-point environment.
inline std::int64_t round_even(double x) {
  constexpr double kMagic = 6755399441055744.0;  // 1.5 · 2^52
  const double r = (x + kMagic) - kMagic;
  return static_cast<std::int64_t>(r);
}

// ⌊x⌋ for |x| < 2^62.
inline std::int64_t floor_i64(double x) {
  const auto t = static_cast<std::int64_t>(x);  // truncates toward zero
  return static_cast<double>(t) > x ? t - 1 : t;
}

// n / 2^k rounded to nearest, ties to even, for n >= 0 and n + 2^(k-1) < 2^32:
//   n = q·2^k + r;  q + 1 when r > 2^(k-1), or r = 2^(k-1) and q odd.
// The +(q & 1) turns "half up" into "half to even": the sum reaches the next multiple of 2^k
// exactly when r + 2^(k-1) - 1 + (q & 1) >= 2^k.
constexpr std::uint32_t rne_shift(std::uint32_t n, int k) {
  return (n + (std::uint32_t{1} << (k - 1)) - 1 + ((n >> k) & 1)) >> k;
}

// The same for 64-bit numerators (n + 2^(k-1) < 2^64): a 3D level blend is in 1/2^32.
constexpr std::uint64_t rne_shift64(std::uint64_t n, int k) {
  return (n + (std::uint64_t{1} << (k - 1)) - 1 + ((n >> k) & 1)) >> k;
}

// Thresholds for round(128·log2 m), m in [1, 2): kLog2Thresholds[j] is the smallest double
// above 2^((2j+1)/256) (an irrational number, so no double equals it and no tie exists).
// For a double m, m >= kLog2Thresholds[j] <=> m > 2^((2j+1)/256) <=> 128·log2 m > j + 1/2.
// Generated with mpmath at 200 bits and checked with nextafter on both sides.
inline constexpr std::array<double, 128> kLog2Thresholds = {
    0x1.00b1afa5abcbfp+0, 0x1.02168143b0281p+0, 0x1.037d42e11bbcdp+0, 0x1.04e5f72f654b2p+0,
    0x1.0650a0e3c1f89p+0, 0x1.07bd42b72a837p+0, 0x1.092bdf66607e0p+0, 0x1.0a9c79b1f391ap+0,
    0x1.0c0f145e46c86p+0, 0x1.0d83b23395decp+0, 0x1.0efa55fdfa9c5p+0, 0x1.1073028d7233fp+0,
    0x1.11edbab5e2ab6p+0, 0x1.136a814f204abp+0, 0x1.14e95934f312ep+0, 0x1.166a45471c3c3p+0,
    0x1.17ed48695bbc1p+0, 0x1.1972658375d30p+0, 0x1.1af99f8138a1dp+0, 0x1.1c82f95281c6cp+0,
    0x1.1e0e75eb44027p+0, 0x1.1f9c18438ce4dp+0, 0x1.212be3578a81ap+0, 0x1.22bdda27912d2p+0,
    0x1.2451ffb82140bp+0, 0x1.25e85711ece76p+0, 0x1.2780e341ddf2ap+0, 0x1.291ba7591bb70p+0,
    0x1.2ab8a66d10f13p+0, 0x1.2c57e39771b2fp+0, 0x1.2df961f64158ap+0, 0x1.2f9d24abd886bp+0,
    0x1.31432edeeb2fep+0, 0x1.32eb83ba8ea32p+0, 0x1.3496266e3fa2dp+0, 0x1.36431a2de883bp+0,
    0x1.37f26231e754ap+0, 0x1.39a401b7140efp+0, 0x1.3b57fbfec6cf5p+0, 0x1.3d0e544ede174p+0,
    0x1.3ec70df1c5175p+0, 0x1.40822c367a025p+0, 0x1.423fb2709468ap+0, 0x1.43ffa3f84b9d5p+0,
    0x1.45c2042a7d232p+0, 0x1.4786d668b3237p+0, 0x1.494e1e192aed2p+0, 0x1.4b17dea6db7d7p+0,
    0x1.4ce41b817c115p+0, 0x1.4eb2d81d8abffp+0, 0x1.508417f4531efp+0, 0x1.5257de83f4eefp+0,
    0x1.542e2f4f6ad28p+0, 0x1.56070dde910d2p+0, 0x1.57e27dbe2c4cfp+0, 0x1.59c0827ff07ccp+0,
    0x1.5ba11fba87a03p+0, 0x1.5d84590998b93p+0, 0x1.5f6a320dceb71p+0, 0x1.6152ae6cdf6f5p+0,
    0x1.633dd1d1929fep+0, 0x1.652b9febc8fb7p+0, 0x1.671c1c70833f6p+0, 0x1.690f4b19e9539p+0,
    0x1.6b052fa75173fp+0, 0x1.6cfdcddd47646p+0, 0x1.6ef9298593ae5p+0, 0x1.70f7466f42e88p+0,
    0x1.72f8286ead08ap+0, 0x1.74fbd35d7cbfep+0, 0x1.77024b1ab6e0ap+0, 0x1.790b938ac1cf7p+0,
    0x1.7b17b0976cfdbp+0, 0x1.7d26a62ff86f1p+0, 0x1.7f3878491c491p+0, 0x1.814d2add106dap+0,
    0x1.8364c1eb941f8p+0, 0x1.857f4179f5b21p+0, 0x1.879cad931a437p+0, 0x1.89bd0a4785810p+0,
    0x1.8be05bad61779p+0, 0x1.8e06a5e0866d9p+0, 0x1.902fed0282c8bp+0, 0x1.925c353aa2fe2p+0,
    0x1.948b82b5f98e5p+0, 0x1.96bdd9a7670b3p+0, 0x1.98f33e47a22a3p+0, 0x1.9b2bb4d53fe0dp+0,
    0x1.9d674194bb8d5p+0, 0x1.9fa5e8d07f29ep+0, 0x1.a1e7aed8eb8bcp+0, 0x1.a42c980460ad8p+0,
    0x1.a674a8af46053p+0, 0x1.a8bfe53c12e59p+0, 0x1.ab0e521356ebbp+0, 0x1.ad5ff3a3c2775p+0,
    0x1.afb4ce622f2ffp+0, 0x1.b20ce6c9a8953p+0, 0x1.b468415b749b1p+0, 0x1.b6c6e29f1c52bp+0,
    0x1.b928cf22749e4p+0, 0x1.bb8e0b79a6f1fp+0, 0x1.bdf69c3f3a207p+0, 0x1.c06286141b33dp+0,
    0x1.c2d1cd9fa652cp+0, 0x1.c544778fafb23p+0, 0x1.c7ba88988c933p+0, 0x1.ca3405751c4dbp+0,
    0x1.ccb0f2e6d1675p+0, 0x1.cf3155b5bab74p+0, 0x1.d1b532b08c969p+0, 0x1.d43c8eacaa1d7p+0,
    0x1.d6c76e862e6d4p+0, 0x1.d955d71ff6076p+0, 0x1.dbe7cd63a8315p+0, 0x1.de7d5641c0658p+0,
    0x1.e11676b197d17p+0, 0x1.e3b333b16ee12p+0, 0x1.e653924676d76p+0, 0x1.e8f7977cdb740p+0,
    0x1.eb9f4867cca6fp+0, 0x1.ee4aaa2188511p+0, 0x1.f0f9c1cb6412ap+0, 0x1.f3ac948dd7274p+0,
    0x1.f6632798844f9p+0, 0x1.f91d802243c89p+0, 0x1.fbdba3692d514p+0, 0x1.fe9d96b2a23dap+0,
};

// For the 128 buckets m in [1 + b/128, 1 + (b+1)/128): how many thresholds lie at or below
// the bucket's start. A bucket spans at most 128·log2(1 + 1/128) < 1.45 steps of 128·log2 m,
// so at most two thresholds lie inside it.
constexpr std::array<std::uint8_t, 128> make_log2_buckets() {
  std::array<std::uint8_t, 128> lut{};
  int j = 0;
  for (int b = 0; b < 128; ++b) {
    const double start = 1.0 + b / 128.0;
    while (j < 128 && kLog2Thresholds[static_cast<std::size_t>(j)] <= start) ++j;
    lut[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(j);
  }
  return lut;
}
inline constexpr std::array<std::uint8_t, 128> kLog2Buckets = make_log2_buckets();

// λ_fx = round(256·log2 ρ) = round(128·log2 ρ²) from ρ² >= 0, exactly (never a tie, see above):
// ρ² = m·2^e with m in [1, 2) gives 128·e + round(128·log2 m). ρ² = 0 gives -kLambdaInf,
// ρ² = +inf gives +kLambdaInf. NaN is not accepted (callers map NaN derivatives to 0).
inline std::int32_t lambda_fx_from_rho2(double rho2) {
  if (!(rho2 > 0.0)) return -kLambdaInf;
  if (rho2 == INFINITY) return kLambdaInf;
  int e = 0;
  double m = 0.0;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(rho2);
  const int biased = static_cast<int>(bits >> 52);  // the sign bit is 0
  if (biased == 0) {                                 // subnormal
    m = std::frexp(rho2, &e) * 2.0;
    e -= 1;
  } else {
    e = biased - 1023;
    m = std::bit_cast<double>((bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1023} << 52));
  }
  const auto bucket = static_cast<std::size_t>((std::bit_cast<std::uint64_t>(m) >> 45) & 127);
  int k = kLog2Buckets[bucket];
  while (k < 128 && m >= kLog2Thresholds[static_cast<std::size_t>(k)]) ++k;
  return 128 * e + k;
}

// A sampler's LOD parameter (bias, MIN_LOD, MAX_LOD) in 1/256 units: round(256·clamp(v)),
// ties to even; NaN counts as 0.
inline std::int32_t quantize_lod_param(float v, double limit) {
  double x = std::isnan(v) ? 0.0 : static_cast<double>(v);
  x = x < -limit ? -limit : (x > limit ? limit : x);
  return static_cast<std::int32_t>(round_even(x * kOne));
}

}  // namespace ffr::tex
