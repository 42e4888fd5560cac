#include "mesh_geometry.hpp"

#include <cmath>

#include "io/io_error.hpp"

namespace porosph::foam {

namespace {
Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
Vec3& operator+=(Vec3& a, const Vec3& b) {
  a = a + b;
  return a;
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Below this the face counts as degenerate (OpenFOAM's rootVSmall for doubles).
constexpr double kRootVSmall = 1e-150;
constexpr double kVSmall = 1e-300;

void face_centre_and_area(const PolyMesh& m, size_t f, Vec3& centre, Vec3& area) {
  const size_t* pts = m.face_points.data() + m.face_offsets[f];
  const size_t n = m.face_offsets[f + 1] - m.face_offsets[f];
  const auto& P = m.points;
  if (n == 3) {
    centre = (1.0 / 3.0) * (P[pts[0]] + P[pts[1]] + P[pts[2]]);
    area = 0.5 * cross(P[pts[1]] - P[pts[0]], P[pts[2]] - P[pts[0]]);
    return;
  }
  Vec3 mean = P[pts[0]];
  for (size_t k = 1; k < n; ++k) mean += P[pts[k]];
  mean = (1.0 / static_cast<double>(n)) * mean;

  Vec3 sum_n{0, 0, 0}, sum_ac{0, 0, 0};
  double sum_a = 0;
  for (size_t k = 0; k < n; ++k) {
    const Vec3& a = P[pts[k]];
    const Vec3& b = P[pts[(k + 1) % n]];
    const Vec3 c = a + b + mean;             // 3 x the triangle's centroid
    const Vec3 tn = cross(b - a, mean - a);  // 2 x the triangle's area vector
    const double ta = norm(tn);
    sum_n += tn;
    sum_a += ta;
    sum_ac += ta * c;
  }
  if (sum_a < kRootVSmall) {
    centre = mean;
    area = {0, 0, 0};
  } else {
    centre = (1.0 / 3.0) * ((1.0 / sum_a) * sum_ac);
    area = 0.5 * sum_n;
  }
}
}  // namespace

MeshGeometry compute_geometry(const PolyMesh& m) {
  MeshGeometry g;
  const size_t nf = m.n_faces(), nc = m.n_cells;
  g.face_centres.resize(nf);
  g.face_areas.resize(nf);
  for (size_t f = 0; f < nf; ++f) face_centre_and_area(m, f, g.face_centres[f], g.face_areas[f]);

  // First estimate of each cell centre: the mean of its face centres (the pyramids' common apex).
  std::vector<Vec3> estimate(nc, Vec3{0, 0, 0});
  std::vector<int> count(nc, 0);
  for (size_t f = 0; f < nf; ++f) {
    estimate[m.owner[f]] += g.face_centres[f];
    ++count[m.owner[f]];
  }
  for (size_t f = 0; f < m.n_internal_faces(); ++f) {
    estimate[m.neighbour[f]] += g.face_centres[f];
    ++count[m.neighbour[f]];
  }
  for (size_t c = 0; c < nc; ++c) estimate[c] = (1.0 / count[c]) * estimate[c];

  g.cell_centres.assign(nc, Vec3{0, 0, 0});
  g.cell_volumes.assign(nc, 0.0);
  auto add_pyramid = [&](size_t cell, size_t f, double sign) {
    // 3 x the pyramid volume, positive when the face's area vector points away from the apex
    const double vol3 = sign * dot(g.face_areas[f], g.face_centres[f] - estimate[cell]);
    const Vec3 centroid = 0.75 * g.face_centres[f] + 0.25 * estimate[cell];
    g.cell_centres[cell] += vol3 * centroid;
    g.cell_volumes[cell] += vol3;
  };
  for (size_t f = 0; f < nf; ++f) add_pyramid(m.owner[f], f, 1.0);
  for (size_t f = 0; f < m.n_internal_faces(); ++f) add_pyramid(m.neighbour[f], f, -1.0);

  for (size_t c = 0; c < nc; ++c) {
    if (std::fabs(g.cell_volumes[c]) > kVSmall)
      g.cell_centres[c] = (1.0 / g.cell_volumes[c]) * g.cell_centres[c];
    else
      g.cell_centres[c] = estimate[c];
    g.cell_volumes[c] *= 1.0 / 3.0;
    if (!(g.cell_volumes[c] > 0))
      throw IoError(m.dir.string() + ": cell " + std::to_string(c) + " has volume " +
                    std::to_string(g.cell_volumes[c]) +
                    " (inside-out or degenerate cell: check the mesh with checkMesh)");
  }
  return g;
}

}  // namespace porosph::foam
