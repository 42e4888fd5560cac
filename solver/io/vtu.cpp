#include "io/vtu.hpp"

#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace porosph {

namespace {

size_t type_size(VtkType t) {
  switch (t) {
    case VtkType::Float64:
    case VtkType::Int64:
      return 8;
    case VtkType::Float32:
    case VtkType::Int32:
    case VtkType::UInt32:
      return 4;
    case VtkType::UInt8:
      return 1;
  }
  return 1;
}

const char* type_name(VtkType t) {
  switch (t) {
    case VtkType::Float64:
      return "Float64";
    case VtkType::Float32:
      return "Float32";
    case VtkType::Int64:
      return "Int64";
    case VtkType::Int32:
      return "Int32";
    case VtkType::UInt32:
      return "UInt32";
    case VtkType::UInt8:
      return "UInt8";
  }
  return "";
}

bool parse_type(const std::string& s, VtkType& t) {
  static const std::map<std::string, VtkType> m{{"Float64", VtkType::Float64}, {"Float32", VtkType::Float32},
                                                {"Int64", VtkType::Int64},     {"Int32", VtkType::Int32},
                                                {"UInt32", VtkType::UInt32},   {"UInt8", VtkType::UInt8}};
  const auto it = m.find(s);
  if (it == m.end()) return false;
  t = it->second;
  return true;
}

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
void put_value(std::vector<unsigned char>& b, T v) {
  const auto* p = reinterpret_cast<const unsigned char*>(&v);
  b.insert(b.end(), p, p + sizeof(T));
}

void put_as(std::vector<unsigned char>& b, VtkType t, double v) {
  switch (t) {
    case VtkType::Float64:
      put_value(b, v);
      break;
    case VtkType::Float32:
      put_value(b, static_cast<float>(v));
      break;
    case VtkType::Int64:
      put_value(b, static_cast<int64_t>(v));
      break;
    case VtkType::Int32:
      put_value(b, static_cast<int32_t>(v));
      break;
    case VtkType::UInt32:
      put_value(b, static_cast<uint32_t>(v));
      break;
    case VtkType::UInt8:
      put_value(b, static_cast<uint8_t>(v));
      break;
  }
}

using Attributes = std::map<std::string, std::string>;

// Attributes of the tag starting at text[pos] ('<'); sets end to the index after '>'.
Attributes tag_attributes(const std::string& text, size_t pos, size_t& end) {
  Attributes a;
  end = text.find('>', pos);
  if (end == std::string::npos) return a;
  const std::string tag = text.substr(pos, end - pos);
  ++end;
  size_t i = tag.find_first_of(" \t\r\n");
  while (i != std::string::npos && i < tag.size()) {
    const size_t eq = tag.find('=', i);
    if (eq == std::string::npos) break;
    size_t k0 = tag.find_first_not_of(" \t\r\n", i);
    std::string key = tag.substr(k0, eq - k0);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
    const size_t q0 = tag.find_first_of("\"'", eq);
    if (q0 == std::string::npos) break;
    const size_t q1 = tag.find(tag[q0], q0 + 1);
    if (q1 == std::string::npos) break;
    a[key] = tag.substr(q0 + 1, q1 - q0 - 1);
    i = q1 + 1;
  }
  return a;
}

// A whole decimal number of an attribute, or nullopt.
std::optional<uint64_t> parse_count(const std::string& s) {
  if (s.empty() || s.size() > 19) return std::nullopt;
  uint64_t v = 0;
  for (char ch : s) {
    if (ch < '0' || ch > '9') return std::nullopt;
    v = v * 10 + static_cast<uint64_t>(ch - '0');
  }
  return v;
}

}  // namespace

size_t VtuArray::tuples() const { return bytes.size() / (type_size(type) * static_cast<size_t>(components)); }

std::vector<double> VtuArray::as_double() const {
  const size_t n = bytes.size() / type_size(type);
  std::vector<double> out(n);
  const unsigned char* p = bytes.data();
  for (size_t k = 0; k < n; ++k, p += type_size(type)) {
    switch (type) {
      case VtkType::Float64: {
        double v;
        std::memcpy(&v, p, 8);
        out[k] = v;
        break;
      }
      case VtkType::Float32: {
        float v;
        std::memcpy(&v, p, 4);
        out[k] = v;
        break;
      }
      case VtkType::Int64: {
        int64_t v;
        std::memcpy(&v, p, 8);
        out[k] = static_cast<double>(v);
        break;
      }
      case VtkType::Int32: {
        int32_t v;
        std::memcpy(&v, p, 4);
        out[k] = v;
        break;
      }
      case VtkType::UInt32: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        out[k] = v;
        break;
      }
      case VtkType::UInt8:
        out[k] = *p;
        break;
    }
  }
  return out;
}

