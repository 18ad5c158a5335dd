#include "io/MdCheckpoint.hpp"

#include <fmt/format.h>
#include <xxhash.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include "io/ConfigFile.hpp"
#include "io/OutputLayout.hpp"

namespace granclock {

namespace {

// The file: a header (magic, format version, layout tag, payload length), the payload, and an
// xxHash64 of header and payload, so a damaged file (a flipped bit, a cut) is refused before any of
// it is read. Version 2: the crossing tally, the length of crossings.csv and the profile sums.
// Version 3: the engine state's local time and event count at its last sync (a re-basing at an
// event count), and the count of syncs in the statistics.
constexpr char kMagic[8] = {'G', 'C', 'M', 'D', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kVersion = 3;
struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t layout;
  std::uint64_t payload_bytes;
};
static_assert(sizeof(Header) == 32);

// The layout fingerprint: sizes of the raw records, so a checkpoint from another build with a
// different layout is refused instead of misread.
std::uint64_t layout_tag() {
  return (sizeof(md::EventStats) << 32) ^ (sizeof(md::SphereInit) << 16) ^ sizeof(double);
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    buf_.append(s);
  }
  [[nodiscard]] const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

class Reader {
 public:
  Reader(std::string bytes, std::string name) : buf_(std::move(bytes)), name_(std::move(name)) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, buf_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > (buf_.size() - pos_) / sizeof(T)) fail("truncated array");
    std::vector<T> v(n);
    std::memcpy(v.data(), buf_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = buf_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void expect_end() const {
    if (pos_ != buf_.size()) fail("trailing bytes");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("checkpoint {}: {} (not a checkpoint of this build?)", name_, what));
  }

 private:
  void need(std::size_t n) const {
    if (n > buf_.size() - pos_) fail("truncated");
  }
  std::string buf_;
  std::string name_;
  std::size_t pos_ = 0;
};

}  // namespace

namespace {
std::string checkpoint_bytes(const MdCheckpoint& ck);
}

void write_md_checkpoint(const std::filesystem::path& file, const MdCheckpoint& ck) {
  write_file_atomic(file, checkpoint_bytes(ck));
}

void write_md_checkpoint_and_die_half_way(const std::filesystem::path& file, const MdCheckpoint& ck) {
  const std::string bytes = checkpoint_bytes(ck);
  auto tmp = file;
  tmp += ".tmp";  // the name write_file_atomic uses
  std::ofstream(tmp, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  std::_Exit(4);
}

namespace {
std::string checkpoint_bytes(const MdCheckpoint& ck) {
  Writer w;
  w.put_string(ck.config_toml);
  w.put(ck.wall_seconds);
  const auto& e = ck.engine;
  w.put(e.epoch);
  w.put(e.now);
  w.put(e.processed);
  w.put(e.processed_at_rebase);
  w.put(e.processed_at_sync);
  w.put(e.stats);
  w.put_vector(e.spheres);
  w.put_vector(e.id);
  w.put_vector(e.count);
  w.put_vector(e.last_contact);
  const auto& c = ck.counts;
  w.put<std::int64_t>(c.K);
  w.put_vector(c.t);
  for (const auto* table : {&c.Nl, &c.Nh, &c.T}) {
    w.put<std::uint64_t>(table->size());
    for (const auto& row : *table) w.put_vector(row);
  }
  w.put<std::int64_t>(ck.crossings.K);
  w.put_vector(ck.crossings.n);
  w.put(ck.crossings.rows);
  w.put(ck.crossings_bytes);
  const auto& p = ck.profiles;
  w.put<std::int64_t>(p.K);
  w.put(p.dz);
  w.put(p.samples);
  w.put_vector(p.count);
  w.put_vector(p.mv2);
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof(kMagic));
  h.version = kVersion;
  h.layout = layout_tag();
  h.payload_bytes = w.bytes().size();
  std::string out(reinterpret_cast<const char*>(&h), sizeof(h));
  out += w.bytes();
  const std::uint64_t sum = XXH64(out.data(), out.size(), 0);
  out.append(reinterpret_cast<const char*>(&sum), sizeof(sum));
  return out;
}
}  // namespace

