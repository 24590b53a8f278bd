// Number-format emulation of fdphong::reference.
#include <fdphong/reference/arithmetic.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ref = fdphong::reference;
using ref::Arithmetic;

TEST(Arithmetic, NamesRoundTrip) {
  for (Arithmetic a : ref::kAllArithmetics) EXPECT_EQ(ref::parseArithmetic(ref::arithmeticName(a)), a);
  EXPECT_FALSE(ref::parseArithmetic("float64").has_value());
}

TEST(Arithmetic, Float16RoundsToNearestEven) {
  const double q = std::ldexp(1.0, -10);  // ulp of binary16 at 1
  EXPECT_EQ(ref::roundToFloat16(1.0 + q / 2), 1.0);  // tie to even (down)
  EXPECT_EQ(ref::roundToFloat16(1.0 + 3 * q / 2), 1.0 + 2 * q);  // tie to even (up)
  EXPECT_EQ(ref::roundToFloat16(1.0 + 0.6 * q), 1.0 + q);
  EXPECT_EQ(ref::roundToFloat16(2047.5), 2048.0);  // carry into the next binade
  EXPECT_EQ(ref::roundToFloat16(2049.0), 2048.0);  // ulp 2 above 2048, tie to even
  EXPECT_EQ(ref::roundToFloat16(-1000.3), -1000.5);
  EXPECT_EQ(ref::roundToFloat16(65519.0), 65504.0);
  EXPECT_TRUE(std::isinf(ref::roundToFloat16(65520.0)));
  // Subnormals: quantum 2^-24.
  EXPECT_EQ(ref::roundToFloat16(std::ldexp(1.0, -25)), 0.0);  // tie to even: 0
  EXPECT_EQ(ref::roundToFloat16(std::ldexp(3.0, -25)), std::ldexp(1.0, -23));  // 1.5 quanta -> 2
  EXPECT_EQ(ref::roundToFloat16(std::ldexp(5.0, -26)), std::ldexp(1.0, -24));  // 1.25 -> 1
  EXPECT_EQ(ref::formatMaxMagnitude(Arithmetic::Float16), 65504.0);
  EXPECT_EQ(ref::formatQuantumAt(Arithmetic::Float16, 3000.0), 2.0);
}

TEST(Arithmetic, Float32MatchesHardwareFloat) {
  const ref::FormatArithmetic f{Arithmetic::Float32};
  const float a = 1.1f, b = 3.3e-5f, c = 7.77f;
  EXPECT_EQ(f.add(a, b), double(a + b));
  EXPECT_EQ(f.sub(c, a), double(c - a));
  EXPECT_EQ(f.mul(a, c), double(a * c));
  EXPECT_EQ(f.div(c, a), double(c / a));
  EXPECT_EQ(f.round(0.1), double(0.1f));
}

TEST(Arithmetic, FixedPointRoundsAndSaturates) {
  const ref::FormatArithmetic q8{Arithmetic::Fixed24_8};
  const double u = 1.0 / 256;
  EXPECT_EQ(q8.round(0.5 * u), 0.0);  // tie to even
  EXPECT_EQ(q8.round(1.5 * u), 2 * u);  // tie to even
  EXPECT_EQ(q8.mul(u, 0.5), 0.0);  // 0.5 quantum: tie to even
  EXPECT_EQ(q8.mul(3 * u, 0.5), 2 * u);  // 1.5 quanta -> 2
  EXPECT_EQ(q8.mul(-3 * u, 0.5), -2 * u);
  EXPECT_EQ(q8.div(1.0, 3.0), 85 * u);  // 85.33 quanta
  EXPECT_EQ(q8.div(2.0, 3.0), 171 * u);  // 170.67 quanta
  EXPECT_EQ(q8.add(8388000.0, 8388000.0), ref::formatMaxMagnitude(Arithmetic::Fixed24_8));  // saturates
  const ref::FormatArithmetic q16{Arithmetic::Fixed16_16};
  EXPECT_EQ(q16.round(1.0 / 3), std::ldexp(21845.0, -16));
  EXPECT_EQ(q16.mul(100.25, 3.5), 350.875);  // exact products stay exact
  EXPECT_EQ(q16.round(40000.0), ref::formatMaxMagnitude(Arithmetic::Fixed16_16));
  EXPECT_EQ(q16.round(-40000.0), -32768.0);
  EXPECT_EQ(q16.div(1.0, 0.0), ref::formatMaxMagnitude(Arithmetic::Fixed16_16));
}

TEST(Arithmetic, EveryFormatValueIsExactInDouble) {
  // Rounding twice changes nothing, and results are on the format's quantum grid.
  for (Arithmetic a : ref::kAllArithmetics) {
    for (double v : {0.3, -12.7, 1234.5678, 3.0e4, 1e-3}) {
      const double r = ref::roundToFormat(a, v);
      EXPECT_EQ(ref::roundToFormat(a, r), r) << ref::arithmeticName(a);
      const double quantum = ref::formatQuantumAt(a, r);
      EXPECT_EQ(std::fmod(r, quantum), 0.0) << ref::arithmeticName(a) << " " << v;
      EXPECT_LE(std::fabs(r - v), quantum / 2) << ref::arithmeticName(a) << " " << v;
    }
  }
}
