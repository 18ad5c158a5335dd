// The configuration parser under mutated input (rapidcheck): valid TOML documents (the resolved
// default configuration and small hand-written files) are truncated, retyped, duplicated, given
// huge or non-finite numbers, bad bytes, byte flips, line edits and deep nesting. Whatever the
// document, apply_toml_text and load_config either load a Config that is in range and round-trips
// through resolved_toml, or throw ConfigError whose message names a key or the line of the syntax
// error. Nothing else may escape.
#include <gtest/gtest.h>

#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "ScratchDir.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <typeinfo>
#include <vector>

#include "core/KeyBuilders.hpp"
#include "io/ConfigFile.hpp"

namespace granclock {
namespace {

// Cases per property: enough to reach the rare mutations, small enough for a quick unit test.
// RC_PARAMS="max_success=N" overrides it.
constexpr int kCasesPerProperty = 2000;

// A mutated document and how it was made (shown when a property fails).
struct Document {
  std::string text;
  std::string mutation;
};

std::string escaped(const std::string& bytes) {
  std::string out;
  for (const char ch : bytes) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n\n";  // keep the lines visible
    } else if (c == '\\') {
      out += "\\\\";
    } else if (c < 0x20 || c >= 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

std::ostream& operator<<(std::ostream& os, const Document& d) {
  return os << d.mutation << ", " << d.text.size() << " bytes:\n" << escaped(d.text);
}

// ---------------------------------------------------------------------------------------------
// Valid documents the mutations start from.

const std::vector<std::string>& valid_documents() {
  static const std::vector<std::string> documents = [] {
    Config varied;
    varied.gas.N0 = 800;
    varied.drive.v_prime = 0.1 + 0.2;  // no short decimal
    varied.flux.law = FluxLawKind::Eggers;
    varied.cell.cyclic = false;
    varied.md.check_every = 1000;
    varied.md.geometry = MdGeometry::Periodic;
    return std::vector<std::string>{
        resolved_toml(Config{}),
        resolved_toml(varied),
        "[gas]\nphi_h = 0.3\nN0 = 800\n[flux]\nlaw = \"eggers\"\n[cell]\ncyclic = false\n",
        "# a comment\n[drive]\nv_prime = 0.7  # inline comment\n\n[flux]\nnoise_K = 2.8\n",
        "gas.phi_h = 0.25\nrun.seed = 42\n",  // dotted keys, no headers
        "md = { g = 0.0, t_c = 0.0 }\n[run]\nt_end = 1000\ndt_sample = 10\nt_skip = 100\n",
        "[run]\nt_end = 1_000_000.0\nseed = 0x2A\n[analysis]\nf_c = 5e-1\n",
        "[sweep]\naxes = [\"gas.phi_h\"]\nvalues = [[0.1, 0.2]]\n[gas]\ne = 1\n",  // an ignored section
        "[flux]\nlaw = 'paper'\nintegrator = \"\"\"adaptive\"\"\"\n[md]\ncheck_every = 9000000000000000000\n",
    };
  }();
  return documents;
}

rc::Gen<std::string> valid_document() {
  return rc::gen::elementOf(valid_documents());
}

// ---------------------------------------------------------------------------------------------
// Line-level view of a document.

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (;;) {
    const auto nl = text.find('\n', start);
    if (nl == std::string::npos) {
      lines.push_back(text.substr(start));
      return lines;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i) text += (i ? "\n" : "") + lines[i];
  return text;
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool is_header(const std::string& line) {
  return trimmed(line).starts_with('[');
}

// "gas" of "[gas]" or "[[gas]]".
std::string table_name(const std::string& header) {
  const auto t = trimmed(header);
  const auto begin = t.find_first_not_of('[');
  return t.substr(begin, t.find(']') - begin);
}

// Lines of the form `key = value`.
std::vector<std::size_t> assignment_lines(const std::vector<std::string>& lines) {
  std::vector<std::size_t> found;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto t = trimmed(lines[i]);
    if (!t.empty() && t[0] != '#' && t[0] != '[' && t.find('=') != std::string::npos) found.push_back(i);
  }
  return found;
}

std::vector<std::size_t> header_lines(const std::vector<std::string>& lines) {
  std::vector<std::size_t> found;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (is_header(lines[i])) found.push_back(i);
  return found;
}

std::string with_value(const std::string& line, const std::string& value) {
  return line.substr(0, line.find('=') + 1) + " " + value;
}

std::size_t index_below(std::size_t n) {
  return *rc::gen::inRange<std::size_t>(0, n);
}

// One assignment of a valid document, its value replaced by one drawn from `values`.
Document value_replaced(const std::string& what, const rc::Gen<std::string>& values) {
  const auto text = *valid_document();
  auto lines = lines_of(text);
  const auto assignments = assignment_lines(lines);
  const auto line = assignments[index_below(assignments.size())];
  const auto value = *values;
  lines[line] = with_value(lines[line], value);
  return {joined(lines), what + " '" + value.substr(0, 40) + "' on line " + std::to_string(line + 1)};
}

// ---------------------------------------------------------------------------------------------
// The mutations.

rc::Gen<Document> truncated() {
  return rc::gen::exec([] {
    const auto text = *valid_document();
    const auto keep = index_below(text.size() + 1);
    return Document{text.substr(0, keep), "truncated to " + std::to_string(keep) + " bytes"};
  });
}

rc::Gen<std::string> wrong_type_value() {
  return rc::gen::element<std::string>(
      "\"text\"", "\"\"", "'0.5'", "\"3\"", "\"true\"", "\"PAPER\"", "\"rk5\"", "\"paper \"", R"("pa\u0000per")",
      R"("pa\nper")", R"("pa\tper")", R"("\u00e9t\u00e9")", R"("\U0001F600")", R"("\u007f")", "true", "false", "1", "0",
      "-1", "0.5", "3.0", "3.5", "1e3", "[]", "[1, 2]", "[\"a\", 1]", "[[1], [2.0]]", "[true]", "{}", "{ a = 1 }",
      "{ a = { b = true } }", "{ law = \"paper\" }", "1979-05-27", "1979-05-27T07:32:00Z",
      "1979-05-27T00:32:00.999999-07:00", "1979-05-27T07:32:00", "07:32:00", "\"\"\"multi\nline\"\"\"",
      "'''literal\\n'''");
}

rc::Gen<Document> wrong_type() {
  return rc::gen::exec([] { return value_replaced("value replaced by", wrong_type_value()); });
}

rc::Gen<Document> duplicated_key_or_table() {
  return rc::gen::exec([] {
    const auto text = *valid_document();
    auto lines = lines_of(text);
    const auto assignments = assignment_lines(lines);
    const auto headers = header_lines(lines);
    const int mode = *rc::gen::inRange(0, headers.empty() ? 2 : 6);
    switch (mode) {
      case 0: {  // the same key again, right after (same table), same value
        const auto i = assignments[index_below(assignments.size())];
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i) + 1, lines[i]);
        return Document{joined(lines), "key of line " + std::to_string(i + 1) + " repeated"};
      }
      case 1: {  // the same key again with another value
        const auto i = assignments[index_below(assignments.size())];
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i) + 1, with_value(lines[i], *wrong_type_value()));
        return Document{joined(lines), "key of line " + std::to_string(i + 1) + " repeated with another value"};
      }
      case 2: {  // a header again at the end, possibly with a key of its own
        const auto h = headers[index_below(headers.size())];
        lines.push_back(lines[h]);
        if (*rc::gen::arbitrary<bool>()) lines.push_back(lines[assignments[index_below(assignments.size())]]);
        return Document{joined(lines), "header of line " + std::to_string(h + 1) + " repeated at the end"};
      }
      case 3: {  // a whole section again
        const auto h = index_below(headers.size());
        const auto end = h + 1 < headers.size() ? headers[h + 1] : lines.size();
        std::vector<std::string> block(lines.begin() + static_cast<std::ptrdiff_t>(headers[h]),
                                       lines.begin() + static_cast<std::ptrdiff_t>(end));
        lines.insert(lines.end(), block.begin(), block.end());
        return Document{joined(lines), "section of line " + std::to_string(headers[h] + 1) + " repeated"};
      }
      case 4: {  // a key of a section redefined as a table, or a dotted key into a defined table
        const auto i = assignments[index_below(assignments.size())];
        const auto key = trimmed(lines[i].substr(0, lines[i].find('=')));
        const auto h = headers[index_below(headers.size())];
        const auto name = table_name(lines[h]);
        lines.push_back(*rc::gen::arbitrary<bool>() ? "[" + name + "." + key + "]" : name + "." + key + " = 1");
        return Document{joined(lines), "'" + name + "." + key + "' redefined"};
      }
      default: {  // a section as an array of tables, or a dotted key at the root before its header
        const auto h = headers[index_below(headers.size())];
        const auto name = table_name(lines[h]);
        if (*rc::gen::arbitrary<bool>()) {
          lines.push_back("[[" + name + "]]");
        } else {
          lines.insert(lines.begin(), name + ".x = 1");
        }
        return Document{joined(lines), "section '" + name + "' defined twice"};
      }
    }
  });
}

