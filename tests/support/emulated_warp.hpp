#pragma once
// Just enough of CUDA for a host compiler to run a warp-synchronous device function (the batched
// neighbour loop): each thread of a warp is a std::thread, and the votes meet at a barrier, so a vote
// that not every active thread reaches hangs the test instead of passing it. Include it before any
// PoroSPH header (it makes them compile their device paths) and after the standard and GoogleTest ones.
#include <barrier>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <thread>
#include <vector>

#define __host__
#define __device__
#define __forceinline__ inline
#define __shared__ static  // one block at a time
#define __CUDACC__ 1
#define __CUDA_ARCH__ 900

struct float4 {
  float x, y, z, w;
};
inline float4 make_float4(float a, float b, float c, float d) { return {a, b, c, d}; }
struct EmulatedIndex {
  unsigned x = 0;
};
inline thread_local EmulatedIndex threadIdx;
template <class T>
T __ldg(const T* p) {
  return *p;
}
inline uint32_t __float_as_uint(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}
inline float __uint_as_float(uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}
inline int __popc(unsigned m) { return __builtin_popcount(m); }
inline int __ffs(int m) { return __builtin_ffs(m); }

namespace emulated {

struct Warp {
  unsigned mask;
  std::barrier<>* meet;
  unsigned value[32];
};
inline Warp* warp = nullptr;

// Every thread of mask deposits its value; all see the combination (0: any, 1: ballot, 2: maximum).
inline unsigned vote(unsigned mask, unsigned v, int how) {
  if (mask != warp->mask) std::abort();  // the loop must vote with the threads that called it
  warp->value[threadIdx.x] = v;
  warp->meet->arrive_and_wait();
  unsigned r = 0;
  for (int lane = 0; lane < 32; ++lane)
    if (how == 2) {
      if ((mask >> lane & 1u) && warp->value[lane] > r) r = warp->value[lane];
    } else if ((mask >> lane & 1u) && warp->value[lane]) {
      r |= how == 0 ? 1u : 1u << lane;
    }
  warp->meet->arrive_and_wait();
  return r;
}

// Runs body(lane) on the threads of mask as one warp.
inline void run_warp(unsigned mask, const std::function<void(unsigned)>& body) {
  std::barrier<> meet(__builtin_popcount(mask));
  Warp w{mask, &meet, {}};
  warp = &w;
  std::vector<std::thread> threads;
  for (unsigned lane = 0; lane < 32; ++lane)
    if (mask >> lane & 1u)
      threads.emplace_back([&body, lane] {
        threadIdx.x = lane;
        body(lane);
      });
  for (auto& t : threads) t.join();
  warp = nullptr;
}

}  // namespace emulated

inline unsigned __activemask() { return emulated::warp->mask; }
inline bool __any_sync(unsigned mask, bool p) { return emulated::vote(mask, p, 0) != 0; }
inline unsigned __ballot_sync(unsigned mask, bool p) { return emulated::vote(mask, p, 1); }
inline unsigned __reduce_max_sync(unsigned mask, unsigned v) { return emulated::vote(mask, v, 2); }
