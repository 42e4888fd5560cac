// The GPU's sort by cell key (CudaExec::sort_cells: CUB radix sort, key ends marked, running maximum)
// against a stable sort and binary searches on the host: the same keys, permutation and cell ranges,
// element for element, with sub-key bits or without, with long runs of empty keys (air above a
// free surface, lost particles), and with key counts whose sorts end in either of CUB's two buffers.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "backends/cuda/cuda_exec.cuh"

using namespace porosph;

namespace {

struct Sorted {
  std::vector<uint32_t> key, perm, begin;
};

// What sort_cells promises: particles in stable order of their keys with the sub-key bits, keys without
// them, and key k's range starting at the first key >= k.
Sorted host_sort(const std::vector<uint32_t>& key, uint32_t nkeys, int sub_bits) {
  const auto n = static_cast<uint32_t>(key.size());
  Sorted s{std::vector<uint32_t>(n), std::vector<uint32_t>(n), std::vector<uint32_t>(nkeys + 1)};
  for (uint32_t i = 0; i < n; ++i) s.perm[i] = i;
  std::stable_sort(s.perm.begin(), s.perm.end(), [&](uint32_t a, uint32_t b) { return key[a] < key[b]; });
  for (uint32_t i = 0; i < n; ++i) s.key[i] = key[s.perm[i]] >> sub_bits;
  for (uint32_t k = 0; k <= nkeys; ++k)
    s.begin[k] = static_cast<uint32_t>(std::lower_bound(s.key.begin(), s.key.end(), k) - s.key.begin());
  return s;
}

Sorted gpu_sort(const std::vector<uint32_t>& key, uint32_t nkeys, int sub_bits) {
  CudaExec exec(0);
  const auto n = static_cast<uint32_t>(key.size());
  auto k = exec.alloc<uint32_t>(n), perm = exec.alloc<uint32_t>(n), begin = exec.alloc<uint32_t>(nkeys + 1),
       scratch = exec.alloc<uint32_t>(2 * size_t(n));
  exec.fill(begin, nkeys + 1, 12345u);  // sort_cells must set every entry
  if (n) exec.upload(k, key.data(), n);
  exec.sort_cells(n, nkeys, k.data(), perm.data(), begin.data(), scratch.data(), scratch.data() + n, sub_bits);
  Sorted s{std::vector<uint32_t>(n), std::vector<uint32_t>(n), std::vector<uint32_t>(nkeys + 1)};
  if (n) {
    exec.download(s.key.data(), k, n);
    exec.download(s.perm.data(), perm, n);
  }
  exec.download(s.begin.data(), begin, nkeys + 1);
  return s;
}

// n keys below nkeys (the last key, like CellGrid::lost_key, taken by about one in `lost`), each with
// sub_bits of order below it; `occupied` of the keys, in blocks, hold particles, the rest stay empty.
std::vector<uint32_t> random_keys(uint32_t n, uint32_t nkeys, int sub_bits, double occupied, uint32_t lost,
                                  unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<uint32_t> used;
  const uint32_t block = 64;
  for (uint32_t k0 = 0; k0 + 1 < nkeys; k0 += block)
    if (std::uniform_real_distribution<double>(0, 1)(rng) < occupied)
      for (uint32_t k = k0; k < std::min(k0 + block, nkeys - 1); ++k) used.push_back(k);
  if (used.empty()) used.push_back(0);
  std::vector<uint32_t> key(n);
  for (auto& k : key) {
    const uint32_t cell = lost && rng() % lost == 0 ? nkeys - 1 : used[rng() % used.size()];
    k = cell << sub_bits | (sub_bits ? rng() & ((1u << sub_bits) - 1u) : 0u);
  }
  return key;
}

void check(uint32_t n, uint32_t nkeys, int sub_bits, double occupied, uint32_t lost, unsigned seed) {
  SCOPED_TRACE(std::to_string(n) + " particles, " + std::to_string(nkeys) + " keys, " + std::to_string(sub_bits) +
               " sub-key bits, " + std::to_string(occupied) + " of the keys occupied");
  const auto key = random_keys(n, nkeys, sub_bits, occupied, lost, seed);
  const Sorted want = host_sort(key, nkeys, sub_bits), got = gpu_sort(key, nkeys, sub_bits);
  ASSERT_EQ(got.begin.back(), n);
  EXPECT_EQ(got.key, want.key);
  EXPECT_EQ(got.perm, want.perm);  // CUB's radix sort is stable
  for (uint32_t k = 0; k <= nkeys; ++k) ASSERT_EQ(got.begin[k], want.begin[k]) << "key " << k;
}

}  // namespace

TEST(CudaSort, CellRangesMatchTheCountingSort) {
  // A dense grid, one a tenth occupied (long empty runs, as above a free surface), lost particles or none.
  check(100000, 20001, 0, 1.0, 0, 1);
  check(100000, 200001, 0, 0.1, 50, 2);
  check(3000, 1u << 20, 0, 0.01, 7, 3);
}

TEST(CudaSort, SubKeyBitsAreSortedAndDropped) {
  // 8 sub-key bits as in the 3D x-ordered sweeps: key counts whose sorts take an even and an odd number
  // of CUB passes, so that the sorted keys end in the caller's array or in the scratch.
  check(100000, 20001, 8, 1.0, 0, 4);
  check(100000, 1u << 16, 8, 0.3, 100, 5);
  check(50000, (1u << 22) + 1, 8, 0.02, 100, 6);
  check(50000, 1000, 3, 1.0, 10, 7);
}

TEST(CudaSort, TinyAndEmptySets) {
  check(0, 101, 0, 1.0, 0, 8);
  check(1, 101, 0, 1.0, 0, 9);
  check(1, 101, 8, 1.0, 0, 10);
  check(257, 3, 0, 1.0, 2, 11);  // every particle in two keys and the lost one
}