rc::Gen<std::string> long_digit_string() {
  return rc::gen::exec([] {
    std::string s = *rc::gen::element<std::string>("", "-", "+");
    const auto digits = 20 + index_below(400);
    s += static_cast<char>('1' + index_below(9));
    for (std::size_t i = 1; i < digits; ++i) s += static_cast<char>('0' + index_below(10));
    switch (*rc::gen::inRange(0, 4)) {
      case 0:
        break;  // an integer
      case 1:
        s += ".5";
        break;
      case 2:
        s += "e" + std::to_string(*rc::gen::inRange(-999, 999));
        break;
      default:
        s = "0." + std::string(digits, '0') + "1";
    }
    return s;
  });
}

rc::Gen<std::string> huge_number() {
  return rc::gen::oneOf(
      rc::gen::element<std::string>(
          "1e308", "1.7976931348623157e308", "1.7976931348623159e308", "1e309", "1e400", "-1e400", "1e-400", "4.9e-324",
          "2.2250738585072014e-308", "9223372036854775807", "9223372036854775808", "-9223372036854775808",
          "-9223372036854775809", "18446744073709551615", "18446744073709551616", "9.2233720368547758e18", "9.3e18",
          "-9.3e18", "1e19", "9e18", "9000000000000000001", "9007199254740993", "9007199254740992.0", "2147483647",
          "2147483648", "-2147483649", "4294967296", "100000001", "1e8", "1e300", "-1e300", "0x7FFFFFFFFFFFFFFF",
          "0xFFFFFFFFFFFFFFFF", "0o1777777777777777777777",
          "0b1111111111111111111111111111111111111111111111111111111111111111", "-0.0", "+0.0", "-0", "1e1000000"),
      long_digit_string());
}

