// Parameter specifications: each module declares the keys of its scene section once (name, type,
// default, unit, one-line doc, constraint). The scene parser validates against these lists and
// `blast scene-help` / the README tables are generated from the same lists, so the three can
// never disagree. scene_sections() is the registry of every section, in file order.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace blast {

enum class ParamType {
  real,        ///< a floating-point number (integers are accepted)
  integer,     ///< a whole number
  boolean,     ///< true / false
  string,      ///< text, optionally restricted to ParamSpec::allowed
  real_array,  ///< exactly ParamSpec::length real numbers
  real_list,   ///< any number of real numbers
  string_list, ///< any number of strings (read by the section's own reader, e.g. the study's)
  value_list,  ///< any number of TOML values of one scene key's type (a study's [[axis]])
};

/// One end of an admissible interval: value < x (or <=).
struct Bound {
  double value = 0.0;
  bool inclusive = false;
};

/// A range constraint on a number (applied to every element of an array), plus an optional rule
/// in words that the section's reader checks itself (e.g. "x_min < x_max").
struct Constraint {
  std::optional<Bound> lower, upper;
  std::string rule;  ///< checked by the reader, shown in the docs

  [[nodiscard]] bool admits(double value) const;  ///< false for NaN
  [[nodiscard]] bool has_range() const { return lower || upper; }
  /// "> 0", ">= 1", "in (0, 1]", followed by the rule; empty if none.
  [[nodiscard]] std::string text() const;
  /// The range alone, as used in error messages ("must be > 0").
  [[nodiscard]] std::string range_text() const;
};

Constraint greater_than(double v, std::string rule = {});
Constraint at_least(double v, std::string rule = {});
Constraint in_range(Bound lower, Bound upper, std::string rule = {});
Constraint rule_only(std::string rule);

/// `default_text` values that are not TOML literals.
inline constexpr const char* k_required = "required";  ///< the key must be given
inline constexpr const char* k_unset = "unset";        ///< optional, no value unless given

struct ParamSpec {
  std::string key;
  ParamType type = ParamType::real;
  std::size_t length = 0;    ///< element count for ParamType::real_array
  std::string default_text;  ///< a TOML literal ("0.8", "\"hllc\"", "[]"), k_required or k_unset
  std::string unit;          ///< "length [m]", "pressure [Pa]", "-" for dimensionless numbers
  std::string doc;           ///< one line
  std::vector<std::string> allowed;  ///< admissible strings; empty = any string
  Constraint constraint;
  /// Only for these values of the section's selector key (e.g. the region shape); empty = always.
  std::vector<std::string> only_for;

  [[nodiscard]] bool required() const { return default_text == k_required; }
  [[nodiscard]] bool unset_by_default() const { return default_text == k_unset; }
  /// "real", "integer", "real[2]", "real list", ...
  [[nodiscard]] std::string type_name() const;
  /// What the parser says a value must be: "a real number", "an array of 2 real numbers", ...
  [[nodiscard]] std::string expected_text() const;
};

/// Short-hands for writing parameter lists; `only_for` restricts a key to selector values.
using Words = std::vector<std::string>;
ParamSpec real_param(std::string key, std::string default_text, std::string unit, std::string doc,
                     Constraint constraint = {}, Words only_for = {});
ParamSpec integer_param(std::string key, std::string default_text, std::string unit,
                        std::string doc, Constraint constraint = {});
ParamSpec boolean_param(std::string key, std::string default_text, std::string doc);
ParamSpec string_param(std::string key, std::string default_text, std::string doc,
                       Words allowed = {}, Constraint constraint = {});
ParamSpec real_array_param(std::string key, std::size_t length, std::string default_text,
                           std::string unit, std::string doc, Constraint constraint = {},
                           Words only_for = {});
ParamSpec real_list_param(std::string key, std::string default_text, std::string unit,
                          std::string doc, Constraint constraint = {});
ParamSpec string_list_param(std::string key, std::string default_text, std::string doc,
                            Words allowed = {});
ParamSpec value_list_param(std::string key, std::string default_text, std::string doc);

struct SectionSpec {
  std::string name;  ///< the TOML table name: [name], or [[name]] for arrays of tables
  std::string doc;
  bool is_array_of_tables = false;
  std::vector<ParamSpec> params;
  /// For sections whose keys depend on a kind (e.g. [[region]] shape): the key selecting it.
  std::string selector;

  [[nodiscard]] const ParamSpec* find(std::string_view key) const;
  /// "[name]" or "[[name]]"
  [[nodiscard]] std::string header() const;
};

/// Every scene section, in the order a scene file lists them (and the docs show them).
const std::vector<SectionSpec>& scene_sections();
/// The section called `name`, or nullptr.
const SectionSpec* find_section(std::string_view name);

/// The shortest text that reads back as exactly `value` ("0.1", "1e-05", "2"); no ".0" added.
std::string format_real(double value);

/// The candidate closest to `word` by edit distance, if it is close enough to be a likely typo.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

}  // namespace blast