MdCheckpoint read_md_checkpoint(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw std::runtime_error(fmt::format("checkpoint {}: no such file", file.string()));
  std::string bytes = read_file(file);
  const auto refuse = [&](const std::string& what) {
    throw std::runtime_error(fmt::format("checkpoint {}: {}; refused", file.string(), what));
  };
  if (bytes.size() < sizeof(Header) + sizeof(std::uint64_t))
    refuse(fmt::format("{} bytes, shorter than a header", bytes.size()));
  Header h{};
  std::memcpy(&h, bytes.data(), sizeof(h));
  if (std::memcmp(h.magic, kMagic, sizeof(kMagic)) != 0) refuse("wrong magic number (not a granclock checkpoint)");
  if (h.version != kVersion) refuse(fmt::format("format version {}, this build reads version {}", h.version, kVersion));
  if (h.layout != layout_tag()) refuse("written by a build with another record layout");
  if (h.payload_bytes != bytes.size() - sizeof(Header) - sizeof(std::uint64_t)) {
    refuse(fmt::format("its header says {} bytes of content, the file holds {}", h.payload_bytes,
                       bytes.size() - sizeof(Header) - sizeof(std::uint64_t)));
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof(stored), sizeof(stored));
  if (XXH64(bytes.data(), bytes.size() - sizeof(stored), 0) != stored)
    refuse("checksum mismatch (the file is damaged)");
  Reader r(bytes.substr(sizeof(Header), h.payload_bytes), file.string());
  MdCheckpoint ck;
  ck.config_toml = r.get_string();
  ck.wall_seconds = r.get<double>();
  auto& e = ck.engine;
  e.epoch = r.get<double>();
  e.now = r.get<double>();
  e.processed = r.get<std::uint64_t>();
  e.processed_at_rebase = r.get<std::uint64_t>();
  e.processed_at_sync = r.get<std::uint64_t>();
  e.stats = r.get<md::EventStats>();
  e.spheres = r.get_vector<md::SphereInit>();
  e.id = r.get_vector<std::uint32_t>();
  e.count = r.get_vector<std::uint32_t>();
  e.last_contact = r.get_vector<double>();
  auto& c = ck.counts;
  c.K = static_cast<int>(r.get<std::int64_t>());
  c.t = r.get_vector<double>();
  for (auto* table : {&c.Nl, &c.Nh, &c.T}) {
    const auto rows = r.get<std::uint64_t>();
    if (rows != c.t.size()) r.fail("sample tables of different lengths");
    table->resize(rows);
    for (auto& row : *table) {
      row = r.get_vector<double>();
      if (row.size() != static_cast<std::size_t>(c.K)) r.fail("sample row of the wrong width");
    }
  }
  ck.crossings.K = static_cast<int>(r.get<std::int64_t>());
  ck.crossings.n = r.get_vector<std::uint64_t>();
  if (ck.crossings.K != c.K || ck.crossings.n.size() != 4 * static_cast<std::size_t>(c.K))
    r.fail("crossing tally of the wrong size");
  ck.crossings.rows = r.get<std::uint64_t>();
  ck.crossings_bytes = r.get<std::uint64_t>();
  auto& p = ck.profiles;
  p.K = static_cast<int>(r.get<std::int64_t>());
  p.dz = r.get<double>();
  p.samples = r.get<std::uint64_t>();
  p.count = r.get_vector<double>();
  p.mv2 = r.get_vector<double>();
  if (p.K != c.K || p.count.size() != p.mv2.size() || p.count.size() % (2 * static_cast<std::size_t>(c.K)) != 0)
    r.fail("profile sums of the wrong size");
  r.expect_end();
  const std::size_t n = e.spheres.size();
  if (e.id.size() != n || e.count.size() != n || e.last_contact.size() != n)
    r.fail("sphere arrays of different lengths");
  return ck;
}

}  // namespace granclock