rc::Gen<Document> huge_numbers() {
  return rc::gen::exec([] { return value_replaced("value replaced by", huge_number()); });
}

// "section.key" of an assignment line below a [section] header.
std::string key_name(const std::vector<std::string>& lines, std::size_t line) {
  std::string section;
  for (std::size_t i = line; i-- > 0;) {
    if (is_header(lines[i])) {
      section = table_name(lines[i]) + ".";
      break;
    }
  }
  return section + trimmed(lines[line].substr(0, lines[line].find('=')));
}

std::string real_text(double x) {
  return format_value(ConfigValue{x});
}

// Values on and just past a key's bounds, as TOML literals.
std::vector<std::string> values_at_bounds(const KeySpec& spec) {
  std::vector<std::string> values;
  switch (spec.type) {
    case ValueType::Bool:
      return {"true", "false", "1", "\"true\""};
    case ValueType::String:
      for (const auto& c : spec.choices) values.insert(values.end(), {"\"" + c + "\"", "\"" + c + "x\"", c});
      return values;
    case ValueType::Int:
      for (const double bound : {spec.min, spec.max}) {
        const auto i = static_cast<std::int64_t>(bound);  // every integer key has int64 bounds
        values.insert(values.end(),
                      {std::to_string(i), std::to_string(i - 1), std::to_string(i + 1), real_text(bound),
                       real_text(std::nextafter(bound, -keys::kInf)), real_text(std::nextafter(bound, keys::kInf))});
      }
      return values;
    case ValueType::Real:
      for (const double bound : {spec.min, spec.max}) {
        if (std::isinf(bound)) {
          values.insert(values.end(), {real_text(bound), real_text(std::copysign(1.7976931348623157e308, bound))});
          continue;
        }
        values.insert(values.end(), {real_text(bound), real_text(std::nextafter(bound, -keys::kInf)),
                                     real_text(std::nextafter(bound, keys::kInf))});
        if (bound == std::floor(bound) && std::abs(bound) < 1e18)
          values.push_back(std::to_string(static_cast<std::int64_t>(bound)));
      }
      return values;
  }
  return values;
}

