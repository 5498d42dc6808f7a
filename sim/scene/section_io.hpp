// Reading and writing one scene section against its SectionSpec. Modules that own a section
// (e.g. fvm/fvm_params.cpp) write their reader and writer with these two classes:
//   SectionReader: typed, validated access to the keys of a parsed TOML table; a key that is
//     absent yields the spec's default; every problem (unknown key, wrong type, out of range,
//     missing) is logged as "<file>:<line>: [section] ..." and reading carries on, so that all
//     problems of a scene are reported together.
//   SectionWriter: the resolved section as TOML text, keys in spec order.
#pragma once

#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "scene/param_spec.hpp"

namespace blast {

/// The problems found so far; the parser throws them as one SceneError at the end.
class ProblemLog {
 public:
  void add(std::string message) { problems_.push_back(std::move(message)); }
  [[nodiscard]] bool empty() const { return problems_.empty(); }
  [[nodiscard]] const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Prefix for the source path of values that come from a --set override.
inline constexpr std::string_view k_override_prefix = "--set ";

/// "<file>:<line>" for a node parsed from a file, "--set a.b=c" for one from an override,
/// or just `source_name` if the node has no position.
std::string node_location(const toml::source_region& where, const std::string& source_name);

/// "string", "integer", "real number", "boolean", "array", "table", ...
std::string toml_type_name(const toml::node& node);

class SectionReader {
 public:
  /// `table` is null if the section is absent from the scene. `label` names the section in
  /// messages: "[domain]", "[region.2]". The constructor reports unknown keys and, for sections
  /// with a selector key, reads it and reports keys that do not apply to its value.
  SectionReader(const SectionSpec& spec, const toml::table* table, std::string label,
                std::string source_name, ProblemLog& log);

  double real(std::string_view key);
  std::optional<double> optional_real(std::string_view key);
  std::int64_t integer(std::string_view key);
  int small_integer(std::string_view key);  ///< an integer that must fit an int
  bool boolean(std::string_view key);
  std::string string(std::string_view key);
  std::vector<double> real_list(std::string_view key);
  template <std::size_t N>
  std::array<double, N> real_array(std::string_view key) {
    return to_array<N>(reals(key, false).value_or(std::vector<double>(N, 0.0)));
  }
  template <std::size_t N>
  std::optional<std::array<double, N>> optional_real_array(std::string_view key) {
    auto values = reals(key, true);
    if (!values) return std::nullopt;
    return to_array<N>(*values);
  }

  /// Whether the scene gives the key (and it applies to the selector's value).
  [[nodiscard]] bool given(std::string_view key) const { return lookup(key) != nullptr; }
  /// False once a problem was reported for the key: cross-checks involving it are skipped.
  [[nodiscard]] bool valid(std::string_view key) const { return !failed_.contains(key); }
  /// Whether a shape-specific key applies to this section's selector value.
  [[nodiscard]] bool applies(std::string_view key) const;
  /// The validated selector value ("circle"), empty if it was missing or invalid.
  [[nodiscard]] const std::string& selector_value() const { return selector_; }

  /// Logs "<location of key, or of the section header>: <label> <what>"; marks the key invalid.
  void problem(std::string_view key, const std::string& what);
  /// Logs a problem located at the section header.
  void section_problem(const std::string& what);
  [[nodiscard]] const std::string& label() const { return label_; }
  [[nodiscard]] const SectionSpec& spec() const { return spec_; }

 private:
  const ParamSpec& param(std::string_view key) const;
  const toml::node* lookup(std::string_view key) const;
  /// The node for the key: the scene's value, else the spec default; null if none (logged).
  const toml::node* value_node(const ParamSpec& p, bool optional);
  bool check_range(const ParamSpec& p, const toml::node& node, const std::vector<double>& values);
  std::optional<std::vector<double>> reals(std::string_view key, bool optional);
  template <std::size_t N>
  static std::array<double, N> to_array(const std::vector<double>& v) {
    std::array<double, N> a{};
    for (std::size_t i = 0; i < N && i < v.size(); ++i) a[i] = v[i];
    return a;
  }

  const SectionSpec& spec_;
  const toml::table* table_;
  std::string label_;
  std::string source_name_;
  ProblemLog& log_;
  std::string selector_;
  std::set<std::string, std::less<>> failed_;
  std::map<std::string, toml::table, std::less<>> defaults_;  // parsed default literals
};

class SectionWriter {
 public:
  explicit SectionWriter(const SectionSpec& spec) : spec_(spec) {}
  void real(std::string_view key, double value);
  void integer(std::string_view key, std::int64_t value);
  void boolean(std::string_view key, bool value);
  void string(std::string_view key, std::string_view value);
  void reals(std::string_view key, const std::vector<double>& values);
  template <std::size_t N>
  void reals(std::string_view key, const std::array<double, N>& values) {
    reals(key, std::vector<double>(values.begin(), values.end()));
  }
  /// The section header and every key in spec order; optional keys without a value are listed
  /// as comments, keys of other selector values (shapes) are left out. Throws std::logic_error
  /// if a key that always applies was not written (a writer that forgot a key).
  [[nodiscard]] std::string text() const;

 private:
  void set(std::string_view key, std::string toml_value);
  const SectionSpec& spec_;
  std::map<std::string, std::string, std::less<>> values_;
};

/// The list of strings under `key` of `table` (the reader's table; null if the section is
/// absent): empty when absent, a problem logged at the key when it is not a list of strings,
/// or at the section when `required` and absent. (ParamType::string_list keys are read so.)
std::vector<std::string> read_string_list(const toml::table* table, SectionReader& in,
                                          std::string_view key, bool required);

/// A TOML basic string literal with escapes: "a \"b\"".
std::string toml_quote(std::string_view text);
/// A TOML float literal that reads back as exactly `value`: "1.0", "0.1", "1e-05".
std::string toml_real(double value);

}  // namespace blast
