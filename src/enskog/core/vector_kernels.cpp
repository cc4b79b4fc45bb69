#include "enskog/core/vector_kernels.hpp"

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdlib>

#include "enskog/core/error.hpp"

#if ENSKOG_AVX512_KERNELS
#include <cpuid.h>
#endif

namespace enskog {

namespace {

// x86-64-v4's AVX-512 subsets, which ENSKOG_AVX512_KERNEL compiles for.
bool cpu_has_avx512() {
#if ENSKOG_AVX512_KERNELS
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512cd");
#else
  return false;
#endif
}

// AMD family 1Ah (Zen 5) or later: CPUID leaf 1's base family 0Fh plus its extended family.
bool cpu_is_amd_zen5_or_later() {
#if ENSKOG_AVX512_KERNELS
  __builtin_cpu_init();
  if (!__builtin_cpu_is("amd")) return false;
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (__get_cpuid(1, &eax, &ebx, &ecx, &edx) == 0) return false;
  const unsigned base = (eax >> 8U) & 0xFU;
  const unsigned extended = (eax >> 20U) & 0xFFU;
  return base == 0xFU && base + extended >= 0x1AU;
#else
  return false;
#endif
}

constexpr int unset = -1;
std::atomic<int> chosen{unset};

// ENSKOG_SIMD's values for each choice, in the enum's order.
constexpr std::array<const char*, 3> kernel_names = {"baseline", "avx512_256", "avx512"};

void require_avx512(const std::string& setting) {
  if (!avx512_kernels_available())
    throw Error("ENSKOG_SIMD", "\"" + setting + "\"", "this CPU or build has no AVX-512 kernels: use auto or baseline");
}

}  // namespace

bool avx512_kernels_available() {
  static const bool available = cpu_has_avx512();
  return available;
}

const char* name(VectorKernels kernels) { return kernel_names.at(static_cast<std::size_t>(kernels)); }

VectorKernels vector_kernels_from(const std::string& setting) {
  if (setting.empty() || setting == "auto") {
    if (!avx512_kernels_available()) return VectorKernels::baseline;
    return cpu_is_amd_zen5_or_later() ? VectorKernels::avx512 : VectorKernels::avx512_256;
  }
  for (std::size_t k = 0; k < kernel_names.size(); ++k) {
    if (setting != kernel_names[k]) continue;
    const auto kernels = static_cast<VectorKernels>(k);
    if (kernels != VectorKernels::baseline) require_avx512(setting);
    return kernels;
  }
  throw Error("ENSKOG_SIMD", "\"" + setting + "\"", "must be auto, baseline, avx512_256 or avx512");
}

VectorKernels vector_kernels() {
  int k = chosen.load(std::memory_order_relaxed);
  if (k == unset) {
    const char* setting = std::getenv("ENSKOG_SIMD");
    k = static_cast<int>(vector_kernels_from(setting != nullptr ? setting : ""));
    chosen.store(k, std::memory_order_relaxed);
  }
  return static_cast<VectorKernels>(k);
}

void set_vector_kernels(VectorKernels kernels) {
  if (kernels != VectorKernels::baseline) require_avx512(name(kernels));
  chosen.store(static_cast<int>(kernels), std::memory_order_relaxed);
}

}  // namespace enskog
