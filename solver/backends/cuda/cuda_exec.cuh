#pragma once
// GPU execution policy: device buffers, one thread per particle, block reductions finished on the host
// in a fixed order (deterministic), and a CUB radix sort by cell key.
#include <cuda_runtime.h>

#include "core/gpu_block.hpp"
#include "core/hd.hpp"

#include <algorithm>
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_scan.cuh>
#include <cuda/functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace porosph {

inline void cuda_check(cudaError_t e, const char* what) {
  if (e != cudaSuccess) throw std::runtime_error(std::string("CUDA error in ") + what + ": " + cudaGetErrorString(e));
}

template <class T>
class DeviceBuffer {
 public:
  using value_type = T;
  DeviceBuffer() = default;
  explicit DeviceBuffer(size_t n) : n_(n) {
    if (n) cuda_check(cudaMalloc(&p_, n * sizeof(T)), "cudaMalloc");
  }
  DeviceBuffer(DeviceBuffer&& o) noexcept : p_(std::exchange(o.p_, nullptr)), n_(std::exchange(o.n_, 0)) {}
  DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
    std::swap(p_, o.p_);
    std::swap(n_, o.n_);
    return *this;
  }
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  ~DeviceBuffer() {
    if (p_) cudaFree(p_);
  }
  T* data() { return p_; }
  const T* data() const { return p_; }
  size_t size() const { return n_; }

 private:
  T* p_ = nullptr;
  size_t n_ = 0;
};

constexpr int kThreadsPerBlock = kGpuBlockThreads;

// Blocks per SM that the compiler must leave registers for when it builds F's kernel (1: no constraint).
// A functor that measured faster with fewer registers and more resident warps says so by specialising
// this (cuda_backend.cu).
template <class F>
struct MinBlocksPerSm {
  static constexpr int value = 1;
};

template <class F, int MinBlocks>
__global__ void __launch_bounds__(kThreadsPerBlock, MinBlocks) for_each_kernel(uint32_t n, F f) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) f(i);
}

template <class T>
__global__ void fill_kernel(T* p, size_t n, T v) {
  const size_t i = blockIdx.x * static_cast<size_t>(blockDim.x) + threadIdx.x;
  if (i < n) p[i] = v;
}

template <class T>
__global__ void gather_kernel(T* __restrict__ dst, const T* __restrict__ src, const uint32_t* __restrict__ perm,
                              uint32_t n) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) dst[i] = src[perm[i]];
}

__global__ inline void shift_right_kernel(uint32_t* dst, const uint32_t* src, uint32_t n, int bits) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) dst[i] = src[i] >> bits;
}

// After the sort (sorted: keys with `bits` of order below them): the keys without those bits into keys
// (unless they are the same array, which shift_right_kernel then shifts in place), and at the last
// particle of each key its range's end, cell_begin[key + 1] = i + 1. cell_begin starts zeroed; a running
// maximum then gives every key, empty ones included, the number of particles before it.
__global__ inline void key_ends_kernel(uint32_t* keys, const uint32_t* sorted, uint32_t* cell_begin, uint32_t n,
                                       int bits) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const uint32_t k = sorted[i] >> bits;
  if (keys != sorted) keys[i] = k;
  if (i + 1 == n || (sorted[i + 1] >> bits) != k) cell_begin[k + 1] = i + 1;
}

__global__ inline void iota_kernel(uint32_t* p, uint32_t n) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) p[i] = i;
}

constexpr int kReduceThreads = 256;
constexpr int kReduceBlocks = 512;

template <class T, class F, class Op>
__global__ void __launch_bounds__(kReduceThreads) reduce_kernel(uint32_t n, T init, F f, Op op, T* partial) {
  __shared__ T s[kReduceThreads];
  T local = init;
  for (uint32_t i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) local = op(local, f(i));
  s[threadIdx.x] = local;
  __syncthreads();
  for (int w = kReduceThreads / 2; w > 0; w >>= 1) {
    if (threadIdx.x < w) s[threadIdx.x] = op(s[threadIdx.x], s[threadIdx.x + w]);
    __syncthreads();
  }
  if (threadIdx.x == 0) partial[blockIdx.x] = s[0];
}

// A reduction whose partial results are on their way to the host: get() waits for them (for that copy
// only, not for work queued after it) and combines them in block order, as a synchronous one does.
template <class T, class Op>
class PendingReduce {
 public:
  PendingReduce(const T* partial, T init, Op op, cudaEvent_t copied)
      : partial_(partial), init_(init), op_(op), copied_(copied) {}
  T get() const {
    cuda_check(cudaEventSynchronize(copied_), "reduce copy");
    T r = init_;
    for (int b = 0; b < kReduceBlocks; ++b) r = op_(r, partial_[b]);
    return r;
  }

