#include "io/Plot.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>

#include "io/ConfigFile.hpp"
#include "io/OutputLayout.hpp"

namespace granclock {

namespace {

const char* colour(int k) {
  static const char* c[] = {"black", "red", "blue", "dark-green", "orange", "violet", "brown", "gray40"};
  return c[k % 8];
}

std::string panel(const std::string& data, const std::string& prefix, int K, const std::string& ylabel, bool xlabel) {
  // Columns: 1 = t, then Nl_1..Nl_K (2..K+1), Nh_1..Nh_K (K+2..2K+1).
  const int first = prefix == "Nl" ? 2 : K + 2;
  std::string s = fmt::format("set ylabel '{}'\n", ylabel);
  s += xlabel ? "set xlabel 'time t [sqrt(r/g)]'\nset format x '%g'\n" : "unset xlabel\nset format x ''\n";
  s += "plot ";
  for (int k = 0; k < K; ++k) {
    s += fmt::format("{}'{}' using 1:{} with lines lw 1.5 lc rgb '{}' title 'compartment {}'", k ? ", \\\n     " : "",
                     data, first + k, colour(k), k + 1);
  }
  return s + "\n";
}

}  // namespace

void run_gnuplot(const std::filesystem::path& script) {
  const auto dir = script.parent_path().empty() ? std::filesystem::path(".") : script.parent_path();
  const auto err = dir / (script.filename().string() + ".log");
  const std::string cmd =
      fmt::format("cd '{}' && gnuplot '{}' 2> '{}'", dir.string(), script.filename().string(), err.filename().string());
  if (std::system(cmd.c_str()) != 0) {
    std::string log;
    try {
      log = read_file(err);
    } catch (...) {
    }
    throw std::runtime_error(
        fmt::format("gnuplot failed on '{}' (is gnuplot-nox installed?): {}", script.string(), log));
  }
  std::filesystem::remove(err);
}

void plot_counts(const std::filesystem::path& dir, const std::string& title, int K) {
  plot_counts_file(dir, layout::kCounts.name, std::filesystem::path(layout::kPlotScript.name).stem().string(), title,
                   K);
}

void plot_counts_file(const std::filesystem::path& dir, const std::string& data, const std::string& stem,
                      const std::string& title, int K) {
  std::string body = "set datafile separator ','\nset key outside right top\nset grid\nset lmargin 10\n";
  std::string quoted;  // gnuplot double-quoted string: escape backslashes and quotes
  for (char ch : title) quoted += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  body += "set multiplot layout 2,1 title \"" + quoted + "\" noenhanced\n";
  body += panel(data, "Nl", K, "light N_{l,s}", false);
  body += panel(data, "Nh", K, "heavy N_{h,s}", true);
  body += "unset multiplot\n";
  std::string script = "# Paper Fig. 3 style: number of light (top) and heavy (bottom) spheres per compartment.\n";
  script += fmt::format("set terminal pngcairo size 1200,800 font 'Sans,11'\nset output '{}.png'\n", stem);
  script += body;
  script +=
      fmt::format("set terminal svg size 1200,800 font 'Sans,11' background rgb 'white'\nset output '{}.svg'\n", stem);
  script += body;
  const auto path = dir / (stem + ".gp");
  write_file_atomic(path, script);
  run_gnuplot(path);
}

}  // namespace granclock
