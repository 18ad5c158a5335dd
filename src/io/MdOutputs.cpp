#include "io/MdOutputs.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "io/ConfigFile.hpp"
#include "io/CountsCsv.hpp"
#include "io/OutputLayout.hpp"

namespace granclock {

namespace {
std::string header(const std::vector<std::string>& cols) {
  return fmt::format("{}\n", fmt::join(cols, ","));  // as CountsCsv checks its header
}
[[noreturn]] void fail(const std::filesystem::path& f, const char* what) {
  throw std::runtime_error(fmt::format("{} '{}': {}", what, f.string(), std::strerror(errno)));
}
}  // namespace

CrossingLog::CrossingLog(std::filesystem::path file, bool resume, std::uint64_t resume_bytes) : file_(std::move(file)) {
  if (resume) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(file_, ec);
    if (ec || size < resume_bytes) {
      throw std::runtime_error(
          fmt::format("{}: shorter than at the checkpoint ({} bytes); rows were lost", file_.string(), resume_bytes));
    }
    std::filesystem::resize_file(file_, resume_bytes);  // rows after the checkpoint are written again
    bytes_ = resume_bytes;
  }
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND | (resume ? 0 : O_TRUNC), 0644);
  if (fd_ < 0) fail(file_, "cannot open");
  if (!resume) buffer_ = header(layout::crossing_columns());
}

CrossingLog::~CrossingLog() {
  if (fd_ >= 0) ::close(fd_);
}

void CrossingLog::add(const md::Crossing& c, std::uint32_t id) {
  buffer_ += fmt::format("{:.17g},{},{},{},{},{:.17g},{:.17g}\n", c.t, id, layout::species_name(c.species), c.from + 1,
                         c.to + 1, c.y, c.z);
  if (buffer_.size() > (std::size_t{1} << 20)) flush();
}

std::uint64_t CrossingLog::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t w = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail(file_, "cannot write");
    }
    done += static_cast<std::size_t>(w);
  }
  bytes_ += buffer_.size();
  buffer_.clear();
  if (::fsync(fd_) != 0) fail(file_, "cannot sync");
  return bytes_;
}

namespace {
// One field of a crossings.csv row, parsed whole (from_chars: no locale, no leading blanks, and the
// whole field must be consumed, so "1.5x" or "" is refused).
template <class Number>
Number parse_field(std::string_view field, const char* column, const std::filesystem::path& file, int line) {
  Number x{};
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), x);
  if (ec != std::errc() || end != field.data() + field.size())
    throw std::runtime_error(fmt::format("{}:{}: column '{}': bad value '{}'", file.string(), line, column, field));
  if constexpr (std::is_floating_point_v<Number>) {
    if (!std::isfinite(x))
      throw std::runtime_error(fmt::format("{}:{}: column '{}': not finite '{}'", file.string(), line, column, field));
  }
  return x;
}
}  // namespace

std::vector<CrossingRecord> read_crossings_csv(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  const auto& columns = layout::crossing_columns();
  const std::string expected_header = fmt::format("{}", fmt::join(columns, ","));
  constexpr std::size_t kFields = 7;  // t, id, species, from, to, y, z
  if (columns.size() != kFields) throw std::logic_error("read_crossings_csv: layout::crossing_columns() changed");

  if (text.empty()) throw std::runtime_error(fmt::format("{}:1: empty file (no header)", file.string()));
  std::vector<CrossingRecord> rows;
  std::size_t pos = 0;
  for (int line = 1; pos < text.size(); ++line) {
    const std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos)
      throw std::runtime_error(fmt::format("{}:{}: last row has no newline (cut while written?)", file.string(), line));
    const std::string_view row(text.data() + pos, eol - pos);
    pos = eol + 1;
    if (line == 1) {
      if (row != expected_header) {
        throw std::runtime_error(fmt::format("{}:1: header '{}', expected '{}'", file.string(), row, expected_header));
      }
      continue;
    }
    std::array<std::string_view, kFields> field;
    std::size_t n = 0, start = 0;
    for (;;) {
      const std::size_t comma = row.find(',', start);
      const std::size_t stop = comma == std::string_view::npos ? row.size() : comma;
      if (n < kFields) field[n] = row.substr(start, stop - start);
      ++n;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (n != kFields)
      throw std::runtime_error(fmt::format("{}:{}: {} fields, expected {}", file.string(), line, n, kFields));
    CrossingRecord r;
    r.t = parse_field<double>(field[0], columns[0].c_str(), file, line);
    r.id = parse_field<std::uint32_t>(field[1], columns[1].c_str(), file, line);
    if (field[2] == layout::species_name(0)) {
      r.species = 0;
    } else if (field[2] == layout::species_name(1)) {
      r.species = 1;
    } else {
      throw std::runtime_error(fmt::format("{}:{}: unknown species '{}' (expected '{}' or '{}')", file.string(), line,
                                           field[2], layout::species_name(0), layout::species_name(1)));
    }
    r.from = parse_field<int>(field[3], columns[3].c_str(), file, line);
    r.to = parse_field<int>(field[4], columns[4].c_str(), file, line);
    if (r.from < 1 || r.to < 1 || r.from == r.to) {
      throw std::runtime_error(
          fmt::format("{}:{}: compartments from {} to {} (1-based, distinct)", file.string(), line, r.from, r.to));
    }
    r.y = parse_field<double>(field[5], columns[5].c_str(), file, line);
    r.z = parse_field<double>(field[6], columns[6].c_str(), file, line);
    rows.push_back(r);
  }
  return rows;
}

