#pragma once
// One spelling for functions that must compile for both the host and the GPU. The physics is written
// once with this marker; the backends decide where it runs.
#if defined(__CUDACC__)
#define PSPH_HD __host__ __device__ __forceinline__
#define PSPH_HD_NOINLINE __host__ __device__
#define PSPH_HD_SWEEP __host__ __device__ __forceinline__
#else
#define PSPH_HD inline
#define PSPH_HD_NOINLINE
// A particle's neighbour sweep: on the host, everything it calls is inlined into it (GCC's flatten), as
// nvcc does on the GPU; left to its heuristics, GCC keeps the pair sums out of the loop, which made the
// 3D dam break's sweep 30 % slower.
#if defined(__GNUC__)
#define PSPH_HD_SWEEP inline __attribute__((flatten))
#else
#define PSPH_HD_SWEEP inline
#endif
#endif

// Fully unrolls a loop of compile-time length, so that small per-particle arrays indexed by its counter
// stay in registers on the GPU (device pass only: the host compilers unroll such loops on their own).
#if defined(__CUDA_ARCH__)
#define PSPH_UNROLL _Pragma("unroll")
#else
#define PSPH_UNROLL
#endif

#if defined(__CUDA_ARCH__)
#define PSPH_DEVICE_CODE 1
#else
#define PSPH_DEVICE_CODE 0
#endif

#include <cmath>
#include <cstdint>

namespace porosph {

template <class T>
PSPH_HD T min_of(T a, T b) {
  return a < b ? a : b;
}
template <class T>
PSPH_HD T max_of(T a, T b) {
  return a < b ? b : a;
}
template <class T>
PSPH_HD T square(T a) {
  return a * a;
}

// A load of data that no thread writes during the current kernel (a neighbour's state): through the
// read-only data cache on the GPU, a plain load on the host.
template <class T>
PSPH_HD T read_only(const T* p) {
#if PSPH_DEVICE_CODE
  return __ldg(p);
#else
  return *p;
#endif
}

// The bits that hold every value below count (at least 1, at most 32): what a sort by cell key sorts on.
PSPH_HD int bits_below(uint64_t count) {
  int bits = 1;
  while (bits < 32 && (uint64_t{1} << bits) < count) ++bits;
  return bits;
}

// The index of the lowest set bit of a non-zero word.
PSPH_HD int lowest_bit(uint32_t m) {
#if PSPH_DEVICE_CODE
  return __ffs(static_cast<int>(m)) - 1;
#else
  return __builtin_ctz(m);
#endif
}

// sqrt/pow that pick the float or double device intrinsic by argument type.
PSPH_HD float sqrt_of(float x) { return sqrtf(x); }
PSPH_HD double sqrt_of(double x) { return sqrt(x); }
PSPH_HD float pow_of(float x, float y) { return powf(x, y); }
PSPH_HD double pow_of(double x, double y) { return pow(x, y); }
PSPH_HD float cos_of(float x) { return cosf(x); }
PSPH_HD double cos_of(double x) { return cos(x); }
PSPH_HD float exp_of(float x) { return expf(x); }
PSPH_HD double exp_of(double x) { return exp(x); }
PSPH_HD float log_of(float x) { return logf(x); }
PSPH_HD double log_of(double x) { return log(x); }

}  // namespace porosph