const VtuArray* VtuData::find(const std::string& name) const {
  for (const auto& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

template <class T>
VtuArray make_vtu_array(const std::string& name, int components, const std::vector<T>& values) {
  VtuArray a;
  a.name = name;
  a.components = components;
  if constexpr (std::is_same_v<T, double>)
    a.type = VtkType::Float64;
  else if constexpr (std::is_same_v<T, float>)
    a.type = VtkType::Float32;
  else if constexpr (std::is_same_v<T, int64_t>)
    a.type = VtkType::Int64;
  else if constexpr (std::is_same_v<T, int32_t>)
    a.type = VtkType::Int32;
  else if constexpr (std::is_same_v<T, uint32_t>)
    a.type = VtkType::UInt32;
  else if constexpr (std::is_same_v<T, uint8_t>)
    a.type = VtkType::UInt8;
  else
    static_assert(sizeof(T) == 0, "unsupported VTU array type");
  a.bytes.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  return a;
}
template VtuArray make_vtu_array(const std::string&, int, const std::vector<double>&);
template VtuArray make_vtu_array(const std::string&, int, const std::vector<float>&);
template VtuArray make_vtu_array(const std::string&, int, const std::vector<int64_t>&);
template VtuArray make_vtu_array(const std::string&, int, const std::vector<int32_t>&);
template VtuArray make_vtu_array(const std::string&, int, const std::vector<uint32_t>&);
template VtuArray make_vtu_array(const std::string&, int, const std::vector<uint8_t>&);

void write_vtu(const std::filesystem::path& path, const VtuData& data) {
  const uint64_t n = data.size();
  for (const auto& a : data.arrays)
    if (a.tuples() != n || a.bytes.size() % (type_size(a.type) * a.components) != 0)
      throw IoError("internal: VTU array '" + a.name + "' has the wrong length for '" + path.string() + "'");

  // Appended blocks in order: points, connectivity, offsets, types, point arrays.
  std::vector<std::string> blocks;
  std::ostringstream xml;
  uint64_t offset = 0;
  auto add_block = [&](std::string bytes) {
    const uint64_t at = offset;
    offset += sizeof(uint64_t) + bytes.size();
    blocks.push_back(std::move(bytes));
    return at;
  };
  std::string pts(reinterpret_cast<const char*>(data.points.data()), data.points.size() * sizeof(double));
  std::string conn, offs, types;
  conn.reserve(n * 8);
  offs.reserve(n * 8);
  for (uint64_t i = 0; i < n; ++i) {
    put(conn, static_cast<int64_t>(i));
    put(offs, static_cast<int64_t>(i + 1));
  }
  types.assign(n, static_cast<char>(1));  // VTK_VERTEX

  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
      << "      <Points>\n"
      << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" offset=\""
      << add_block(std::move(pts)) << "\"/>\n"
      << "      </Points>\n"
      << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\""
      << add_block(std::move(conn)) << "\"/>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\""
      << add_block(std::move(offs)) << "\"/>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" << add_block(std::move(types))
      << "\"/>\n"
      << "      </Cells>\n"
      << "      <PointData>\n";
  for (const auto& a : data.arrays) {
    xml << "        <DataArray type=\"" << type_name(a.type) << "\" Name=\"" << a.name << "\" NumberOfComponents=\""
        << a.components << "\" format=\"appended\" offset=\""
        << add_block(std::string(reinterpret_cast<const char*>(a.bytes.data()), a.bytes.size())) << "\"/>\n";
  }
  xml << "      </PointData>\n"
      << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "  <AppendedData encoding=\"raw\">\n   _";

  write_file_atomically(path, [&](std::string& out) {
    out = xml.str();
    out.reserve(out.size() + offset + 64);
    for (const auto& b : blocks) {
      put(out, static_cast<uint64_t>(b.size()));
      out += b;
    }
    out += "\n  </AppendedData>\n</VTKFile>\n";
  });
}

VtuData read_vtu(const std::filesystem::path& path) {
  const std::string fname = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fname + ": cannot open particle file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto fail = [&](const std::string& why) -> IoError { return IoError(fname + ": not a readable VTU file: " + why); };

  const size_t vtk = text.find("<VTKFile");
  if (vtk == std::string::npos) throw fail("no <VTKFile> element");
  size_t end;
  Attributes fa = tag_attributes(text, vtk, end);
  if (fa["type"] != "UnstructuredGrid") throw fail("type is '" + fa["type"] + "', expected UnstructuredGrid");
  if (fa.count("byte_order") && fa["byte_order"] != "LittleEndian") throw fail("only LittleEndian is supported");
  if (fa.count("compressor")) throw fail("compressed arrays are not supported; write the file uncompressed");
  const bool header64 = fa.count("header_type") && fa["header_type"] == "UInt64";

  const size_t piece = text.find("<Piece", end);
  if (piece == std::string::npos) throw fail("no <Piece> element");
  Attributes pa = tag_attributes(text, piece, end);
  const auto np = parse_count(pa["NumberOfPoints"]);
  if (!np || *np > (uint64_t(1) << 40)) throw fail("<Piece> has no valid NumberOfPoints");
  const uint64_t npoints = *np;
  if (text.find("<Piece", end) != std::string::npos && text.find("<Piece", end) < text.find("<AppendedData"))
    throw fail("files with several pieces are not supported");

  const size_t appended = text.find("<AppendedData");
  size_t base = std::string::npos;
  if (appended != std::string::npos) {
    Attributes aa = tag_attributes(text, appended, end);
    if (aa["encoding"] != "raw") throw fail("appended data must be raw (encoding=\"raw\")");
    base = text.find('_', end);
    if (base == std::string::npos) throw fail("appended data has no '_' marker");
    ++base;
  }
  const size_t header_end = appended == std::string::npos ? text.size() : appended;

  VtuData data;
  bool have_points = false;
  const size_t points_open = text.find("<Points", piece), points_close = text.find("</Points>", piece);
  const size_t pd_open = text.find("<PointData", piece), pd_close = text.find("</PointData>", piece);

  for (size_t pos = text.find("<DataArray", piece); pos != std::string::npos && pos < header_end;
       pos = text.find("<DataArray", pos + 1)) {
    Attributes a = tag_attributes(text, pos, end);
    const bool in_points = points_open != std::string::npos && pos > points_open && pos < points_close;
    const bool in_pd = pd_open != std::string::npos && pos > pd_open && pos < pd_close;
    if (!in_points && !in_pd) continue;  // cells, cell data: not needed for particles
    VtuArray arr;
    arr.name = a.count("Name") ? a["Name"] : "";
    if (!parse_type(a["type"], arr.type))
      throw fail("array '" + arr.name + "' has unsupported type '" + a["type"] + "'");
    const auto comps =
        a.count("NumberOfComponents") ? parse_count(a["NumberOfComponents"]) : std::optional<uint64_t>(1);
    if (!comps || *comps < 1 || *comps > 64) throw fail("array '" + arr.name + "' has an invalid NumberOfComponents");
    arr.components = static_cast<int>(*comps);
    const uint64_t want = npoints * static_cast<uint64_t>(arr.components) * type_size(arr.type);
    const std::string format = a.count("format") ? a["format"] : "ascii";
    if (format == "appended") {
      if (base == std::string::npos) throw fail("array '" + arr.name + "' is appended but there is no <AppendedData>");
      const auto off = parse_count(a.count("offset") ? a["offset"] : "0");
      if (!off) throw fail("array '" + arr.name + "' has an invalid offset");
      const size_t at = base + *off;
      const size_t hs = header64 ? 8 : 4;
      if (*off > text.size() || at + hs > text.size())
        throw fail("array '" + arr.name + "' lies past the end of the file (truncated?)");
      uint64_t nbytes = 0;
      std::memcpy(&nbytes, text.data() + at, hs);
      if (nbytes != want)
        throw fail("array '" + arr.name + "' holds " + std::to_string(nbytes) + " bytes, expected " +
                   std::to_string(want));
      if (nbytes > text.size() || at + hs + nbytes > text.size())
        throw fail("array '" + arr.name + "' is cut short (truncated file)");
      arr.bytes.assign(text.begin() + static_cast<std::ptrdiff_t>(at + hs),
                       text.begin() + static_cast<std::ptrdiff_t>(at + hs + nbytes));
    } else if (format == "ascii") {
      const size_t close = text.find("</DataArray>", end);
      if (close == std::string::npos) throw fail("array '" + arr.name + "' is not closed");
      std::istringstream vals(text.substr(end, close - end));
      double v;
      while (vals >> v) put_as(arr.bytes, arr.type, v);
      if (arr.bytes.size() != want)
        throw fail("array '" + arr.name + "' has " + std::to_string(arr.bytes.size() / type_size(arr.type)) +
                   " values, expected " + std::to_string(want / type_size(arr.type)));
    } else {
      throw fail("array '" + arr.name + "' uses format '" + format + "'; only appended raw and ascii are supported");
    }
    if (in_points) {
      if (arr.components != 3) throw fail("points must have 3 components");
      data.points = arr.as_double();
      have_points = true;
    } else {
      data.arrays.push_back(std::move(arr));
    }
  }
  if (!have_points) throw fail("no <Points> array");
  return data;
}

}  // namespace porosph
