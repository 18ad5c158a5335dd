#include "sweep/RunStore.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <stdexcept>

#include "io/ConfigFile.hpp"
#include "io/OutputLayout.hpp"

namespace granclock::sweep {

namespace fs = std::filesystem;

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Pending:
      return "pending";
    case RunStatus::Complete:
      return "complete";
    case RunStatus::Failed:
      return "failed";
  }
  return "?";
}

RunStore::RunStore(const fs::path& sweep_dir) : dir_(fs::absolute(sweep_dir).lexically_normal()) {}

fs::path RunStore::run_dir(const SweepRun& run) const {
  return dir_ / files::kRuns / run.id;
}

fs::path RunStore::summary_file(const SweepRun& run) const {
  return run_dir(run) / files::kOut / layout::kSummary.name;
}

namespace {

std::optional<nlohmann::json> read_marker(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    auto j = nlohmann::json::parse(in);
    if (j.is_object()) return j;
  } catch (const nlohmann::json::exception&) {
  }
  return std::nullopt;  // truncated by a crash: treated as absent
}

void fsync_path(const fs::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return;  // best effort: durability, not correctness, depends on it
  ::fsync(fd);
  ::close(fd);
}

// Like write_file_atomic, but the data reach the disk before the rename and the rename before
// returning, so that a marker seen after a power cut is a whole one.
void write_durable(const fs::path& file, const std::string& text) {
  auto tmp = file;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot write '{}': {}", tmp.string(), std::strerror(errno)));
  const auto n = ::write(fd, text.data(), text.size());
  const bool ok = n == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) throw std::runtime_error(fmt::format("error writing '{}'", tmp.string()));
  fs::rename(tmp, file);
  fsync_path(file.parent_path(), O_RDONLY | O_DIRECTORY);
}

nlohmann::json run_json(const SweepRun& run) {
  return {{"id", run.id}, {"index", run.index}, {"point", run.point}, {"replica", run.replica}, {"seed", run.seed}};
}

}  // namespace

RunStatus RunStore::status(const SweepRun& run) const {
  const auto d = run_dir(run);
  if (const auto c = read_marker(d / files::kComplete); c && c->value("id", "") == run.id) return RunStatus::Complete;
  if (fs::exists(d / files::kFailed)) return RunStatus::Failed;
  return RunStatus::Pending;
}

std::optional<nlohmann::json> RunStore::failure(const SweepRun& run) const {
  return read_marker(run_dir(run) / files::kFailed);
}

std::optional<nlohmann::json> RunStore::completion(const SweepRun& run) const {
  return read_marker(run_dir(run) / files::kComplete);
}

void RunStore::write_manifest(const SweepPlan& plan, const std::vector<SweepRun>& runs) const {
  fs::create_directories(dir_ / files::kRuns);
  write_file_atomic(dir_ / files::kPlanCopy, plan.text);
  std::string csv = "index,point,replica,id";
  for (const auto& a : plan.axes) csv.append(",").append(csv_field(a.key));
  csv += ",seed\n";
  for (const auto& r : runs) {
    csv += fmt::format("{},{},{},{}", r.index, r.point, r.replica, r.id);
    for (const auto& v : r.axis_values) csv.append(",").append(csv_field(value_text(v)));
    csv += fmt::format(",{}\n", r.seed);
  }
  write_file_atomic(dir_ / files::kManifest, csv);
}

RunClaim RunClaim::try_claim(const fs::path& run_dir) {
  fs::create_directories(run_dir);
  const auto lock = (run_dir / files::kLock).string();
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot open '{}': {}", lock, std::strerror(errno)));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK) return {};
    throw std::runtime_error(fmt::format("cannot lock '{}': {}", lock, std::strerror(err)));
  }
  return RunClaim(fd);
}

RunClaim::RunClaim(RunClaim&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

RunClaim& RunClaim::operator=(RunClaim&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RunClaim::~RunClaim() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "?";
  return buf;
}

void append_history(const fs::path& run_dir, const std::string& event, const std::string& details) {
  const auto line = fmt::format("{} {} host={} {}\n", utc_now(), event, host_name(), details);
  const auto file = (run_dir / files::kHistory).string();
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot open '{}': {}", file, std::strerror(errno)));
  const auto n = ::write(fd, line.data(), line.size());
  ::close(fd);
  if (n != static_cast<ssize_t>(line.size())) throw std::runtime_error(fmt::format("cannot write '{}'", file));
}

std::string last_history_line(const fs::path& run_dir) {
  std::ifstream in(run_dir / files::kHistory);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

void prepare_attempt(const fs::path& run_dir, const SweepRun& run, bool keep_outputs) {
  fs::create_directories(run_dir);
  const auto config = run_dir / layout::kConfig.name;
  if (fs::exists(config)) {
    if (read_file(config) != run.config_text) {
      throw std::runtime_error(
          fmt::format("'{}' holds a different configuration than run {} (id collision or edited by hand); move it away",
                      config.string(), run.id));
    }
  }
  if (!keep_outputs) fs::remove_all(run_dir / files::kOut);
  for (const char* f : {files::kComplete, files::kFailed, "complete.json.tmp", "failed.json.tmp"})
    fs::remove(run_dir / f);
  if (!fs::exists(config)) write_file_atomic(config, run.config_text);
  fs::create_directories(run_dir / files::kOut);
}

void mark_complete(const fs::path& run_dir, const SweepRun& run, const nlohmann::json& details) {
  // The model's outputs first: after a crash, a marker must never point at lost results.
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(run_dir / files::kOut, ec))
    if (e.is_regular_file()) fsync_path(e.path(), O_RDONLY);
  fsync_path(run_dir / files::kOut, O_RDONLY | O_DIRECTORY);
  auto j = run_json(run);
  j.update(details);
  write_durable(run_dir / files::kComplete, j.dump(2) + "\n");
}

void mark_failed(const fs::path& run_dir, const SweepRun& run, const nlohmann::json& details) {
  auto j = run_json(run);
  j.update(details);
  write_file_atomic(run_dir / files::kFailed, j.dump(2) + "\n");
}

std::string tail_lines(const fs::path& file, int n) {
  std::ifstream in(file);
  if (!in) return {};
  std::deque<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    lines.push_back(line);
    if (static_cast<int>(lines.size()) > n) lines.pop_front();
  }
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

}  // namespace granclock::sweep
