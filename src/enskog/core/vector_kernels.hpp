// Which build of some hot per-particle kernels runs: the build's own instruction set
// (ENSKOG_ARCH), or AVX-512 (x86-64-v4) on 256-bit or 512-bit vectors, chosen once per
// process from the CPU. A kernel built so has one body, inlined into a wrapper of each
// kind (ENSKOG_AVX512_256_KERNEL and ENSKOG_AVX512_KERNEL mark the AVX-512 ones), and a
// dispatcher that switches on vector_kernels(). The builds give the same bits where the
// baseline has FMA and 256-bit vectors (x86-64-v3), their sums exact or taken over the
// same lanes in the same order, so the choice changes speed only; a baseline without
// them (x86-64-v2) has no AVX-512 builds, since its roundings differ.
#pragma once

#include <string>

namespace enskog {

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__AVX2__) && defined(__FMA__)
#define ENSKOG_AVX512_KERNELS 1
#define ENSKOG_AVX512_KERNEL [[gnu::target("arch=x86-64-v4,prefer-vector-width=512")]]
#define ENSKOG_AVX512_256_KERNEL [[gnu::target("arch=x86-64-v4,prefer-vector-width=256")]]
#else
#define ENSKOG_AVX512_KERNELS 0
#endif

// avx512_256: AVX-512's instructions and 32 registers on 256-bit vectors, which no CPU
// runs at a lower clock than AVX2 (GCC's own default width for AVX-512 CPUs).
enum class VectorKernels { baseline, avx512_256, avx512 };

// What the environment variable ENSKOG_SIMD asks for: "auto" (or unset), "baseline",
// "avx512_256" or "avx512". auto takes avx512 on AMD CPUs of family 1Ah (Zen 5) and
// later, where it was measured the fastest (the figures: docs/building.md), avx512_256 on
// other CPUs with AVX-512: Zen 4 runs 512-bit vectors in two halves, and Intel's server
// CPUs can lower the core's clock after 512-bit arithmetic. Throws Error for another
// value, or for an AVX-512 choice on a CPU or build without it.
VectorKernels vector_kernels_from(const std::string& setting);

// The kernels this process runs: ENSKOG_SIMD's choice, read at the first call.
VectorKernels vector_kernels();

// Overrides the choice for the rest of the process (tests compare the builds); throws
// Error for an AVX-512 choice where it cannot run.
void set_vector_kernels(VectorKernels kernels);

// Whether this CPU and build can run the AVX-512 kernels.
bool avx512_kernels_available();

const char* name(VectorKernels kernels);

}  // namespace enskog
