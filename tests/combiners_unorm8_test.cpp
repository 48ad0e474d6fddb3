// tests/combiners_unorm8_test.cpp — the 8-bit primitives of combiners/unorm8.h against exact
// rounding, on every input they can receive from the pipeline (docs/datapath.md §2).
// Bit-exact equality, zero tolerance (stricter than llvmpipe's lp_test_* eps). The expected
// values are computed here independently: quotient and remainder with an explicit tie rule,
// and the rational reference's to_unorm8().
#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <string>

#include "combiners/reference.h"
#include "combiners/unorm8.h"

namespace {

using ffr::Chan;

// Counts mismatching cases and keeps the first few for the failure message.
class Mismatches {
 public:
  static constexpr long kShown = 5;
  void add(const std::string& what) {
    if (count_++ < kShown) text_ += "  " + what + "\n";
  }
  bool full() const { return count_ >= kShown; }
  long count() const { return count_; }
  const std::string& text() const { return text_; }

 private:
  long count_ = 0;
  std::string text_;
};

#define EXPECT_NO_MISMATCH(mm, checked) \
  EXPECT_EQ((mm).count(), 0) << (mm).count() << " mismatches (stopped after " << Mismatches::kShown << ") in " << (checked) << " cases:\n" << (mm).text()

// round(n / d) for n >= 0, d > 0, ties to even: the rule of docs/datapath.md §2 written
// out with quotient and remainder. `ties` counts the exact halves it met.
long round_half_even(long n, long d, long* ties = nullptr) {
  const long q = n / d, r = n % d;
  if (2 * r > d) return q + 1;
  if (2 * r == d) {
    if (ties) ++*ties;
    return q + (q & 1);
  }
  return q;
}

// clamp(n / d, 0, 255) rounded to nearest, ties to even; any sign of n.
long exact8(long n, long d, long* ties = nullptr) {
  if (n <= 0) return 0;
  if (n >= 255 * d) return 255;
  return round_half_even(n, d, ties);
}

ffr::ref::Q unorm(int k) { return ffr::ref::unorm(k); }

// The largest numerator in the pipeline: DOT3 at scale 4, 4 · 3 · 255².
constexpr long kMaxNumerator = 4L * 3 * 65025;

TEST(CombinersUnorm8, Div255RoundIsRoundHalfEvenOnWholeRange) {
  Mismatches mm;
  long ties = 0, checked = 0;
  for (long n = 0; n <= kMaxNumerator && !mm.full(); ++n, ++checked) {
    const long want = round_half_even(n, 255, &ties);
    const long got = ffr::div255_round(static_cast<Chan>(n));
    if (got != want) mm.add("div255_round(" + std::to_string(n) + ") = " + std::to_string(got) + ", want " + std::to_string(want));
  }
  EXPECT_NO_MISMATCH(mm, checked);
  EXPECT_EQ(checked, kMaxNumerator + 1);
  EXPECT_EQ(ties, 0) << "n/255 is never a half-integer (unorm8.h lemma)";
}

TEST(CombinersUnorm8, Div255RoundSatClampsBothSides) {
  Mismatches mm;
  long checked = 0;
  for (long n = -kMaxNumerator; n <= kMaxNumerator && !mm.full(); ++n, ++checked) {
    const long want = exact8(n, 255);
    const long got = ffr::div255_round_sat(static_cast<Chan>(n));
    if (got != want) mm.add("div255_round_sat(" + std::to_string(n) + ") = " + std::to_string(got) + ", want " + std::to_string(want));
  }
  EXPECT_NO_MISMATCH(mm, checked);
}

TEST(CombinersUnorm8, Sat8AndInv8) {
  for (Chan x = -2000; x <= 2000; ++x) ASSERT_EQ(ffr::sat8(x), x < 0 ? 0 : x > 255 ? 255 : x) << x;
  for (Chan x = 0; x < 256; ++x) {
    ASSERT_EQ(ffr::inv8(x), 255 - x);
    ASSERT_EQ(ffr::ref::to_unorm8(ffr::ref::q(1) - unorm(x)), ffr::inv8(x));  // 1 - x/255 exactly
  }
}

TEST(CombinersUnorm8, Mul8AllPairs) {
  Mismatches mm;
  long ties = 0;
  for (int a = 0; a < 256; ++a) {
    for (int b = 0; b < 256; ++b) {
      const long want = round_half_even(long{a} * b, 255, &ties);
      const long want_ref = ffr::ref::to_unorm8(unorm(a) * unorm(b));
      const long got = ffr::mul8(a, b);
      if (got != want || got != want_ref)
        mm.add("mul8(" + std::to_string(a) + "," + std::to_string(b) + ") = " + std::to_string(got) + ", want " + std::to_string(want) +
               " (reference " + std::to_string(want_ref) + ")");
    }
  }
  EXPECT_NO_MISMATCH(mm, 65536);
  EXPECT_EQ(ties, 0);
}

// The Blinn shift form quoted in style.md, (t + 128 + ((t + 128) >> 8)) >> 8 with t = a·b, is
// the same function on 8-bit products; keep the claim honest.
TEST(CombinersUnorm8, Mul8EqualsShiftFormOnAllPairs) {
  for (Chan a = 0; a < 256; ++a)
    for (Chan b = 0; b < 256; ++b) {
      const Chan t = a * b + 128;
      ASSERT_EQ(ffr::mul8(a, b), (t + (t >> 8)) >> 8) << a << "," << b;
    }
}

// ADD_SIGNED: k·(a + b − 127.5) = k·(2(a + b) − 255)/2, clamped, nearest, ties to even.
TEST(CombinersUnorm8, AddSignedAllPairsAllScales) {
  Mismatches mm;
  long checked = 0, ties_x1 = 0;
  for (Chan k : {1, 2, 4}) {
    long ties = 0;
    for (Chan a = 0; a < 256; ++a) {
      for (Chan b = 0; b < 256; ++b, ++checked) {
        const long want = exact8(long{k} * (2 * (a + b) - 255), 2, &ties);
        const ffr::ref::Q value = ffr::ref::q(k) * (unorm(a) + unorm(b) - ffr::ref::q(1, 2));
        const long want_ref = ffr::ref::to_unorm8(value);
        const long got = ffr::add_signed(a, b, k);
        if (got != want || got != want_ref)
          mm.add("add_signed(" + std::to_string(a) + "," + std::to_string(b) + ", x" + std::to_string(k) + ") = " + std::to_string(got) +
                 ", want " + std::to_string(want) + " (reference " + std::to_string(want_ref) + ")");
      }
    }
    if (k == 1) ties_x1 = ties;
    else EXPECT_EQ(ties, 0) << "ADD_SIGNED x" << k << " is tie-free";
  }
  EXPECT_NO_MISMATCH(mm, checked);
  // At scale 1 every unclamped case is a tie: a + b in [128, 382] gives a value in [0.5, 254.5].
  long unclamped = 0;
  for (int sum = 128; sum <= 382; ++sum) unclamped += sum <= 255 ? sum + 1 : 511 - sum;  // pairs with a + b = sum
  EXPECT_EQ(ties_x1, unclamped);
}

TEST(CombinersUnorm8, Dot3TermAllPairs) {
  for (Chan a = 0; a < 256; ++a) {
    for (Chan b = 0; b < 256; ++b) {
      const Chan t = ffr::dot3_term(a, b);
      ASSERT_EQ(t, (2 * a - 255) * (2 * b - 255)) << a << "," << b;
      ASSERT_NE(t % 2, 0) << "each DOT3 term is odd";
      // 4(a/255 − ½)(b/255 − ½) = t/255² exactly.
      const ffr::ref::Q half = ffr::ref::q(1, 2);
      ASSERT_TRUE(ffr::ref::q(4) * (unorm(a) - half) * (unorm(b) - half) == ffr::ref::q(t, 65025)) << a << "," << b;
    }
  }
}

// dot3_finish on every sum of three terms (all odd S in [−3·255², 3·255²]) and every scale,
// against exact rounding of k·S/255 and against the reference's to_unorm8(k·S/255²).
TEST(CombinersUnorm8, Dot3FinishEveryOddSumEveryScale) {
  Mismatches mm;
  long checked = 0, ties = 0;
  for (Chan k : {1, 2, 4}) {
    for (long s = -3 * 65025; s <= 3 * 65025 && !mm.full(); s += 2, ++checked) {
      const long want = exact8(k * s, 255, &ties);
      const long want_ref = ffr::ref::to_unorm8(ffr::ref::q(k * s, 65025));
      const long got = ffr::dot3_finish(static_cast<Chan>(s), k);
      if (got != want || got != want_ref)
        mm.add("dot3_finish(" + std::to_string(s) + ", x" + std::to_string(k) + ") = " + std::to_string(got) + ", want " +
               std::to_string(want) + " (reference " + std::to_string(want_ref) + ")");
    }
  }
  EXPECT_NO_MISMATCH(mm, checked);
  EXPECT_EQ(checked, 3L * (3 * 65025 + 1));
  EXPECT_EQ(ties, 0);
}

}  // namespace
