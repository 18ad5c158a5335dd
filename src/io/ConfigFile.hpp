#pragma once
// Reading a run's configuration: an optional TOML file, then --set overrides, then validation.
// Writing the resolved configuration (every key, defaults included) as config.toml.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/ConfigKeys.hpp"

namespace granclock {

struct ConfigSource {
  std::optional<std::filesystem::path> file;  // TOML file; none = MODEL.md defaults
  std::optional<std::string> text;            // or a TOML document itself (e.g. a resolved config.toml)
  std::vector<std::string> overrides;         // "section.key=value", applied after the file
  std::vector<std::string> ignored_sections;  // sections read by someone else (e.g. "sweep")
};

// Throws ConfigError (unknown key, wrong type, out of range, unreadable file).
[[nodiscard]] Config load_config(const ConfigSource& src);
// Applies the keys of a TOML document (text) onto cfg, without final validation.
void apply_toml_text(Config& cfg, const std::string& text, const std::string& origin,
                     const std::vector<std::string>& ignored_sections = {});

[[nodiscard]] std::string resolved_toml(const Config& cfg);  // every key, grouped by section
void write_resolved_config(const Config& cfg, const std::filesystem::path& file);

// Writes text to file atomically (temporary name, then rename).
void write_file_atomic(const std::filesystem::path& file, const std::string& text);
[[nodiscard]] std::string read_file(const std::filesystem::path& file);

}  // namespace granclock
