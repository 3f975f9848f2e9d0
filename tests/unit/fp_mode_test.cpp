// The programs' floating-point mode (core/fp_mode.hpp): after flush_subnormals_to_zero() a
// product that would be subnormal is 0 (flush-to-zero) and a subnormal operand reads as 0
// (denormals-are-zero), while normal arithmetic is untouched. The test restores the IEEE mode
// it found, so that the other unit tests keep IEEE arithmetic. (volatile keeps the compiler
// from folding the products at compile time, where the mode does not apply.)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/fp_mode.hpp"

#if defined(__SSE2__)
TEST(FpMode, SubnormalResultsAndOperandsAreZero) {
  const unsigned saved = _mm_getcsr();
  volatile double tiny = 1e-300, small = 1e-10, subnormal = 1e-310, two = 2.0, c = 3e-3;
  // IEEE first: both are subnormal, not zero (so the checks below are not vacuous)
  EXPECT_NE(tiny * small, 0.0);
  EXPECT_EQ(std::fpclassify(subnormal * two), FP_SUBNORMAL);
  turbid::flush_subnormals_to_zero();
  EXPECT_EQ(tiny * small, 0.0);                            // flush-to-zero
  EXPECT_EQ(subnormal * two, 0.0);                          // denormals-are-zero
  EXPECT_EQ(subnormal + std::numeric_limits<double>::min(), std::numeric_limits<double>::min());
  EXPECT_EQ(c * two, 6e-3);                                 // normal values as before
  EXPECT_EQ(std::numeric_limits<double>::min() * two, 2 * std::numeric_limits<double>::min());
  _mm_setcsr(saved);
  EXPECT_NE(tiny * small, 0.0);  // restored
}
#endif
