#include "render/XyzSnapshot.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "io/OutputLayout.hpp"

namespace granclock::render {

namespace {

// Errors name the source and the 1-based line, as a compiler does, so the line can be opened.
class Failure {
 public:
  explicit Failure(const std::string& source) : source_(source) {}
  [[noreturn]] void at(std::size_t line, const std::string& what) const {
    throw std::runtime_error(fmt::format("snapshot {}, line {}: {}", source_, line, what));
  }

 private:
  const std::string& source_;
};

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

bool is_blank(std::string_view line) {
  return split_fields(line).empty();
}

// The whole field must be the number (std::from_chars: exact, no locale).
template <class Number>
std::optional<Number> to_number(std::string_view s) {
  Number v{};
  const auto* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc{} || ptr != end || s.empty()) return std::nullopt;
  return v;
}

// The frame line: key=value pairs, a value either "quoted" or up to the next blank.
std::map<std::string, std::string, std::less<>> frame_keys(std::string_view line, const Failure& fail) {
  std::map<std::string, std::string, std::less<>> keys;
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t key_start = i;
    while (i < line.size() && line[i] != '=' && !is_space(line[i])) ++i;
    const std::string key(line.substr(key_start, i - key_start));
    if (i == line.size() || line[i] != '=') fail.at(2, fmt::format("'{}' is not of the form key=value", key));
    ++i;
    std::string value;
    if (i < line.size() && line[i] == '"') {
      const auto close = line.find('"', i + 1);
      if (close == std::string_view::npos) fail.at(2, fmt::format("the value of {} has no closing quote", key));
      value = line.substr(i + 1, close - i - 1);
      i = close + 1;
    } else {
      const std::size_t value_start = i;
      while (i < line.size() && !is_space(line[i])) ++i;
      value = line.substr(value_start, i - value_start);
    }
    keys[key] = value;
  }
  return keys;
}

const std::string& required_key(const std::map<std::string, std::string, std::less<>>& keys, const char* name,
                                const Failure& fail) {
  const auto it = keys.find(name);
  if (it == keys.end()) fail.at(2, fmt::format("the frame line has no {}=", name));
  return it->second;
}

// Where each property of the layout starts on a sphere line, and how many fields a line has.
struct ColumnMap {
  std::map<std::string, std::size_t, std::less<>> first;
  std::size_t fields = 0;
};

ColumnMap column_map(const std::string& properties, const Failure& fail) {
  std::vector<std::string> parts;
  std::istringstream in(properties);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  if (parts.empty() || parts.size() % 3 != 0)
    fail.at(2, fmt::format("Properties={} is not a list of name:type:columns", properties));
  ColumnMap map;
  std::map<std::string, std::pair<char, int>, std::less<>> declared;
  for (std::size_t p = 0; p < parts.size(); p += 3) {
    const auto columns = to_number<int>(parts[p + 2]);
    if (parts[p + 1].size() != 1 || !columns || *columns < 1)
      fail.at(2, fmt::format("Properties: '{}:{}:{}' is not name:type:columns", parts[p], parts[p + 1], parts[p + 2]));
    map.first[parts[p]] = map.fields;
    declared[parts[p]] = {parts[p + 1][0], *columns};
    map.fields += static_cast<std::size_t>(*columns);
  }
  for (const auto& c : layout::kSnapshotColumns) {
    const auto it = declared.find(c.name);
    if (it == declared.end()) fail.at(2, fmt::format("Properties has no column '{}'", c.name));
    if (it->second != std::pair{c.type, c.columns}) {
      fail.at(2, fmt::format("Properties declares {} as {}:{}, the layout as {}:{}", c.name, it->second.first,
                             it->second.second, c.type, c.columns));
    }
  }
  return map;
}