void write_md_snapshot(const std::filesystem::path& file, const md::Simulation& sim) {
  std::vector<std::uint32_t> by_id(sim.size());
  for (std::uint32_t i = 0; i < sim.size(); ++i) by_id[sim.original_index(i)] = i;
  const auto& grid = sim.grid();
  const auto pbc = [&](int a) { return grid.periodic(a) ? 'T' : 'F'; };
  // Extended XYZ (layout::kSnapshotColumns): the count, the frame line, one line per sphere.
  std::string text =
      fmt::format("{}\nLattice=\"{:.17g} 0 0 0 {:.17g} 0 0 0 {:.17g}\" Properties={} Time={:.17g} pbc=\"{} {} {}\"\n",
                  sim.size(), grid.extent(0), grid.extent(1), grid.extent(2), layout::snapshot_properties(), sim.time(),
                  pbc(0), pbc(1), pbc(2));
  const double radius = sim.setup().radius;
  for (std::uint32_t id = 0; id < by_id.size(); ++id) {
    const std::uint32_t i = by_id[id];
    const md::Kinematics k = sim.state(i);
    text += fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {}\n",
                        layout::kSpeciesLabels.at(static_cast<std::size_t>(sim.species(i))), k.x, k.y, k.z, k.vx, k.vy,
                        k.vz, radius, sim.mass(i), id);
  }
  write_file_atomic(file, text);
}

std::vector<ProfileRow> profile_rows(const md::ProfileAccumulator& p, double area) {
  std::vector<ProfileRow> rows;
  rows.reserve(static_cast<std::size_t>(2 * p.K) * p.bins());
  for (int c = 0; c < p.K; ++c) {
    for (int s = 0; s < 2; ++s) {
      for (std::size_t b = 0; b < p.bins(); ++b) {
        rows.push_back({c + 1, s, static_cast<double>(b) * p.dz, static_cast<double>(b + 1) * p.dz,
                        p.density(b, c, s, area), p.temperature(b, c, s),
                        p.count[md::ProfileAccumulator::index(b, p.K, c, s)]});
      }
    }
  }
  return rows;
}

void write_profiles_csv(const std::filesystem::path& file, const md::ProfileAccumulator& p, double area) {
  std::string text = header(layout::profile_columns());
  for (const auto& r : profile_rows(p, area)) {
    text += fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", r.compartment,
                        layout::species_name(r.species), r.z_lo, r.z_hi, r.n, r.T, r.count);
  }
  write_file_atomic(file, text);
}

std::vector<analysis::WindowNoiseRow> run_window_noise(const std::filesystem::path& dir, const std::vector<double>& dts,
                                                       analysis::WindowNoiseParams* params) {
  ConfigSource src;
  src.file = dir / layout::kConfig.name;
  const Config cfg = load_config(src);
  const CountSeries counts = read_counts_csv(dir / layout::kCounts.name, cfg.cell.K);
  analysis::WindowNoiseParams p;
  p.K = cfg.cell.K;
  p.cyclic = cfg.cell.cyclic;
  p.t_skip = cfg.run.t_skip;
  // A run stopped early has crossings only up to its last sample.
  p.t_end = counts.t.empty() ? cfg.run.t_end : std::min(cfg.run.t_end, counts.t.back());
  p.dts = dts;
  p.f_c = cfg.analysis.f_c;
  if (params != nullptr) *params = p;
  std::vector<CrossingRecord> rows;
  try {
    rows = read_crossings_csv(dir / layout::kCrossings.name);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  std::vector<analysis::WindowCrossing> crossings;
  crossings.reserve(rows.size());
  for (const CrossingRecord& r : rows) crossings.push_back({r.t, r.species, r.from - 1, r.to - 1});
  try {
    return analysis::measure_window_noise(crossings, counts, p);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fmt::format("{}: {}", dir.string(), e.what()));
  }
}

}  // namespace granclock
