// SPDX-License-Identifier: BSD-3-Clause
// The one reader of the project's `key = value` input files (DEM cases, sweep files, demo cases):
// comments, blank lines, a UTF-8 byte-order mark, duplicate keys, and the value checks, each
// error naming file, line, key and value the same way in every program. Header-only and internal
// (not installed): the programs share it, the library does not need it.
#ifndef GRAINPACK_COMMON_KEYVALUE_HPP
#define GRAINPACK_COMMON_KEYVALUE_HPP

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainpack::kv {

inline std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// One `key = value` line, with what its errors must say.
struct Field {
  std::string file;
  int line = 0;
  std::string key, value;

  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(file + ":" + std::to_string(line) + ": " + key + " = '" + value + "': " + why);
  }
  double number(const std::string& s) const {
    double v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
      fail(s == value ? std::string("not a finite number") : "'" + s + "' is not a finite number");
    return v;
  }
  double number() const { return number(value); }
  double positive() const {
    const double v = number();
    if (!(v > 0)) fail("must be > 0");
    return v;
  }
  double nonneg() const {
    const double v = number();
    if (!(v >= 0)) fail("must be >= 0");
    return v;
  }
  long integer(long lo, long hi) const {
    long v = 0;
    const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || ec != std::errc() || p != value.data() + value.size()) fail("not an integer");
    if (v < lo || v > hi) fail("must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    return v;
  }
  // true | false, and their spellings yes | no, 1 | 0: the same in every file.
  bool boolean() const {
    if (value == "true" || value == "yes" || value == "1") return true;
    if (value == "false" || value == "no" || value == "0") return false;
    fail("must be true or false");
  }
  std::vector<double> list() const {
    std::vector<double> out;
    std::istringstream ls(value);
    std::string tok;
    while (ls >> tok) out.push_back(number(tok));
    if (out.empty()) fail("needs at least one number");
    return out;
  }
  template <std::size_t N>
  std::array<double, N> numbers() const {
    const std::vector<double> v = list();
    if (v.size() != N) fail("expected " + std::to_string(N) + " numbers, found " + std::to_string(v.size()));
    std::array<double, N> out{};
    for (std::size_t k = 0; k < N; ++k) out[k] = v[k];
    return out;
  }
};

// The file's fields in order. Errors: a line that is not `key = value`, an empty key, a key given
// twice (naming the line of the first) unless it is one of `repeatable` (a list given line by line).
inline std::vector<Field> read_fields(const std::string& text, const std::string& file,
                                      const std::vector<std::string>& repeatable = {}) {
  std::vector<Field> out;
  std::map<std::string, int> seen;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (line == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);  // UTF-8 byte-order mark
    const auto h = raw.find('#');
    const std::string body = trim(h == std::string::npos ? raw : raw.substr(0, h));
    if (body.empty()) continue;
    const auto eq = body.find('=');
    if (eq == std::string::npos)
      throw std::runtime_error(file + ":" + std::to_string(line) + ": expected 'key = value', got '" + body + "'");
    Field f{file, line, trim(body.substr(0, eq)), trim(body.substr(eq + 1))};
    if (f.key.empty()) f.fail("empty key");
    const bool listed = std::find(repeatable.begin(), repeatable.end(), f.key) != repeatable.end();
    if (const auto [it, fresh] = seen.emplace(f.key, line); !fresh && !listed)
      f.fail("key given twice (first on line " + std::to_string(it->second) + ")");
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace grainpack::kv

#endif  // GRAINPACK_COMMON_KEYVALUE_HPP