rc::Gen<Document> values_at_range_bounds() {
  return rc::gen::exec([] {
    // The resolved documents: every key under its [section].
    auto lines = lines_of(valid_documents()[index_below(2)]);
    const auto assignments = assignment_lines(lines);
    const auto line = assignments[index_below(assignments.size())];
    const auto name = key_name(lines, line);
    const KeySpec* spec = find_key(name);
    RC_ASSERT(spec != nullptr);
    const auto value = *rc::gen::elementOf(values_at_bounds(*spec));
    lines[line] = with_value(lines[line], value);
    return Document{joined(lines), name + " = " + value + " (allowed: " + spec->range_text() + ")"};
  });
}

rc::Gen<Document> non_finite_numbers() {
  return rc::gen::exec([] {
    return value_replaced("value replaced by",
                          rc::gen::element<std::string>("nan", "+nan", "-nan", "inf", "+inf", "-inf", "NaN", "Inf",
                                                        "infinity", "nan(0x1)", "-inf.0", "inf_"));
  });
}

rc::Gen<Document> bad_bytes_inserted() {
  return rc::gen::exec([] {
    auto text = *valid_document();
    const auto count = 1 + index_below(3);
    std::string where;
    for (std::size_t n = 0; n < count; ++n) {
      const auto bytes =
          *rc::gen::element<std::string>(std::string(1, '\0'), std::string("a\0b", 3), "\x80", "\xbf", "\xc0\x80",
                                         "\xc3", "\xe2\x82", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xf8\x88\x80\x80\x80",
                                         "\xff", "\xfe\xff", "\xef\xbb\xbf", "\r", "\x7f", "\x1b", "\t", "\x01");
      // Half of them just inside a quoted string, where the scanner takes (almost) any byte.
      std::size_t at = index_below(text.size() + 1);
      if (*rc::gen::arbitrary<bool>()) {
        const auto quote = text.find('"', at);
        if (quote != std::string::npos) at = quote + 1;
      }
      text.insert(at, bytes);
      where += (n ? ", " : "") + std::to_string(at);
    }
    return Document{text, "bad bytes inserted at " + where};
  });
}

rc::Gen<Document> bytes_flipped() {
  return rc::gen::exec([] {
    auto text = *valid_document();  // none is empty
    const auto count = 1 + index_below(8);
    std::string where;
    for (std::size_t n = 0; n < count; ++n) {
      const auto at = index_below(text.size());
      switch (*rc::gen::inRange(0, 3)) {
        case 0:
          text[at] = static_cast<char>(text[at] ^ (1 << *rc::gen::inRange(0, 8)));
          break;
        case 1:
          text[at] = static_cast<char>(*rc::gen::inRange(0, 256));
          break;
        default:
          text[at] = *rc::gen::elementOf(std::string("[]{}=\"'#.,\n\\ +-_0e"));
      }
      where += (n ? ", " : "") + std::to_string(at);
    }
    return Document{text, "bytes flipped at " + where};
  });
}

rc::Gen<Document> lines_edited() {
  return rc::gen::exec([] {
    auto lines = lines_of(*valid_document());
    const auto count = 1 + index_below(4);
    std::string how;
    for (std::size_t n = 0; n < count && !lines.empty(); ++n) {
      const auto i = index_below(lines.size());
      const auto j = index_below(lines.size());
      switch (*rc::gen::inRange(0, 4)) {
        case 0:
          lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
          how += "deleted line " + std::to_string(i + 1) + "; ";
          break;
        case 1:
          lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(j), lines[i]);
          how += "line " + std::to_string(i + 1) + " copied before " + std::to_string(j + 1) + "; ";
          break;
        case 2:
          std::swap(lines[i], lines[j]);
          how += "lines " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " swapped; ";
          break;
        default:
          if (i + 1 < lines.size()) {
            lines[i] += lines[i + 1];
            lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i) + 1);
            how += "lines " + std::to_string(i + 1) + " and " + std::to_string(i + 2) + " joined; ";
          }
      }
    }
    return Document{joined(lines), how};
  });
}

