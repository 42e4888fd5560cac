#pragma once
// CPU execution policy: OpenMP loops over particles, host vectors as memory, a counting sort by cell.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <vector>

namespace porosph {

class OmpExec {
 public:
  template <class T>
  using Buffer = std::vector<T>;

  explicit OmpExec(int threads) : threads_(threads > 0 ? threads : omp_get_max_threads()) {}
  int threads() const { return threads_; }
  void synchronize() {}

  template <class T>
  Buffer<T> alloc(size_t n) {
    bytes_ += n * sizeof(T);
    return Buffer<T>(n);
  }
  size_t allocated_bytes() const {
    size_t spare = 0;
    std::apply([&](const auto&... b) { ((spare += b.capacity() * sizeof(b[0])), ...); }, spares_);
    return bytes_ + spare + count_.capacity() * sizeof(uint32_t);
  }
  template <class T>
  void upload(Buffer<T>& dst, const T* src, size_t n) {
    std::copy(src, src + n, dst.begin());
  }
  template <class T>
  void download(T* dst, const Buffer<T>& src, size_t n) {
    std::copy(src.begin(), src.begin() + static_cast<std::ptrdiff_t>(n), dst);
  }
  template <class T>
  void fill(Buffer<T>& b, size_t n, T value) {
    std::fill(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n), value);
  }

  // Dynamic chunks: fluid and wall particles, which cost very different amounts, are interleaved by cell.
  template <class F>
  void for_each(uint32_t n, const F& f) {
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 2048)
    for (int64_t i = 0; i < static_cast<int64_t>(n); ++i) f(static_cast<uint32_t>(i));
  }

  // f(i) runs once for each i < n, so it may also write particle i's data (sph/step_end.hpp).
  template <class T, class F, class Op>
  T reduce(uint32_t n, T init, const F& f, const Op& op) {
    std::vector<T> partial(static_cast<size_t>(threads_), init);
#pragma omp parallel num_threads(threads_)
    {
      T local = init;
#pragma omp for schedule(static) nowait
      for (int64_t i = 0; i < static_cast<int64_t>(n); ++i) local = op(local, f(static_cast<uint32_t>(i)));
      partial[static_cast<size_t>(omp_get_thread_num())] = local;
    }
    T r = init;
    for (const T& p : partial) r = op(r, p);  // fixed order: results do not depend on scheduling
    return r;
  }
  // The CUDA backend's reduction that the host waits for later (cuda_exec.cuh); here it is done at once.
  template <class T>
  struct DoneReduce {
    T value;
    T get() const { return value; }
  };
  template <class T, class F, class Op>
  DoneReduce<T> reduce_begin(uint32_t n, T init, const F& f, const Op& op) {
    return DoneReduce<T>{reduce(n, init, f, op)};
  }

  // Stable counting sort of keys in [0, nkeys): keys are sorted in place, perm[i] is the old index of
  // the particle now at i, and key k is [cell_begin[k], cell_begin[k + 1]) (nkeys + 1 entries). (The
  // scratch words the GPU sort needs are not used here.) There are several keys per particle (cells of
  // half a support, a fluid and a wall key for each), so the passes over the keys run on every thread;
  // only the two passes over the particles, which must keep their order, run on one.
  void sort_cells(uint32_t n, uint32_t nkeys, uint32_t* keys, uint32_t* perm, uint32_t* cell_begin,
                  uint32_t* /*scratch_keys*/, uint32_t* /*scratch_values*/, int sub_bits = 0) {
    // Keys with sub_bits of order below them: a stable counting sort by those bits first (least
    // significant digit first), then the one by key takes its order over.
    if (sub_bits) {
      const uint32_t mask = (1u << sub_bits) - 1u;
      count_.assign(mask + 2, 0u);
      for (uint32_t i = 0; i < n; ++i) ++count_[(keys[i] & mask) + 1];
      for (uint32_t b = 0; b <= mask; ++b) count_[b + 1] += count_[b];
      order_.resize(n);
      for (uint32_t i = 0; i < n; ++i) order_[count_[keys[i] & mask]++] = i;
    }
    count_.resize(nkeys + 1);
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int64_t k = 0; k <= static_cast<int64_t>(nkeys); ++k) count_[static_cast<size_t>(k)] = 0u;
    for (uint32_t i = 0; i < n; ++i) ++count_[(keys[i] >> sub_bits) + 1];
    prefix_sum(count_.data(), cell_begin, nkeys + 1);
    for (uint32_t o = 0; o < n; ++o) {
      const uint32_t i = sub_bits ? order_[o] : o;
      perm[count_[keys[i] >> sub_bits]++] = i;
    }
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int64_t k = 0; k < static_cast<int64_t>(nkeys); ++k)
      for (uint32_t i = cell_begin[k]; i < cell_begin[k + 1]; ++i) keys[i] = static_cast<uint32_t>(k);
  }

  // a[k] = sum[k] = a[0] + ... + a[k] (inclusive): in two passes over one contiguous part of a per thread
  // (the sums of the parts, then each part with its offset).
  void prefix_sum(uint32_t* a, uint32_t* sum, uint32_t m) {
    std::vector<uint32_t> part(static_cast<size_t>(threads_) + 1, 0u);
#pragma omp parallel num_threads(threads_)
    {
      const int t = omp_get_thread_num(), nt = omp_get_num_threads();
      const uint32_t lo = static_cast<uint32_t>(uint64_t{m} * static_cast<uint64_t>(t) / static_cast<uint64_t>(nt));
      const uint32_t hi = static_cast<uint32_t>(uint64_t{m} * static_cast<uint64_t>(t + 1) / static_cast<uint64_t>(nt));
      uint32_t s = 0;
      for (uint32_t k = lo; k < hi; ++k) s += a[k];
      part[static_cast<size_t>(t) + 1] = s;
#pragma omp barrier
      uint32_t run = 0;
      for (int u = 0; u <= t; ++u) run += part[static_cast<size_t>(u)];
      for (uint32_t k = lo; k < hi; ++k) {
        run += a[k];
        a[k] = sum[k] = run;
      }
    }
  }

  template <class T>
  void copy(T* dst, const T* src, uint32_t n) {
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int64_t i = 0; i < static_cast<int64_t>(n); ++i) dst[i] = src[i];
  }

  template <class T>
  void gather(T* dst, const T* src, const uint32_t* perm, uint32_t n) {
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int64_t i = 0; i < static_cast<int64_t>(n); ++i) dst[i] = src[perm[i]];
  }

  // a[i] = a[perm[i]] for i < n: gathered into a spare array of a's type, which then takes a's place, so
  // there is no second pass to copy it back (as in the foundation). The GPU gathers into a dead array and
  // copies back instead, because its memory per particle is a target; the host's is not, and the scratch
  // is ignored here.
  template <class T>
  void permute(Buffer<T>& a, const uint32_t* perm, uint32_t n, T* /*scratch*/) {
    Buffer<T>& spare = std::get<Buffer<T>>(spares_);
    if (spare.size() != a.size()) spare.assign(a.size(), T{});
    gather(spare.data(), a.data(), perm, n);
    a.swap(spare);
  }

 private:
  int threads_;
  std::vector<uint32_t> count_, order_;
  std::tuple<Buffer<double>, Buffer<float>, Buffer<uint32_t>> spares_;  // permute's, one per type
  size_t bytes_ = 0;
};

}  // namespace porosph
