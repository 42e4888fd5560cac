#pragma once
// Small geometry on points, segments, triangles and tetrahedra (3 coordinates each, z = 0 in 2D).
#include <algorithm>
#include <cmath>

namespace porosph::meshing::geom {

inline double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void sub(const double a[3], const double b[3], double out[3]) {
  for (int d = 0; d < 3; ++d) out[d] = a[d] - b[d];
}
inline void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}
inline double norm(const double a[3]) { return std::sqrt(dot(a, a)); }
inline double dist2(const double a[3], const double b[3]) {
  double s = 0;
  for (int d = 0; d < 3; ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return s;
}
inline bool normalise(double a[3]) {
  const double l = norm(a);
  if (!(l > 0)) return false;
  for (int d = 0; d < 3; ++d) a[d] /= l;
  return true;
}

// Closest point q on segment ab to p.
inline void closest_on_segment(const double p[3], const double a[3], const double b[3], double q[3]) {
  double ab[3], ap[3];
  sub(b, a, ab);
  sub(p, a, ap);
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(ap, ab) / l2, 0.0, 1.0) : 0.0;
  for (int d = 0; d < 3; ++d) q[d] = a[d] + t * ab[d];
}

// Closest point q on triangle abc to p: the projection onto the plane if it falls inside, otherwise
// the closest point on the nearest edge (the minimum over the three edges is exact there).
inline void closest_on_triangle(const double p[3], const double a[3], const double b[3], const double c[3],
                                double q[3]) {
  double ab[3], ac[3], ap[3], nrm[3];
  sub(b, a, ab);
  sub(c, a, ac);
  sub(p, a, ap);
  cross(ab, ac, nrm);
  const double n2 = dot(nrm, nrm);
  if (n2 > 0) {
    // Barycentric coordinates of the projection of p.
    double t[3];
    cross(ap, ac, t);
    const double v = dot(t, nrm) / n2;  // weight of b
    cross(ab, ap, t);
    const double w = dot(t, nrm) / n2;  // weight of c
    if (v >= 0 && w >= 0 && v + w <= 1) {
      for (int d = 0; d < 3; ++d) q[d] = a[d] + v * ab[d] + w * ac[d];
      return;
    }
  }
  double best = 1e300, e[3];
  for (int d = 0; d < 3; ++d) q[d] = a[d];
  const double* corners[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    closest_on_segment(p, corners[k], corners[(k + 1) % 3], e);
    const double d2 = dist2(p, e);
    if (d2 < best) {
      best = d2;
      for (int d = 0; d < 3; ++d) q[d] = e[d];
    }
  }
}

// Whether p lies in triangle abc (2D, x and y only) or tetrahedron abcd, with a relative tolerance
// that counts points on a face as inside.
inline bool in_triangle(const double p[3], const double a[3], const double b[3], const double c[3]) {
  const double det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
  if (det == 0) return false;
  const double l1 = ((p[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (p[1] - a[1])) / det;
  const double l2 = ((b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1])) / det;
  const double eps = 1e-12;
  return l1 >= -eps && l2 >= -eps && l1 + l2 <= 1 + eps;
}

inline bool in_tetrahedron(const double p[3], const double a[3], const double b[3], const double c[3],
                           const double d[3]) {
  double ab[3], ac[3], ad[3], ap[3], t[3];
  sub(b, a, ab);
  sub(c, a, ac);
  sub(d, a, ad);
  sub(p, a, ap);
  cross(ac, ad, t);
  const double det = dot(ab, t);
  if (det == 0) return false;
  const double l1 = dot(ap, t) / det;  // Cramer's rule for ap = l1 ab + l2 ac + l3 ad
  cross(ap, ad, t);
  const double l2 = dot(ab, t) / det;
  cross(ac, ap, t);
  const double l3 = dot(ab, t) / det;
  const double eps = 1e-12;
  return l1 >= -eps && l2 >= -eps && l3 >= -eps && l1 + l2 + l3 <= 1 + eps;
}

}  // namespace porosph::meshing::geom
