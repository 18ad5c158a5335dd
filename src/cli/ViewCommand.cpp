// granclock view RUN_DIR: the run's snapshots as one self-contained 3-D viewer page
// (render/ViewerPage: three.js inlined, positions packed as uint16 in one base64 blob).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>

#include "cli/Commands.hpp"
#include "render/ViewerPage.hpp"

namespace granclock::cli {

namespace {

struct ViewArgs {
  std::string run_dir;
  std::string out;  // empty: RUN_DIR/view.html
  render::ViewerOptions options;
};

void view_command(const ViewArgs& a) {
  const std::filesystem::path out =
      a.out.empty() ? std::filesystem::path(a.run_dir) / "view.html" : std::filesystem::path(a.out);
  const auto info = render::write_viewer_page(a.run_dir, out, a.options);
  fmt::print("wrote {}: {} frames (of {} snapshots), {} spheres; positions {} bytes ({} bytes base64), page {} bytes\n",
             info.page.string(), info.frames, info.snapshots, info.spheres, info.data_bytes, info.base64_bytes,
             info.page_bytes);
  fmt::print("packing: {}\n", info.packing);
}

}  // namespace

void register_view_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view", "write a self-contained 3-D viewer page (three.js inlined) of an MD run's snapshots and counts");
  auto a = std::make_shared<ViewArgs>();
  cmd->add_option("run_dir", a->run_dir, "MD run directory (config.toml, snapshots/, counts.csv)")->required();
  cmd->add_option("--out", a->out, "the page to write (default RUN_DIR/view.html)");
  cmd->add_option("--max-frames", a->options.max_frames, "at most this many frames, evenly spaced (default 400)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--every", a->options.every, "keep every K-th snapshot before --max-frames (default 1)")
      ->check(CLI::Range(1, 1000000));
  cmd->callback([a] { view_command(*a); });
}

}  // namespace granclock::cli
