// The two ceilings of the card the benchmarks run on, measured in the same call: device memory bandwidth
// (device-to-device copy, bytes read + written) and fp32 FMA throughput. Median of repeated runs.
#include <cuda_runtime.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#define CHECK(x)                                                                              \
  do {                                                                                        \
    cudaError_t e_ = (x);                                                                     \
    if (e_ != cudaSuccess) {                                                                  \
      std::fprintf(stderr, "%s:%d %s: %s\n", __FILE__, __LINE__, #x, cudaGetErrorString(e_)); \
      return 1;                                                                               \
    }                                                                                         \
  } while (0)

constexpr int kChains = 8, kIters = 4096;

__global__ void fma_kernel(float* out, float a, float b) {
  float acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = threadIdx.x * 1e-3f + c;
  for (int it = 0; it < kIters; ++it)
#pragma unroll
    for (int c = 0; c < kChains; ++c) acc[c] = fmaf(acc[c], a, b);
  float s = 0;
  for (int c = 0; c < kChains; ++c) s += acc[c];
  out[blockIdx.x * blockDim.x + threadIdx.x] = s;
}

__global__ void copy_kernel(const float4* __restrict__ in, float4* __restrict__ out, size_t n) {
  for (size_t i = blockIdx.x * static_cast<size_t>(blockDim.x) + threadIdx.x; i < n;
       i += static_cast<size_t>(gridDim.x) * blockDim.x)
    out[i] = in[i];
}

template <class F>
float median_ms(F&& f, int reps) {
  cudaEvent_t a, b;
  cudaEventCreate(&a);
  cudaEventCreate(&b);
  std::vector<float> t;
  f();  // warm-up
  for (int r = 0; r < reps; ++r) {
    cudaEventRecord(a);
    f();
    cudaEventRecord(b);
    cudaEventSynchronize(b);
    float ms;
    cudaEventElapsedTime(&ms, a, b);
    t.push_back(ms);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

int main() {
  cudaDeviceProp p{};
  CHECK(cudaGetDeviceProperties(&p, 0));
  const size_t bytes = size_t(1) << 30;
  float4 *x, *y;
  CHECK(cudaMalloc(&x, bytes));
  CHECK(cudaMalloc(&y, bytes));
  CHECK(cudaMemset(x, 1, bytes));
  const float ms_memcpy = median_ms([&] { cudaMemcpy(y, x, bytes, cudaMemcpyDeviceToDevice); }, 10);
  const size_t n4 = bytes / sizeof(float4);
  const float ms_kernel = median_ms([&] { copy_kernel<<<p.multiProcessorCount * 8, 512>>>(x, y, n4); }, 10);
  CHECK(cudaGetLastError());

  const int blocks = p.multiProcessorCount * 16, threads = 256;
  float* out;
  CHECK(cudaMalloc(&out, sizeof(float) * blocks * threads));
  const float ms_fma = median_ms([&] { fma_kernel<<<blocks, threads>>>(out, 0.999f, 1e-3f); }, 10);
  CHECK(cudaGetLastError());
  const double flops = 2.0 * kChains * kIters * double(blocks) * threads;

  int clock_khz = 0;
  cudaDeviceGetAttribute(&clock_khz, cudaDevAttrClockRate, 0);
  std::printf("card          %s, %d SMs, %.0f MHz, %.1f GiB\n", p.name, p.multiProcessorCount, clock_khz / 1e3,
              p.totalGlobalMem / 1073741824.0);
  std::printf("bandwidth     %.0f GB/s (cudaMemcpy D2D 1 GiB), %.0f GB/s (float4 copy kernel), read + write\n",
              2 * bytes / (ms_memcpy * 1e6), 2 * bytes / (ms_kernel * 1e6));
  std::printf("fp32 rate     %.1f TFLOP/s (FMA chains)\n", flops / (ms_fma * 1e9));
  cudaFree(x);
  cudaFree(y);
  cudaFree(out);
  return 0;
}
