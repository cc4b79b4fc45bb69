// Which build of some hot per-particle kernels runs: the build's own instruction set
// (ENSKOG_ARCH) or AVX-512 (x86-64-v4), chosen once per process from the CPU. A kernel
// built both ways has one body, inlined into a wrapper of each kind (ENSKOG_AVX512_KERNEL
// marks the AVX-512 one), and a dispatcher that asks use_avx512_kernels(). The two
// builds give the same bits where the baseline has FMA and 256-bit vectors (x86-64-v3),
// their sums exact or taken over the same eight lanes, so the choice changes speed only;
// a baseline without them (x86-64-v2) has no AVX-512 build, since its roundings differ.
#pragma once

#include <string>

namespace enskog {

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__AVX2__) && defined(__FMA__)
#define ENSKOG_AVX512_KERNELS 1
#define ENSKOG_AVX512_KERNEL [[gnu::target("arch=x86-64-v4,prefer-vector-width=512")]]
#else
#define ENSKOG_AVX512_KERNELS 0
#endif

enum class VectorKernels { baseline, avx512 };

// What the environment variable ENSKOG_SIMD asks for: "auto" (or unset), "baseline" or
// "avx512". auto takes AVX-512 on AMD CPUs of family 1Ah (Zen 5) and later, where it was
// measured (random acceleration 10-15 % faster), the baseline elsewhere: Zen 4 runs
// 512-bit vectors in two halves, and on Intel's server CPUs 512-bit arithmetic can lower
// the core's clock for all that runs after it; neither is measured yet, and
// ENSKOG_SIMD=avx512 runs it there side by side. Throws Error for another value, or for
// avx512 on a CPU or build without it.
VectorKernels vector_kernels_from(const std::string& setting);

// The kernels this process runs: ENSKOG_SIMD's choice, read at the first call.
VectorKernels vector_kernels();
inline bool use_avx512_kernels() { return vector_kernels() == VectorKernels::avx512; }

// Overrides the choice for the rest of the process (tests compare the two builds); throws
// Error for avx512 where it cannot run.
void set_vector_kernels(VectorKernels kernels);

// Whether this CPU and build can run the AVX-512 kernels.
bool avx512_kernels_available();

const char* name(VectorKernels kernels);

}  // namespace enskog
