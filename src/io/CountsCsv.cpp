#include "io/CountsCsv.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "io/ConfigFile.hpp"
#include "io/OutputLayout.hpp"

namespace granclock {

std::string counts_csv_text(const CountSeries& c) {
  std::string out;
  const auto cols = layout::counts_columns(c.K);
  for (std::size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + cols[i];
  out += '\n';
  auto num = [](double x) { return std::isnan(x) ? std::string("nan") : fmt::format("{}", x); };
  for (std::size_t i = 0; i < c.size(); ++i) {
    out += num(c.t[i]);
    for (const auto* v : {&c.Nl[i], &c.Nh[i], &c.T[i]})
      for (double x : *v) out += "," + num(x);
    out += '\n';
  }
  return out;
}

void write_counts_csv(const CountSeries& c, const std::filesystem::path& file) {
  write_file_atomic(file, counts_csv_text(c));
}

CountSeries read_counts_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("cannot read '{}'", file.string()));
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(fmt::format("'{}' is empty", file.string()));
  std::size_t ncols = 1;
  for (char ch : line) ncols += ch == ',';
  if (ncols < 4 || (ncols - 1) % 3 != 0)
    throw std::runtime_error(fmt::format("'{}': header has {} columns, expected 1 + 3K", file.string(), ncols));
  CountSeries c;
  c.K = static_cast<int>((ncols - 1) / 3);
  if (line != fmt::format("{}", fmt::join(layout::counts_columns(c.K), ",")))
    throw std::runtime_error(fmt::format("'{}': unexpected header '{}'", file.string(), line));
  std::vector<double> row(ncols);
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (line.empty()) continue;
    std::size_t pos = 0, col = 0;
    while (col < ncols) {
      std::size_t end = line.find(',', pos);
      if (end == std::string::npos) end = line.size();
      std::string_view cell(line.data() + pos, end - pos);
      double x = 0;
      if (cell == "nan") {
        x = std::numeric_limits<double>::quiet_NaN();
      } else {
        auto [p, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
        if (ec != std::errc() || p != cell.data() + cell.size())
          throw std::runtime_error(fmt::format("{}:{}: bad number '{}'", file.string(), lineno, cell));
      }
      row[col++] = x;
      pos = end + 1;
      if (end == line.size()) break;
    }
    if (col != ncols) throw std::runtime_error(fmt::format("{}:{}: expected {} values", file.string(), lineno, ncols));
    const auto K = static_cast<std::size_t>(c.K);
    c.push(row[0], {row.begin() + 1, row.begin() + 1 + K}, {row.begin() + 1 + K, row.begin() + 1 + 2 * K},
           {row.begin() + 1 + 2 * K, row.end()});
  }
  return c;
}

}  // namespace granclock
