#include "io/ConfigFile.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <fstream>
#include <sstream>

namespace granclock {

namespace {

ConfigValue to_value(const toml::node& node, const std::string& name) {
  if (auto b = node.value_exact<bool>()) return *b;
  if (auto i = node.value_exact<std::int64_t>()) return *i;
  if (auto d = node.value_exact<double>()) return *d;
  if (auto s = node.value_exact<std::string>()) return *s;
  throw ConfigError(fmt::format("config key '{}': expected a boolean, number or string (got a {})", name,
                                node.is_array()   ? "array"
                                : node.is_table() ? "table"
                                                  : "date/time"));
}

}  // namespace

void apply_toml_text(Config& cfg, const std::string& text, const std::string& origin,
                     const std::vector<std::string>& ignored_sections) {
  toml::table doc;
  try {
    doc = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError(fmt::format("{}:{}:{}: TOML syntax error: {}", origin, b.line, b.column, e.description()));
  }
  for (const auto& [sec_key, sec_node] : doc) {
    std::string section(sec_key.str());
    if (std::find(ignored_sections.begin(), ignored_sections.end(), section) != ignored_sections.end()) continue;
    const auto* table = sec_node.as_table();
    if (!table) {
      throw ConfigError(
          fmt::format("{}: '{}' must be a [section] (keys live in sections, see docs/CONFIG.md)", origin, section));
    }
    for (const auto& [key, node] : *table) {
      std::string name = section + "." + std::string(key.str());
      const KeySpec* spec = find_key(name);
      if (!spec) throw ConfigError(fmt::format("{}: unknown config key '{}' (see docs/CONFIG.md)", origin, name));
      assign(cfg, *spec, to_value(node, name));
    }
  }
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("cannot read '{}'", file.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Config load_config(const ConfigSource& src) {
  Config cfg;
  if (src.file) apply_toml_text(cfg, read_file(*src.file), src.file->string(), src.ignored_sections);
  for (const auto& o : src.overrides) apply_override(cfg, o);
  validate(cfg);
  return cfg;
}

std::string resolved_toml(const Config& cfg) {
  std::string out =
      "# granclock resolved configuration: every key, defaults included.\n"
      "# Re-run exactly with: granclock <command> config.toml --out DIR\n";
  std::string section;
  for (const auto& k : config_keys()) {
    if (k.section() != section) {
      section = k.section();
      out += fmt::format("\n[{}]\n", section);
    }
    out += fmt::format("{} = {}\n", k.key(), format_value(k.get(cfg)));
  }
  return out;
}

void write_file_atomic(const std::filesystem::path& file, const std::string& text) {
  auto tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", tmp.string()));
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("error writing '{}'", tmp.string()));
  }
  std::filesystem::rename(tmp, file);
}

void write_resolved_config(const Config& cfg, const std::filesystem::path& file) {
  write_file_atomic(file, resolved_toml(cfg));
}

}  // namespace granclock
