#include "io/MdOutputs.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "io/ConfigFile.hpp"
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

void write_profiles_csv(const std::filesystem::path& file, const md::ProfileAccumulator& p, double area) {
  std::string text = header(layout::profile_columns());
  for (int c = 0; c < p.K; ++c) {
    for (int s = 0; s < 2; ++s) {
      for (std::size_t b = 0; b < p.bins(); ++b) {
        text += fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", c + 1, layout::species_name(s),
                            static_cast<double>(b) * p.dz, static_cast<double>(b + 1) * p.dz, p.density(b, c, s, area),
                            p.temperature(b, c, s), p.count[md::ProfileAccumulator::index(b, p.K, c, s)]);
      }
    }
  }
  write_file_atomic(file, text);
}

}  // namespace granclock