 private:
  const T* partial_;
  T init_;
  Op op_;
  cudaEvent_t copied_;
};

class CudaExec {
 public:
  template <class T>
  using Buffer = DeviceBuffer<T>;

  explicit CudaExec(int device) {
    cuda_check(cudaSetDevice(device), "cudaSetDevice");
    cuda_check(cudaStreamCreateWithFlags(&stream_, cudaStreamNonBlocking), "cudaStreamCreate");
    cuda_check(cudaEventCreateWithFlags(&reduce_copied_, cudaEventDisableTiming), "cudaEventCreate");
  }
  ~CudaExec() {
    if (reduce_host_) cudaFreeHost(reduce_host_);
    if (reduce_copied_) cudaEventDestroy(reduce_copied_);
    if (stream_) cudaStreamDestroy(stream_);
  }
  CudaExec(const CudaExec&) = delete;
  CudaExec& operator=(const CudaExec&) = delete;

  cudaStream_t stream() const { return stream_; }
  void synchronize() { cuda_check(cudaStreamSynchronize(stream_), "cudaStreamSynchronize"); }

  template <class T>
  Buffer<T> alloc(size_t n) {
    bytes_ += n * sizeof(T);
    return Buffer<T>(n);
  }
  // Bytes requested through alloc and held as sort scratch (buffers replaced by moves are not subtracted:
  // the Stepper allocates each array once).
  size_t allocated_bytes() const { return bytes_ + sort_temp_bytes_; }
  template <class T>
  void upload(Buffer<T>& dst, const T* src, size_t n) {
    cuda_check(cudaMemcpyAsync(dst.data(), src, n * sizeof(T), cudaMemcpyHostToDevice, stream_), "upload");
    synchronize();
  }
  template <class T>
  void download(T* dst, const Buffer<T>& src, size_t n) {
    cuda_check(cudaMemcpyAsync(dst, src.data(), n * sizeof(T), cudaMemcpyDeviceToHost, stream_), "download");
    synchronize();
  }
  template <class T>
  void fill(Buffer<T>& b, size_t n, T value) {
    if (!n) return;
    fill_kernel<<<blocks(n), kThreadsPerBlock, 0, stream_>>>(b.data(), n, value);
    check_launch("fill");
  }

  template <class F>
  void for_each(uint32_t n, const F& f) {
    if (!n) return;
    for_each_kernel<F, MinBlocksPerSm<F>::value><<<blocks(n), kThreadsPerBlock, 0, stream_>>>(n, f);
    check_launch("for_each");
  }

  // f(i) runs once for each i < n, so it may also write particle i's data (sph/step_end.hpp).
  template <class T, class F, class Op>
  T reduce(uint32_t n, T init, const F& f, const Op& op) {
    return reduce_begin(n, init, f, op).get();
  }
  // The same, returning at once: work queued before get() runs on the device while the host waits
  // (the step's statistics travel during the re-sort). One reduction pending at a time: the next one
  // reuses the buffers.
  template <class T, class F, class Op>
  PendingReduce<T, Op> reduce_begin(uint32_t n, T init, const F& f, const Op& op) {
    const size_t bytes = kReduceBlocks * sizeof(T);
    if (reduce_bytes_ < bytes) {
      reduce_buf_ = Buffer<unsigned char>(bytes);
      if (reduce_host_) cuda_check(cudaFreeHost(reduce_host_), "cudaFreeHost");
      reduce_host_ = nullptr;
      cuda_check(cudaMallocHost(&reduce_host_, bytes), "cudaMallocHost");  // pinned: the copy is asynchronous
      reduce_bytes_ = bytes;
    }
    T* partial = reinterpret_cast<T*>(reduce_buf_.data());
    reduce_kernel<<<kReduceBlocks, kReduceThreads, 0, stream_>>>(n, init, f, op, partial);
    check_launch("reduce");
    cuda_check(cudaMemcpyAsync(reduce_host_, partial, bytes, cudaMemcpyDeviceToHost, stream_), "reduce copy");
    cuda_check(cudaEventRecord(reduce_copied_, stream_), "cudaEventRecord");
    return PendingReduce<T, Op>(static_cast<const T*>(reduce_host_), init, op, reduce_copied_);
  }