rc::Gen<Document> deeply_nested() {
  return rc::gen::exec([] {
    // Past toml++'s limit of nested values (256) and, for headers and dotted keys, which have
    // none, a few thousand levels of tables.
    const int kind = *rc::gen::inRange(0, 5);
    const auto depth = 1 + index_below(kind < 3 ? 400 : 3000);
    std::string nested;
    switch (kind) {
      case 0:  // [[[...]]]
        nested = std::string(depth, '[') + "1" + std::string(depth, ']');
        break;
      case 1:  // { a = { a = ... } }
        for (std::size_t i = 0; i < depth; ++i) nested += "{ a = ";
        nested += "true";
        for (std::size_t i = 0; i < depth; ++i) nested += " }";
        break;
      case 2:  // [{ a = [{ a = ... }] }]
        for (std::size_t i = 0; i < depth; ++i) nested += "[{ a = ";
        nested += "0.5";
        for (std::size_t i = 0; i < depth; ++i) nested += " }]";
        break;
      default: {  // [gas.a.a.a...] or gas.a.a.a... = 1
        const auto section = *rc::gen::element<std::string>("gas", "md", "sweep", "deep");
        std::string path = section;
        for (std::size_t i = 0; i < depth; ++i) path += ".a";
        auto lines = lines_of(*valid_document());
        const auto at = index_below(lines.size() + 1);
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at),
                     kind == 3 ? "[" + path + "]\nx = 1" : path + " = 1");
        return Document{joined(lines), (kind == 3 ? "header " : "dotted key ") + section + ".a" + " * " +
                                           std::to_string(depth) + " at line " + std::to_string(at + 1)};
      }
    }
    auto document = value_replaced("value replaced by", rc::gen::just(nested));
    document.mutation += " (depth " + std::to_string(depth) + ")";
    return document;
  });
}

// A mutated document mutated again, one to three times.
rc::Gen<Document> mutated_again(const rc::Gen<Document>& first) {
  return rc::gen::exec([first] {
    auto document = *first;
    std::vector<std::string> lines;
    const auto count = 1 + index_below(3);
    for (std::size_t n = 0; n < count; ++n) {
      const auto text = document.text;
      switch (*rc::gen::inRange(0, 4)) {
        case 0: {
          const auto keep = index_below(text.size() + 1);
          document.text = text.substr(0, keep);
          document.mutation += "; truncated to " + std::to_string(keep);
          break;
        }
        case 1: {
          if (text.empty()) break;
          const auto at = index_below(text.size());
          document.text[at] = static_cast<char>(*rc::gen::inRange(0, 256));
          document.mutation += "; byte " + std::to_string(at) + " replaced";
          break;
        }
        case 2: {
          lines = lines_of(text);
          const auto i = index_below(lines.size());
          lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(index_below(lines.size() + 1)), lines[i]);
          document.text = joined(lines);
          document.mutation += "; line " + std::to_string(i + 1) + " copied";
          break;
        }
        default: {
          lines = lines_of(text);
          const auto assignments = assignment_lines(lines);
          if (assignments.empty()) break;
          const auto i = assignments[index_below(assignments.size())];
          const auto value = *rc::gen::oneOf(wrong_type_value(), huge_number());
          lines[i] = with_value(lines[i], value);
          document.text = joined(lines);
          document.mutation += "; line " + std::to_string(i + 1) + " = " + value.substr(0, 40);
        }
      }
    }
    return document;
  });
}

rc::Gen<Document> any_mutation() {
  return rc::gen::oneOf(truncated(), wrong_type(), duplicated_key_or_table(), huge_numbers(), values_at_range_bounds(),
                        non_finite_numbers(), bad_bytes_inserted(), bytes_flipped(), lines_edited(), deeply_nested());
}

// ---------------------------------------------------------------------------------------------
// What must hold for every document.

// What a load gave: the resolved configuration, or the message of a ConfigError, or what escaped.
struct Outcome {
  std::optional<std::string> resolved;
  std::optional<Config> config;
  std::string config_error;
  std::string other_exception;  // empty when none escaped
};

