#pragma once
// Subnormal doubles (|x| < 2.2e-308) as zero, in this thread's SSE/AVX arithmetic: flush-to-zero
// (a result that would be subnormal is 0) and denormals-are-zero (a subnormal operand reads as
// 0). Clear water ahead of and above a current holds concentrations that decay through the
// subnormal range (0.16 % of the doubles in a rank's checkpoint of the 12 um paper channel at
// 21 s on 1200 x 75 x 30), and
// on x86 each vector operation that meets one takes a slow path: a kernel of the sweep's kind ran
// 3.6-3.9x slower on subnormal data on this project's machine (bench/RESULTS.md). A quantity
// below 2.2e-308 has no physical meaning here, so the programs (turbid and the benchmarks) set
// this mode at start; the unit tests keep IEEE arithmetic. No-op on other architectures.
#if defined(__SSE2__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

namespace turbid {

inline void flush_subnormals_to_zero() {
#if defined(__SSE2__)
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
#endif
}

}  // namespace turbid