SnapshotSphere parse_sphere(std::string_view line, std::size_t line_no, const ColumnMap& columns, const Failure& fail) {
  const auto fields = split_fields(line);
  if (fields.size() != columns.fields) {
    fail.at(line_no, fmt::format("{} fields, the Properties declare {}", fields.size(), columns.fields));
  }
  const auto real = [&](const char* name, std::size_t k) {
    const std::string_view f = fields[columns.first.find(name)->second + k];
    const auto v = to_number<double>(f);
    if (!v) fail.at(line_no, fmt::format("{} is not a number: '{}'", name, f));
    return *v;
  };
  SnapshotSphere s;
  const std::string_view label = fields[columns.first.find("species")->second];
  const auto& labels = layout::kSpeciesLabels;
  s.species = -1;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    if (label == labels[k]) s.species = static_cast<int>(k);
  }
  if (s.species < 0) {
    fail.at(line_no, fmt::format("unknown species label '{}' (known: {})", label, fmt::join(labels, ", ")));
  }
  for (std::size_t a = 0; a < 3; ++a) {
    s.position[a] = real("pos", a);
    s.velocity[a] = real("velo", a);
  }
  s.radius = real("radius", 0);
  s.mass = real("mass", 0);
  const std::string_view id = fields[columns.first.find("id")->second];
  const auto v = to_number<std::int64_t>(id);
  if (!v) fail.at(line_no, fmt::format("id is not an integer: '{}'", id));
  s.id = *v;
  return s;
}

}  // namespace

XyzSnapshot parse_xyz_snapshot(std::string_view text, const std::string& source) {
  const Failure fail(source);
  const auto lines = split_lines(text);
  if (lines.empty()) fail.at(1, "empty: no sphere count");
  const auto count_fields = split_fields(lines[0]);
  const auto count = count_fields.size() == 1 ? to_number<std::size_t>(count_fields[0]) : std::nullopt;
  if (!count) fail.at(1, fmt::format("not a sphere count: '{}'", lines[0]));
  if (lines.size() < 2) fail.at(2, "missing: the file ends after the count");

  const auto keys = frame_keys(lines[1], fail);
  XyzSnapshot snap;
  const auto lattice = split_fields(required_key(keys, "Lattice", fail));
  if (lattice.size() != 9) fail.at(2, fmt::format("Lattice has {} numbers, not 9", lattice.size()));
  for (std::size_t k = 0; k < 9; ++k) {
    const auto v = to_number<double>(lattice[k]);
    if (!v) fail.at(2, fmt::format("Lattice: not a number: '{}'", lattice[k]));
    if (k % 4 == 0) {
      snap.box[k / 4] = *v;
    } else if (*v != 0.0) {
      fail.at(2, "Lattice is not diagonal (the cell is a box)");
    }
  }
  const ColumnMap columns = column_map(required_key(keys, "Properties", fail), fail);
  const std::string& time = required_key(keys, "Time", fail);
  const auto t = to_number<double>(time);
  if (!t) fail.at(2, fmt::format("Time is not a number: '{}'", time));
  snap.time = *t;
  const auto pbc = split_fields(required_key(keys, "pbc", fail));
  if (pbc.size() != 3) fail.at(2, fmt::format("pbc has {} entries, not 3", pbc.size()));
  for (std::size_t a = 0; a < 3; ++a) {
    if (pbc[a] != "T" && pbc[a] != "F") fail.at(2, fmt::format("pbc entry '{}' is neither T nor F", pbc[a]));
    snap.pbc[a] = pbc[a] == "T";
  }

  snap.spheres.reserve(*count);
  for (std::size_t i = 0; i < *count; ++i) {
    const std::size_t line_no = i + 3;
    if (line_no > lines.size()) {
      fail.at(line_no, fmt::format("missing: the count says {} spheres, the file has {} sphere lines", *count, i));
    }
    snap.spheres.push_back(parse_sphere(lines[line_no - 1], line_no, columns, fail));
  }
  for (std::size_t l = *count + 2; l < lines.size(); ++l) {
    if (!is_blank(lines[l])) fail.at(l + 1, fmt::format("more sphere lines than the count, {}", *count));
  }
  return snap;
}

XyzSnapshot read_xyz_snapshot(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("snapshot {}: cannot open", file.string()));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw std::runtime_error(fmt::format("snapshot {}: read error", file.string()));
  return parse_xyz_snapshot(text, file.string());
}

}  // namespace granclock::render