template <class Load>
Outcome outcome_of(Load&& load) {
  Outcome o;
  try {
    o.config = load();
    o.resolved = resolved_toml(*o.config);
  } catch (const ConfigError& e) {
    o.config_error = e.what();
  } catch (const std::exception& e) {
    o.other_exception = std::string(typeid(e).name()) + ": " + e.what();
  } catch (...) {
    o.other_exception = "an exception not derived from std::exception";
  }
  return o;
}

const std::vector<std::string> kIgnored = {"sweep"};

Outcome outcome_of_text(const std::string& text, const std::string& origin) {
  return outcome_of([&] {
    Config c;
    apply_toml_text(c, text, origin, kIgnored);
    validate(c);
    return c;
  });
}

// The file load_config reads, in a directory of this process removed at exit.
const std::filesystem::path& scratch_file() {
  struct Scratch {
    std::filesystem::path dir = test::fresh_scratch_dir("config_fuzz");
    std::filesystem::path file = dir / "fuzz.toml";
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  return scratch.file;
}

Outcome outcome_of_file(const std::string& text) {
  {
    // Removed, not truncated: ext4 flushes a file truncated and written again when it is closed.
    std::filesystem::remove(scratch_file());
    std::ofstream out(scratch_file(), std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  return outcome_of([] {
    ConfigSource src;
    src.file = scratch_file();
    src.ignored_sections = kIgnored;
    return load_config(src);
  });
}

// Well-formed UTF-8: no stray continuation byte, no overlong form, no surrogate, nothing past U+10FFFF.
bool is_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    std::uint32_t cp = n == 1 ? c : c & (0x7fu >> n);
    for (std::size_t k = 1; k < n; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc >> 6) != 0x2) return false;
      cp = (cp << 6) | (cc & 0x3fu);
    }
    static constexpr std::uint32_t kLeast[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kLeast[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += n;
  }
  return true;
}

bool is_digits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// Empty when the message is one a user can act on: it names a known key (type, range or cross-key
// check), the unknown key or section, or the line and column of a TOML syntax error. It must
// be printable text, whole (a NUL would cut what() short: the message must end as it should).
std::string message_problem(const std::string& message, const std::string& origin, const std::string& text) {
  for (const char ch : message) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) return "a control character in the message";
  }
  if (!is_utf8(message)) return "the message is not UTF-8";
  if (message.starts_with(origin + ":")) {
    const auto rest = message.substr(origin.size() + 1);
    const auto syntax = rest.find(": TOML syntax error: ");
    if (syntax != std::string::npos) {
      const auto where = rest.substr(0, syntax);
      const auto colon = where.find(':');
      if (colon == std::string::npos || !is_digits(where.substr(0, colon)) || !is_digits(where.substr(colon + 1)))
        return "a syntax error without line:column";
      const auto line = std::stoul(where.substr(0, colon));
      const auto lines = lines_of(text).size();
      if (line < 1 || line > lines)
        return "the syntax error's line " + std::to_string(line) + " is not in the document";
      if (rest.size() == syntax + 21) return "a syntax error without description";
      return "";
    }
    if (rest.starts_with(" unknown config key '") && rest.ends_with("' (see docs/CONFIG.md)") && rest.size() > 21 + 22)
      return "";
    if (rest.starts_with(" '") && rest.ends_with("' must be a [section] (keys live in sections, see docs/CONFIG.md)"))
      return "";
  }
  const auto at = message.find("config key '");
  if (at != std::string::npos) {
    const auto begin = at + 12;
    const auto end = message.find('\'', begin);
    if (end == std::string::npos || !find_key(message.substr(begin, end - begin)))
      return "'config key' names no known key";
    if (!message.ends_with(")") && !message.ends_with("1e8")) return "a message cut short";  // 1e8: samples
    return "";
  }
  return "names no key and no line";
}

