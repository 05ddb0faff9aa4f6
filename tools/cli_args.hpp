// SPDX-License-Identifier: BSD-3-Clause
// Minimal strict option parsing for the command-line tools: --key value pairs and flags.
#ifndef GRAINPACK_TOOLS_CLI_ARGS_HPP
#define GRAINPACK_TOOLS_CLI_ARGS_HPP

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainpack::tools {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // Parses argv[first..]; 'flags' take no value, every other --key takes one; positionals kept.
  Args(int argc, char** argv, int first, std::set<std::string> known,
       std::set<std::string> flags = {}) {
    for (int i = first; i < argc; ++i) {
      std::string a = argv[i];
      if (a == "--help" || a == "-h") {
        help_ = true;
        continue;
      }
      if (a.rfind("--", 0) != 0) {
        positional_.push_back(a);
        continue;
      }
      const std::string key = a.substr(2);
      if (!known.count(key) && !flags.count(key)) throw UsageError("unknown option " + a);
      if (flags.count(key)) {
        values_.insert_or_assign(key, std::string(1, '1'));  // (not = "1": GCC 12 -Wrestrict false positive)
        continue;
      }
      if (i + 1 >= argc) throw UsageError("option " + a + " needs a value");
      values_[key] = argv[++i];
    }
  }
  bool help() const { return help_; }
  bool has(const std::string& k) const { return values_.count(k) != 0; }
  const std::vector<std::string>& positional() const { return positional_; }
  std::string str(const std::string& k, const std::string& def = {}) const {
    auto it = values_.find(k);
    return it == values_.end() ? def : it->second;
  }
  double num(const std::string& k) const {
    auto it = values_.find(k);
    if (it == values_.end()) throw UsageError("missing required option --" + k);
    return parse(k, it->second);
  }
  double num(const std::string& k, double def) const { return has(k) ? num(k) : def; }

  static double parse(const std::string& k, const std::string& s) {
    double v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
      throw UsageError("option --" + k + ": '" + s + "' is not a finite number");
    return v;
  }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace grainpack::tools

#endif  // GRAINPACK_TOOLS_CLI_ARGS_HPP
