#include "poly_mesh.hpp"

#include <algorithm>

#include "io/io_error.hpp"

namespace porosph::foam {

namespace {

void read_points(const std::filesystem::path& dir, PolyMesh& m) {
  FoamReader r(dir / "points");
  m.points = r.vector_list();
  if (m.points.empty()) r.fail("the mesh has no points");
}

// Faces come as a faceList "N ( k(a b c ...) ... )" or, from newer writers, as a faceCompactList: the
// offsets list (N + 1 entries) followed by the flat list of point labels.
void read_faces(const std::filesystem::path& dir, PolyMesh& m) {
  FoamReader r(dir / "faces");
  const std::string cls = r.header_value("class");
  if (cls == "faceCompactList") {
    const auto offsets = r.label_list();
    const auto flat = r.label_list();
    if (offsets.empty() || offsets.front() != 0 || static_cast<size_t>(offsets.back()) != flat.size())
      r.fail("faceCompactList offsets do not match its point list");
    m.face_offsets.assign(offsets.begin(), offsets.end());
    m.face_points.assign(flat.begin(), flat.end());
  } else if (cls == "faceList" || cls.empty()) {
    const size_t n = r.list_size();
    m.face_offsets.reserve(n + 1);
    m.face_offsets.push_back(0);
    r.expect('(');
    for (size_t f = 0; f < n; ++f) {
      if (r.peek_char() == ')')
        r.fail("face list has " + std::to_string(f) + " faces, its size says " + std::to_string(n));
      for (const int64_t p : r.label_list()) m.face_points.push_back(static_cast<size_t>(p));
      m.face_offsets.push_back(m.face_points.size());
    }
    if (r.peek_char() != ')') r.fail("face list has more faces than its size " + std::to_string(n));
    r.expect(')');
  } else {
    r.fail("class is '" + cls + "', expected faceList or faceCompactList");
  }
  for (size_t f = 0; f + 1 < m.face_offsets.size(); ++f) {
    if (m.face_offsets[f + 1] < m.face_offsets[f] + 3) r.fail("face " + std::to_string(f) + " has fewer than 3 points");
  }
  for (const size_t p : m.face_points)
    if (p >= m.points.size())
      r.fail("a face uses point " + std::to_string(p) + " but there are " + std::to_string(m.points.size()) +
             " points");
}

std::vector<size_t> read_cell_labels(const std::filesystem::path& file) {
  FoamReader r(file);
  const auto v = r.label_list();
  return std::vector<size_t>(v.begin(), v.end());
}

void read_boundary(const std::filesystem::path& dir, PolyMesh& m) {
  FoamReader r(dir / "boundary");
  const size_t n = r.list_size();
  r.expect('(');
  for (size_t i = 0; i < n; ++i) {
    Patch p;
    p.name = r.word();
    r.expect('{');
    bool has_start = false, has_size = false;
    while (r.peek_char() != '}') {
      if (r.at_end()) r.fail("patch '" + p.name + "' is not closed");
      const std::string key = r.word();
      if (key == "type") {
        p.type = r.word();
      } else if (key == "nFaces") {
        p.size = static_cast<size_t>(r.label());
        has_size = true;
      } else if (key == "startFace") {
        p.start = static_cast<size_t>(r.label());
        has_start = true;
      } else {
        while (r.peek_char() != ';') {
          if (r.at_end() || r.peek_char() == '}') r.fail("entry '" + key + "' of patch '" + p.name + "' has no ';'");
          r.skip_value();
        }
      }
      r.expect(';');
    }
    r.expect('}');
    if (p.type.empty() || !has_start || !has_size) r.fail("patch '" + p.name + "' lacks type, nFaces or startFace");
    m.patches.push_back(p);
  }
  r.expect(')');
}

}  // namespace

PolyMesh read_poly_mesh(const std::filesystem::path& where) {
  PolyMesh m;
  m.dir = std::filesystem::exists(where / "constant" / "polyMesh") ? where / "constant" / "polyMesh" : where;
  if (!std::filesystem::is_directory(m.dir))
    throw IoError(where.string() + ": no constant/polyMesh directory (is this an OpenFOAM case?)");
  read_points(m.dir, m);
  read_faces(m.dir, m);
  m.owner = read_cell_labels(m.dir / "owner");
  m.neighbour = read_cell_labels(m.dir / "neighbour");
  read_boundary(m.dir, m);

  const std::string owner_file = (m.dir / "owner").string(), neighbour_file = (m.dir / "neighbour").string();
  const std::string boundary_file = (m.dir / "boundary").string();
  const size_t nf = m.face_offsets.size() - 1;
  if (m.owner.size() != nf)
    throw IoError(owner_file + ": " + std::to_string(m.owner.size()) + " owners for " + std::to_string(nf) +
                  " faces in " + (m.dir / "faces").string());
  if (m.neighbour.size() > nf)
    throw IoError(neighbour_file + ": more neighbours (" + std::to_string(m.neighbour.size()) + ") than faces");
  for (const size_t c : m.owner) m.n_cells = std::max(m.n_cells, c + 1);
  for (const size_t c : m.neighbour) m.n_cells = std::max(m.n_cells, c + 1);
  for (size_t f = 0; f < m.neighbour.size(); ++f)
    if (m.neighbour[f] == m.owner[f])
      throw IoError(neighbour_file + ": internal face " + std::to_string(f) + " has the same cell on both sides");

  size_t next = m.neighbour.size();
  for (const Patch& p : m.patches) {
    if (p.start != next)
      throw IoError(boundary_file + ": patch '" + p.name + "' starts at face " + std::to_string(p.start) +
                    ", expected " + std::to_string(next) + " (patches must follow the internal faces in order)");
    next += p.size;
  }
  if (next != nf)
    throw IoError(boundary_file + ": patches cover faces up to " + std::to_string(next) + " but the mesh has " +
                  std::to_string(nf) + " faces");
  std::vector<int> faces_per_cell(m.n_cells, 0);
  for (const size_t c : m.owner) ++faces_per_cell[c];
  for (const size_t c : m.neighbour) ++faces_per_cell[c];
  for (size_t c = 0; c < m.n_cells; ++c)
    if (faces_per_cell[c] < 4)
      throw IoError(owner_file + ": cell " + std::to_string(c) + " has " + std::to_string(faces_per_cell[c]) +
                    " faces; a closed cell needs at least 4");
  return m;
}

}  // namespace porosph::foam
