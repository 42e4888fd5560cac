#include "io/checkpoint.hpp"

#include <cstring>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace porosph {

namespace {

const char kMagic[8] = {'P', 'S', 'P', 'H', 'C', 'K', 'P', 'T'};

// FNV-1a, 64 bit: enough to catch a flipped byte or a torn write.
uint64_t fnv1a(const unsigned char* p, size_t n) {
  uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}
  template <class T>
  void put(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void str(const std::string& s) {
    put(static_cast<uint32_t>(s.size()));
    out_ += s;
  }
  void bytes(const std::vector<unsigned char>& b) {
    put(static_cast<uint64_t>(b.size()));
    out_.append(reinterpret_cast<const char*>(b.data()), b.size());
  }

 private:
  std::string& out_;
};

class Reader {
 public:
  Reader(const unsigned char* p, size_t n, const std::string& file) : p_(p), n_(n), file_(file) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, p_ + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string str() {
    const uint32_t len = get<uint32_t>();
    need(len);
    std::string s(reinterpret_cast<const char*>(p_ + at_), len);
    at_ += len;
    return s;
  }
  std::vector<unsigned char> bytes() {
    const uint64_t len = get<uint64_t>();
    need(len);
    std::vector<unsigned char> b(p_ + at_, p_ + at_ + len);
    at_ += len;
    return b;
  }
  bool done() const { return at_ == n_; }

 private:
  void need(uint64_t k) const {
    if (k > n_ - at_) throw IoError(file_ + ": checkpoint is corrupt (a record runs past its end)");
  }
  const unsigned char* p_;
  size_t n_, at_ = 0;
  std::string file_;
};

}  // namespace

void write_checkpoint(const std::filesystem::path& dir, const Checkpoint& c) {
  std::string payload;
  Writer w(payload);
  w.str(c.case_name);
  w.str(c.device);
  w.put(c.run.time);
  w.put(c.run.step);
  w.put(c.run.frame);
  w.put(c.run.next_out);
  w.put(c.run.dt_first);
  w.put(static_cast<uint32_t>(c.run.outputs.size()));
  for (const auto& [t, f] : c.run.outputs) {
    w.put(t);
    w.str(f);
  }
  w.put(c.state.dim);
  w.put(c.state.real_size);
  w.put(c.state.n);
  w.put(c.state.counter);
  w.put(static_cast<uint32_t>(c.state.arrays.size()));
  for (const auto& a : c.state.arrays) {
    w.str(a.name);
    w.put(a.element_size);
    w.bytes(a.bytes);
  }

  const auto target = checkpoint_path(dir);
  std::error_code ec;
  // The new file is complete (written and synced under a temporary name) before the old one moves.
  write_file_atomically(dir / "checkpoint.new.bin", [&](std::string& out) {
    out.reserve(payload.size() + 32);
    out.append(kMagic, 8);
    Writer h(out);
    h.put(kCheckpointVersion);
    h.put(static_cast<uint64_t>(payload.size()));
    out += payload;
    h.put(fnv1a(reinterpret_cast<const unsigned char*>(out.data()), out.size()));
  });
  if (std::filesystem::exists(target)) {
    std::filesystem::rename(target, previous_checkpoint_path(dir), ec);
    if (ec) throw IoError("cannot keep the previous checkpoint '" + target.string() + "': " + ec.message());
  }
  std::filesystem::rename(dir / "checkpoint.new.bin", target, ec);
  if (ec) throw IoError("cannot move the new checkpoint into '" + target.string() + "': " + ec.message());
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(name + ": cannot open checkpoint");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  if (data.size() < 8 + 4 + 8 + 8 || std::memcmp(p, kMagic, 8) != 0)
    throw IoError(name + ": not a PoroSPH checkpoint (no PSPHCKPT header)");
  uint32_t version;
  uint64_t size;
  std::memcpy(&version, p + 8, 4);
  std::memcpy(&size, p + 12, 8);
  if (version != kCheckpointVersion)
    throw IoError(name + ": checkpoint version " + std::to_string(version) + ", this porosph reads version " +
                  std::to_string(kCheckpointVersion));
  if (data.size() != 20 + size + 8)
    throw IoError(name + ": checkpoint is truncated or has trailing bytes (" + std::to_string(data.size()) +
                  " bytes, header says " + std::to_string(20 + size + 8) + ")");
  uint64_t sum;
  std::memcpy(&sum, p + 20 + size, 8);
  if (sum != fnv1a(p, 20 + size)) throw IoError(name + ": checkpoint checksum mismatch (the file is corrupt)");

  Reader r(p + 20, size, name);
  Checkpoint c;
  c.case_name = r.str();
  c.device = r.str();
  c.run.time = r.get<double>();
  c.run.step = r.get<uint64_t>();
  c.run.frame = r.get<int32_t>();
  c.run.next_out = r.get<uint32_t>();
  c.run.dt_first = r.get<double>();
  const uint32_t nout = r.get<uint32_t>();
  for (uint32_t i = 0; i < nout; ++i) {
    const double t = r.get<double>();
    c.run.outputs.emplace_back(t, r.str());
  }
  c.state.dim = r.get<uint32_t>();
  c.state.real_size = r.get<uint32_t>();
  c.state.n = r.get<uint32_t>();
  c.state.counter = r.get<uint64_t>();
  const uint32_t na = r.get<uint32_t>();
  for (uint32_t i = 0; i < na; ++i) {
    StateArray a;
    a.name = r.str();
    a.element_size = r.get<uint32_t>();
    a.bytes = r.bytes();
    c.state.arrays.push_back(std::move(a));
  }
  if (!r.done()) throw IoError(name + ": checkpoint is corrupt (unread bytes after the last array)");
  return c;
}

}  // namespace porosph
