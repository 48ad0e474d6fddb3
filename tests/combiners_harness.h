// tests/combiners_harness.h — what the combiners_* tests share: a mismatch counter that keeps
// the first few cases for the failure message, a parallel loop, owned span inputs, the
// three-way check (FragmentPipeline::run, run_generic, ref::run), the channel permutations that
// make every channel see every input pair, and the exact integer rounding with its tie rule.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "combiners/pipeline.h"
#include "combiners/reference.h"

namespace ffr::harness {


// Counts mismatching cases (from any thread) and keeps the first few for the failure message.
class Mismatches {
 public:
  static constexpr long kShown = 5;
  void add(const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (count_++ < kShown) text_ += "  " + what + "\n";
  }
  bool full() const { return count_.load() >= kShown; }
  long count() const { return count_.load(); }
  std::string text() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return text_;
  }

 private:
  mutable std::mutex mutex_;
  std::atomic<long> count_{0};
  std::string text_;
};

#define EXPECT_NO_MISMATCH(mm, checked)                                                                                        \
  EXPECT_EQ((mm).count(), 0) << (mm).count() << " mismatches (stops after " << Mismatches::kShown << ") in " << (checked) \
                             << " cases:\n"                                                                                    \
                             << (mm).text()

// fn(i) for every i in [0, n), spread over the machine's threads.
template <class F>
void parallel_for(std::size_t n, F fn) {
  const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (std::size_t i; (i = next++) < n;) fn(i);
    });
  for (auto& t : pool) t.join();
}

// The inputs of one span, owned.
struct Inputs {
  explicit Inputs(std::size_t n) : primary(n), secondary(n), dst(n), fog(n, 255), live(n, 1) {
    for (auto& t : texel) t.resize(n);
  }
  std::size_t size() const { return primary.size(); }
  FragmentSpan span(Rgba8* color, std::uint8_t* passed) const {
    FragmentSpan s;
    s.count = size();
    s.primary = primary.data();
    s.secondary = secondary.data();
    s.fog = fog.data();
    for (int u = 0; u < kMaxTextureUnits; ++u) s.texel[u] = texel[u].data();
    s.live = live.data();
    s.color = color;
    s.passed = passed;
    return s;
  }
  std::string describe(const FragmentState& st, std::size_t i) const {
    std::string d = "primary=" + to_string(primary[i]);
    for (int u = 0; u < kMaxTextureUnits; ++u)
      if (st.units[u].enabled) d += " tex" + std::to_string(u) + "=" + to_string(texel[u][i]);
    if (st.color_sum) d += " secondary=" + to_string(secondary[i]);
    if (st.fog) d += " fog=" + std::to_string(fog[i]);
    return d + " dst=" + to_string(dst[i]) + (live[i] ? "" : " (not live)");
  }
  std::vector<Rgba8> primary, secondary, dst;
  std::vector<std::uint8_t> fog, live;
  std::array<std::vector<Rgba8>, kMaxTextureUnits> texel;
};

// ref::run, then FragmentPipeline::run and run_generic on the same span with the kernels of
// every instruction set this CPU supports (combiners/isa.h): every fragment's pixel and passed
// flag must agree exactly. Returns the number of fragments checked.
inline long check_against_reference(const FragmentState& st, const Inputs& in, Mismatches& mm) {
  FragmentPipeline p = FragmentPipeline::compile(st);
  const std::size_t n = in.size();
  std::vector<Rgba8> ref = in.dst;
  std::vector<std::uint8_t> ref_pass(n);
  ref::run(st, in.span(ref.data(), ref_pass.data()));
  thread_local std::vector<Rgba8> fast, generic;
  thread_local std::vector<std::uint8_t> fast_pass, generic_pass;
  for (Isa isa : kIsas) {
    if (!p.select_isa(isa)) continue;
    fast = in.dst, generic = in.dst;
    fast_pass.assign(n, 0), generic_pass.assign(n, 0);
    p.run(in.span(fast.data(), fast_pass.data()));
    p.run_generic(in.span(generic.data(), generic_pass.data()));
    for (std::size_t i = 0; i < n; ++i) {
      if (fast[i] == ref[i] && generic[i] == ref[i] && fast_pass[i] == ref_pass[i] && generic_pass[i] == ref_pass[i]) continue;
      mm.add(to_string(st) + "(kernel " + name(p.kernel()) + "/" + name(p.blend_kernel()) + ", " + name(isa) + ") " + in.describe(st, i) +
             ": reference " + to_string(ref[i]) + " passed " + std::to_string(ref_pass[i]) + ", run " + to_string(fast[i]) + " passed " +
             std::to_string(fast_pass[i]) + ", run_generic " + to_string(generic[i]) + " passed " + std::to_string(generic_pass[i]));
      if (mm.full()) return static_cast<long>(n);
    }
  }
  return static_cast<long>(n);
}

// Four bijections of 0..255: spread(x) puts a different one of them in each channel, so a
// channel of spread(a) paired with a channel of spread(b) runs over all (a, b) pairs as a and b do.
constexpr std::uint8_t perm(int channel, int x) {
  switch (channel) {
    case 0: return static_cast<std::uint8_t>(x);
    case 1: return static_cast<std::uint8_t>(255 - x);
    case 2: return static_cast<std::uint8_t>(x ^ 0x5a);
    default: return static_cast<std::uint8_t>((x * 7 + 3) & 255);
  }
}
constexpr Rgba8 spread(int x) { return {perm(0, x), perm(1, x), perm(2, x), perm(3, x)}; }
constexpr std::uint8_t chan(Rgba8 v, int c) { return c == 0 ? v.r : c == 1 ? v.g : c == 2 ? v.b : v.a; }

// clamp(n / 255, 0, 255) rounded to nearest, ties to even, with quotient and remainder.
inline long exact8(long n) {
  if (n <= 0) return 0;
  if (n >= 255 * 255) return 255;
  const long q = n / 255, r = n % 255;
  return 2 * r > 255 || (2 * r == 255 && (q & 1)) ? q + 1 : q;
}

}  // namespace ffr::harness
