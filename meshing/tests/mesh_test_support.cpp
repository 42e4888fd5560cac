#include "mesh_test_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>

#include "io/vtu.hpp"

namespace porosph::meshing::test {

MeshReport mesh_geo_text(const porosph::test::TempDir& dir, const std::string& geo, double dp, const std::string& name,
                         MeshRunOptions o) {
  o.load.geo = dir.write(name, geo);
  o.load.dp = dp;
  o.sample.dp = dp;
  o.out_dir = dir.path() / "out";
  return run_mesh(o);
}

Particles read_particles(const std::filesystem::path& out_dir) {
  const VtuData d = read_vtu(out_dir / "particles.vtu");
  Particles p;
  const auto kind = d.find("kind")->as_double(), group = d.find("group")->as_double();
  const auto normal = d.find("normal")->as_double(), dist = d.find("wall_distance")->as_double();
  for (size_t i = 0; i < d.size(); ++i) {
    p.x.push_back({d.points[3 * i], d.points[3 * i + 1], d.points[3 * i + 2]});
    p.normal.push_back({normal[3 * i], normal[3 * i + 1], normal[3 * i + 2]});
    p.kind.push_back(static_cast<int>(kind[i]));
    p.group.push_back(static_cast<int>(group[i]));
    p.distance.push_back(dist[i]);
  }
  return p;
}

std::vector<uint8_t> occupancy(const ParticleSample& s, const Particles& p) {
  const Lattice& lat = s.lattice;
  std::vector<uint8_t> occ(static_cast<size_t>(lat.size()), 0);
  for (size_t i = 0; i < p.size(); ++i) {
    int64_t idx[3] = {0, 0, 0};
    for (int d = 0; d < lat.dim; ++d) {
      const double u = (p.x[i][d] - lat.origin[d]) / lat.dp - 0.5;
      idx[d] = std::llround(u);
      EXPECT_NEAR(u, static_cast<double>(idx[d]), 1e-6) << "particle " << i << " is off the lattice";
      EXPECT_TRUE(idx[d] >= 0 && idx[d] < lat.n[d]) << "particle " << i << " is outside the domain";
    }
    if (!lat.wrap(idx)) continue;
    uint8_t& o = occ[lat.index(idx)];
    EXPECT_EQ(o, 0) << "two particles on one lattice point at particle " << i;
    o = p.kind[i] == 0 ? 1 : 2;
  }
  return occ;
}

std::vector<gen::Grain> with_images(const gen::Pack& p) {
  std::vector<gen::Grain> out;
  for (const auto& g : p.grains) {
    const int rx = p.periodic[0] ? 1 : 0, ry = p.periodic[1] ? 1 : 0, rz = p.dim == 3 && p.periodic[2] ? 1 : 0;
    for (int k = -rz; k <= rz; ++k)
      for (int j = -ry; j <= ry; ++j)
        for (int i = -rx; i <= rx; ++i) {
          gen::Grain h = g;
          h.c[0] += i * (p.max[0] - p.min[0]);
          h.c[1] += j * (p.max[1] - p.min[1]);
          h.c[2] += k * (p.max[2] - p.min[2]);
          out.push_back(h);
        }
  }
  return out;
}

CliResult run_cli(const std::string& args, const std::filesystem::path& cwd) {
  const std::string cmd = "cd '" + cwd.string() + "' && '" + std::string(POROSPH_MESH_EXE) + "' " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

}  // namespace porosph::meshing::test