  // CUB radix sort of (key, index) pairs in double-buffer mode, whose own scratch is tiny; only the bits
  // that cell keys use are sorted. The alternate keys and values are the caller's scratch (2 n words it
  // does not need across the call). Keys may carry sub_bits of order within their key below it: they
  // are sorted with them and then shifted off. Then key k's range starts at the number of particles with
  // a smaller key, for k = 0 .. nkeys (nkeys + 1 entries, the last one n): each key's end marked at its
  // last particle, then a running maximum over the keys (CUB scan) fills the empty ones. Thrust's
  // lower_bound, a binary search per key, took three times as long (131 against 41 us per step on the 3D
  // dam break at 2.77 M particles, H100, bench/RESULTS.md 2026-12-23).
  void sort_cells(uint32_t n, uint32_t nkeys, uint32_t* keys, uint32_t* perm, uint32_t* cell_begin,
                  uint32_t* scratch_keys, uint32_t* scratch_values, int sub_bits = 0) {
    cuda_check(cudaMemsetAsync(cell_begin, 0, (size_t(nkeys) + 1) * sizeof(uint32_t), stream_), "cell ranges");
    if (!n) return;
    iota_kernel<<<blocks(n), kThreadsPerBlock, 0, stream_>>>(perm, n);
    check_launch("iota");
    const int end_bit = bits_below(nkeys) + sub_bits;
    cub::DoubleBuffer<uint32_t> k(keys, scratch_keys), v(perm, scratch_values);
    const auto running_max = ::cuda::maximum<uint32_t>{};
    size_t sort_bytes = 0, scan_bytes = 0;
    cuda_check(cub::DeviceRadixSort::SortPairs(nullptr, sort_bytes, k, v, n, 0, end_bit, stream_), "SortPairs size");
    cuda_check(
        cub::DeviceScan::InclusiveScan(nullptr, scan_bytes, cell_begin, cell_begin, running_max, nkeys + 1, stream_),
        "InclusiveScan size");
    const size_t temp = std::max(sort_bytes, scan_bytes);
    if (temp > sort_temp_bytes_) {
      sort_temp_ = Buffer<unsigned char>(temp);
      sort_temp_bytes_ = temp;
    }
    cuda_check(cub::DeviceRadixSort::SortPairs(sort_temp_.data(), sort_bytes, k, v, n, 0, end_bit, stream_),
               "SortPairs");
    key_ends_kernel<<<blocks(n), kThreadsPerBlock, 0, stream_>>>(keys, k.Current(), cell_begin, n, sub_bits);
    check_launch("cell ends");
    if (sub_bits && k.Current() == keys) {
      shift_right_kernel<<<blocks(n), kThreadsPerBlock, 0, stream_>>>(keys, keys, n, sub_bits);
      check_launch("key shift");
    }
    if (v.Current() != perm)
      cuda_check(cudaMemcpyAsync(perm, v.Current(), n * sizeof(uint32_t), cudaMemcpyDeviceToDevice, stream_), "perm");
    cuda_check(cub::DeviceScan::InclusiveScan(sort_temp_.data(), scan_bytes, cell_begin, cell_begin, running_max,
                                              nkeys + 1, stream_),
               "InclusiveScan");
  }

  template <class T>
  void copy(T* dst, const T* src, uint32_t n) {
    if (n) cuda_check(cudaMemcpyAsync(dst, src, n * sizeof(T), cudaMemcpyDeviceToDevice, stream_), "copy");
  }

  template <class T>
  void gather(T* dst, const T* src, const uint32_t* perm, uint32_t n) {
    if (!n) return;
    gather_kernel<<<blocks(n), kThreadsPerBlock, 0, stream_>>>(dst, src, perm, n);
    check_launch("gather");
  }

  // a[i] = a[perm[i]] for i < n, through scratch (n elements of a dead array, so that no memory is kept
  // for it: GPU memory per particle is a target).
  template <class T>
  void permute(Buffer<T>& a, const uint32_t* perm, uint32_t n, T* scratch) {
    gather(scratch, a.data(), perm, n);
    copy(a.data(), scratch, n);
  }

 private:
  static unsigned blocks(size_t n) { return static_cast<unsigned>((n + kThreadsPerBlock - 1) / kThreadsPerBlock); }
  static void check_launch(const char* what) { cuda_check(cudaGetLastError(), what); }

  cudaStream_t stream_ = nullptr;
  cudaEvent_t reduce_copied_ = nullptr;
  void* reduce_host_ = nullptr;
  Buffer<unsigned char> reduce_buf_, sort_temp_;
  size_t reduce_bytes_ = 0, sort_temp_bytes_ = 0;
  size_t bytes_ = 0;
};

}  // namespace porosph
