#pragma once
// Small fixed-size vector for 2D and 3D particle arithmetic, usable on host and device.
#include "core/hd.hpp"

namespace porosph {

template <class T, int D>
struct Vec {
  static_assert(D == 2 || D == 3, "PoroSPH is 2D or 3D");
  T c[D];

  PSPH_HD T& operator[](int d) { return c[d]; }
  PSPH_HD const T& operator[](int d) const { return c[d]; }

  PSPH_HD static Vec zero() {
    Vec v;
    for (int d = 0; d < D; ++d) v.c[d] = T(0);
    return v;
  }
  template <class U>
  PSPH_HD Vec<U, D> cast() const {
    Vec<U, D> v;
    for (int d = 0; d < D; ++d) v.c[d] = static_cast<U>(c[d]);
    return v;
  }
  PSPH_HD Vec& operator+=(const Vec& o) {
    for (int d = 0; d < D; ++d) c[d] += o.c[d];
    return *this;
  }
  PSPH_HD Vec& operator-=(const Vec& o) {
    for (int d = 0; d < D; ++d) c[d] -= o.c[d];
    return *this;
  }
  PSPH_HD Vec& operator*=(T s) {
    for (int d = 0; d < D; ++d) c[d] *= s;
    return *this;
  }
};

template <class T, int D>
PSPH_HD Vec<T, D> operator+(Vec<T, D> a, const Vec<T, D>& b) {
  return a += b;
}
template <class T, int D>
PSPH_HD Vec<T, D> operator-(Vec<T, D> a, const Vec<T, D>& b) {
  return a -= b;
}
template <class T, int D>
PSPH_HD Vec<T, D> operator-(Vec<T, D> a) {
  for (int d = 0; d < D; ++d) a.c[d] = -a.c[d];
  return a;
}
template <class T, int D>
PSPH_HD Vec<T, D> operator*(Vec<T, D> a, T s) {
  return a *= s;
}
template <class T, int D>
PSPH_HD Vec<T, D> operator*(T s, Vec<T, D> a) {
  return a *= s;
}
template <class T, int D>
PSPH_HD T dot(const Vec<T, D>& a, const Vec<T, D>& b) {
  T s = a.c[0] * b.c[0];
  for (int d = 1; d < D; ++d) s += a.c[d] * b.c[d];
  return s;
}
template <class T, int D>
PSPH_HD T norm2(const Vec<T, D>& a) {
  return dot(a, a);
}

}  // namespace porosph