// Empty when every value of a loaded configuration is of its key's type and within the key's
// range as documented (range_text: an infinite bound is open).
std::string value_problem(const Config& cfg) {
  for (const auto& spec : config_keys()) {
    const ConfigValue v = spec.get(cfg);
    std::string bad = spec.name + " = " + format_value(v) + " outside " + spec.range_text();
    switch (spec.type) {
      case ValueType::Bool:
        if (!std::holds_alternative<bool>(v)) return bad;
        break;
      case ValueType::String:
        if (!std::holds_alternative<std::string>(v)) return bad;
        if (!spec.choices.empty() &&  // a key without choices (a file path) takes any text
            std::find(spec.choices.begin(), spec.choices.end(), std::get<std::string>(v)) == spec.choices.end())
          return bad;
        break;
      case ValueType::Int: {
        if (!std::holds_alternative<std::int64_t>(v)) return bad;
        const auto x = static_cast<long double>(std::get<std::int64_t>(v));  // exact for every int64
        if (x < static_cast<long double>(spec.min) || x > static_cast<long double>(spec.max)) return bad;
        break;
      }
      case ValueType::Real: {
        if (!std::holds_alternative<double>(v)) return bad;
        const double x = std::get<double>(v);
        const bool min_open = spec.min_open || std::isinf(spec.min);
        const bool max_open = spec.max_open || std::isinf(spec.max);
        if (!(min_open ? x > spec.min : x >= spec.min) || !(max_open ? x < spec.max : x <= spec.max)) return bad;
        break;
      }
    }
  }
  return "";
}

void check_document(const Document& d) {
  const auto origin = scratch_file().string();
  const std::clock_t started = std::clock();  // CPU time: a busy machine does not make it longer
  const Outcome from_text = outcome_of_text(d.text, origin);
  const Outcome from_file = outcome_of_file(d.text);
  const double seconds = static_cast<double>(std::clock() - started) / CLOCKS_PER_SEC;
  RC_TAG(from_text.resolved ? "loads" : "ConfigError");

  if (!from_text.other_exception.empty()) RC_FAIL("apply_toml_text let escape " + from_text.other_exception);
  if (!from_file.other_exception.empty()) RC_FAIL("load_config let escape " + from_file.other_exception);
  // Documents are at most a few kB: a parse takes microseconds, a second is a hang.
  if (seconds > 2.0) RC_FAIL("loading took " + std::to_string(seconds) + " s");
  if (from_text.resolved != from_file.resolved || from_text.config_error != from_file.config_error) {
    RC_FAIL("apply_toml_text and load_config disagree: '" + from_text.config_error + "' vs '" + from_file.config_error +
            "'");
  }

  if (!from_text.resolved) {
    const auto problem = message_problem(from_text.config_error, origin, d.text);
    if (!problem.empty()) RC_FAIL(problem + ": " + escaped(from_text.config_error));
    return;
  }
  const auto problem = value_problem(*from_text.config);
  if (!problem.empty()) RC_FAIL("loaded a value out of its range: " + problem);
  // The resolved text loads again to itself.
  const Outcome again = outcome_of_text(*from_text.resolved, "resolved.toml");
  if (!again.resolved)
    RC_FAIL("the resolved configuration does not load: " + again.config_error + again.other_exception);
  RC_ASSERT(*again.resolved == *from_text.resolved);
}

// Runs a property kCasesPerProperty times (RC_PARAMS may say otherwise), as RC_GTEST_PROP does.
template <class Property>
void check_property(Property&& property) {
  auto params = rc::detail::configuration().testParams;
  const char* env = std::getenv("RC_PARAMS");
  if (!env || std::string(env).find("max_success") == std::string::npos) params.maxSuccess = kCasesPerProperty;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  rc::detail::TestMetadata metadata;
  metadata.id = std::string(info->test_suite_name()) + "/" + info->name();
  metadata.description = info->name();
  const auto result =
      rc::detail::checkProperty(rc::detail::toProperty(std::forward<Property>(property)), metadata, params);
  std::ostringstream report;
  rc::detail::printResultMessage(result, report);
  if (result.template is<rc::detail::SuccessResult>()) {
    std::cout << report.str() << "\n";
  } else {
    FAIL() << report.str();
  }
}

void check_generated(const rc::Gen<Document>& documents) {
  check_property([documents] { check_document(*documents); });
}

TEST(ConfigFuzz, ValidDocumentsLoadAndRoundTrip) {
  for (const auto& text : valid_documents()) {
    const Outcome o = outcome_of_text(text, "valid.toml");
    ASSERT_TRUE(o.resolved) << text << "\n" << o.config_error << o.other_exception;
    const Outcome again = outcome_of_text(*o.resolved, "resolved.toml");
    ASSERT_TRUE(again.resolved) << again.config_error;
    EXPECT_EQ(*again.resolved, *o.resolved);
  }
}

