#include "io/ConfigFile.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>

namespace granclock {

namespace {

// Text as a message shows it: a control character in a key or a value (a NUL would end what()
// early, a newline would split the message) written as its TOML escape.
std::string printable(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
    } else {
      out += ch;
    }
  }
  return out;
}

bool has_control_character(std::string_view text) {
  return std::any_of(text.begin(), text.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return c < 0x20 || c == 0x7f;
  });
}

ConfigValue to_value(const toml::node& node, const KeySpec& spec) {
  if (auto b = node.value_exact<bool>()) return *b;
  if (auto i = node.value_exact<std::int64_t>()) return *i;
  if (auto d = node.value_exact<double>()) return *d;
  if (auto s = node.value_exact<std::string>()) {
    // No key allows one, and assign() would echo it raw into its message.
    if (has_control_character(*s)) {
      throw ConfigError(fmt::format("config key '{}': a string with a control character (got \"{}\"; allowed: {} {})",
                                    spec.name, printable(*s), spec.type_name(), spec.range_text()));
    }
    return *s;
  }
  throw ConfigError(fmt::format("config key '{}': expected a boolean, number or string (got {}; allowed: {} {})",
                                spec.name,
                                node.is_array()   ? "an array"
                                : node.is_table() ? "a table"
                                                  : "a date/time",
                                spec.type_name(), spec.range_text()));
}

}  // namespace

void apply_toml_text(Config& cfg, const std::string& text, const std::string& origin,
                     const std::vector<std::string>& ignored_sections) {
  toml::table doc;
  try {
    doc = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError(
        fmt::format("{}:{}:{}: TOML syntax error: {}", origin, b.line, b.column, printable(e.description())));
  }
  for (const auto& [sec_key, sec_node] : doc) {
    std::string section(sec_key.str());
    if (std::find(ignored_sections.begin(), ignored_sections.end(), section) != ignored_sections.end()) continue;
    const auto* table = sec_node.as_table();
    if (!table) {
      throw ConfigError(fmt::format("{}: '{}' must be a [section] (keys live in sections, see docs/CONFIG.md)", origin,
                                    printable(section)));
    }
    for (const auto& [key, node] : *table) {
      std::string name = section + "." + std::string(key.str());
      const KeySpec* spec = find_key(name);
      if (!spec) {
        throw ConfigError(fmt::format("{}: unknown config key '{}' (see docs/CONFIG.md)", origin, printable(name)));
      }
      assign(cfg, *spec, to_value(node, *spec));
    }
  }
}

std::string read_file(const std::filesystem::path& file) {
  // A directory opens as a stream that reads nothing: it would load as an empty file.
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw ConfigError(fmt::format("cannot read '{}': a directory", file.string()));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("cannot read '{}'", file.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Config load_config(const ConfigSource& src) {
  Config cfg;
  if (src.file) apply_toml_text(cfg, read_file(*src.file), src.file->string(), src.ignored_sections);
  if (src.text) apply_toml_text(cfg, *src.text, "the configuration text", src.ignored_sections);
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
  // Temporary file, synced, renamed over the old one, directory synced: a kill or a crash at any
  // moment leaves the old file or the new one, never a mix.
  auto tmp = file;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot write '{}': {}", tmp.string(), std::strerror(errno)));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) {
      const int err = errno;
      ::close(fd);
      throw std::runtime_error(fmt::format("error writing '{}': {}", tmp.string(), std::strerror(err)));
    }
    done += static_cast<std::size_t>(w);
  }
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) throw std::runtime_error(fmt::format("cannot sync '{}': {}", tmp.string(), std::strerror(errno)));
  std::filesystem::rename(tmp, file);
  const auto parent = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  const int dir = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir >= 0) {  // the rename itself made durable (best effort: some file systems refuse)
    (void)::fsync(dir);
    ::close(dir);
  }
}

void write_resolved_config(const Config& cfg, const std::filesystem::path& file) {
  write_file_atomic(file, resolved_toml(cfg));
}

}  // namespace granclock
