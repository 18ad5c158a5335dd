#pragma once
// Helpers that build KeySpec entries from pointers to members, so each key is one line of data.
#include <cmath>
#include <cstdint>

#include "core/ConfigKeys.hpp"

namespace granclock::keys {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
};
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline Range closed(double lo, double hi) {
  return {lo, hi, false, false};
}
inline Range positive(double hi = kInf) {
  return {0.0, hi, true, false};
}
inline Range non_negative(double hi = kInf) {
  return {0.0, hi, false, false};
}

inline KeySpec base(std::string name, ValueType type, std::string unit, std::string doc, Range r) {
  KeySpec k;
  k.name = std::move(name);
  k.type = type;
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  k.min = r.min;
  k.max = r.max;
  k.min_open = r.min_open;
  k.max_open = r.max_open;
  return k;
}

template <class Section, class Field>
KeySpec real(std::string name, Section Config::*sec, Field Section::*field, std::string unit, std::string doc,
             Range r) {
  KeySpec k = base(std::move(name), ValueType::Real, std::move(unit), std::move(doc), r);
  k.set = [sec, field](Config& c, const ConfigValue& v) { (c.*sec).*field = std::get<double>(v); };
  k.get = [sec, field](const Config& c) { return ConfigValue{(c.*sec).*field}; };
  return k;
}

template <class Section, class Field>
KeySpec integer(std::string name, Section Config::*sec, Field Section::*field, std::string unit, std::string doc,
                Range r) {
  KeySpec k = base(std::move(name), ValueType::Int, std::move(unit), std::move(doc), r);
  k.set = [sec, field](Config& c, const ConfigValue& v) {
    (c.*sec).*field = static_cast<Field>(std::get<std::int64_t>(v));
  };
  k.get = [sec, field](const Config& c) { return ConfigValue{static_cast<std::int64_t>((c.*sec).*field)}; };
  return k;
}

template <class Section>
KeySpec boolean(std::string name, Section Config::*sec, bool Section::*field, std::string doc) {
  KeySpec k = base(std::move(name), ValueType::Bool, "", std::move(doc), {});
  k.set = [sec, field](Config& c, const ConfigValue& v) { (c.*sec).*field = std::get<bool>(v); };
  k.get = [sec, field](const Config& c) { return ConfigValue{(c.*sec).*field}; };
  return k;
}

// A string key that maps onto an enum through parallel lists of names and values.
template <class Section, class Enum>
KeySpec choice(std::string name, Section Config::*sec, Enum Section::*field, std::string doc,
               const std::vector<std::string>& names, std::vector<Enum> values) {
  KeySpec k = base(std::move(name), ValueType::String, "", std::move(doc), {});
  k.choices = names;
  k.set = [sec, field, names, values](Config& c, const ConfigValue& v) {
    const auto& s = std::get<std::string>(v);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == s) (c.*sec).*field = values[i];
  };
  k.get = [sec, field, names, values](const Config& c) {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (values[i] == (c.*sec).*field) return ConfigValue{names[i]};
    return ConfigValue{std::string{}};
  };
  return k;
}

// A free string key (a file path; "" for none).
template <class Section>
KeySpec path(std::string name, Section Config::*sec, std::string Section::*field, std::string doc) {
  KeySpec k = base(std::move(name), ValueType::String, "", std::move(doc), {});
  k.set = [sec, field](Config& c, const ConfigValue& v) { (c.*sec).*field = std::get<std::string>(v); };
  k.get = [sec, field](const Config& c) { return ConfigValue{(c.*sec).*field}; };
  return k;
}

}  // namespace granclock::keys