// The smallest inputs of what these properties found, kept as plain cases.
TEST(ConfigFuzz, FoundCases) {
  const std::string origin = "found.toml";
  const auto error_of = [&](const std::string& text) {
    const Outcome o = outcome_of_text(text, origin);
    EXPECT_FALSE(o.resolved) << text;
    EXPECT_EQ(o.other_exception, "") << text;
    EXPECT_EQ(message_problem(o.config_error, origin, text), "") << escaped(o.config_error);
    return o.config_error;
  };
  // A control character in a value, a key or near a syntax error was echoed raw: a NUL ended
  // what() early, a newline split the message.
  EXPECT_EQ(error_of("[flux]\nlaw = \"pa\\u0000per\"\n"),
            "config key 'flux.law': a string with a control character (got \"pa\\u0000per\"; allowed: string one of "
            "\"paper\", \"eggers\", \"measured\")");
  EXPECT_NE(error_of("[drive]\nv_prime = \"0.5\\n\"\n").find("(got \"0.5\\n\"; allowed: real (0, inf))"),
            std::string::npos);
  EXPECT_EQ(error_of("[gas]\n\"a\\u0000b\" = 1\n"),
            "found.toml: unknown config key 'gas.a\\u0000b' (see docs/CONFIG.md)");
  EXPECT_EQ(error_of("\"a\\nb\" = 1\n"),
            "found.toml: 'a\\nb' must be a [section] (keys live in sections, see docs/CONFIG.md)");
  EXPECT_NE(error_of("[cell]\ncyclic = f\x01lse\n").find("found.toml:2:"), std::string::npos);
  // Integer bounds compared as doubles: 2^53 + 1 rounded to 2^53 and passed a max of 2^53.
  EXPECT_NE(error_of("[run]\nseed = 9007199254740993\n").find("config key 'run.seed': out of range"),
            std::string::npos);
  EXPECT_NE(error_of("[md]\ncheck_every = 9000000000000000001\n").find("config key 'md.check_every': out of range"),
            std::string::npos);
  EXPECT_TRUE(outcome_of_text("[run]\nseed = 9007199254740992\n", origin).resolved);
  // Before its range check, a huge float for an integer key was cast to int64 (undefined
  // behaviour); an infinite value passed the open bound of "(0, inf)".
  EXPECT_NE(error_of("[md]\ncheck_every = 1e300\n").find("'md.check_every': out of range"), std::string::npos);
  EXPECT_NE(error_of("[cell]\nLx = inf\n").find("'cell.Lx': out of range"), std::string::npos);
}

// A directory opened as a stream that reads nothing, and loaded as an empty file: the defaults.
TEST(ConfigFuzz, DirectoryIsNoConfigFile) {
  ConfigSource src;
  src.file = scratch_file().parent_path();
  try {
    (void)load_config(src);
    ADD_FAILURE() << "a directory loaded as a configuration file";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("a directory"), std::string::npos) << e.what();
  }
}

TEST(ConfigFuzz, Truncated) {
  check_generated(truncated());
}
TEST(ConfigFuzz, ValueOfWrongType) {
  check_generated(wrong_type());
}
TEST(ConfigFuzz, DuplicateKeysAndTables) {
  check_generated(duplicated_key_or_table());
}
TEST(ConfigFuzz, HugeNumbers) {
  check_generated(huge_numbers());
}
TEST(ConfigFuzz, ValuesAtRangeBounds) {
  check_generated(values_at_range_bounds());
}
TEST(ConfigFuzz, NanAndInf) {
  check_generated(non_finite_numbers());
}
TEST(ConfigFuzz, NonUtf8AndNulBytes) {
  check_generated(bad_bytes_inserted());
}
TEST(ConfigFuzz, ByteFlips) {
  check_generated(bytes_flipped());
}
TEST(ConfigFuzz, DeletedAndDuplicatedLines) {
  check_generated(lines_edited());
}
TEST(ConfigFuzz, DeepNesting) {
  check_generated(deeply_nested());
}
TEST(ConfigFuzz, MutationsStacked) {
  check_generated(mutated_again(any_mutation()));
}

}  // namespace
}  // namespace granclock
