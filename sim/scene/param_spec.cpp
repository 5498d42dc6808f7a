// Parameter specifications: constraint texts, type names, look-ups and the did-you-mean helper.
// The section lists themselves live with their owners (scene_sections.cpp, fvm/fvm_params.cpp).
#include "scene/param_spec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace blast {

bool Constraint::admits(double value) const {
  if (std::isnan(value)) return false;
  if (lower && !(lower->inclusive ? value >= lower->value : value > lower->value)) return false;
  if (upper && !(upper->inclusive ? value <= upper->value : value < upper->value)) return false;
  return true;
}

std::string Constraint::range_text() const {
  if (lower && upper) {
    return "in " + std::string(lower->inclusive ? "[" : "(") + format_real(lower->value) + ", " +
           format_real(upper->value) + (upper->inclusive ? "]" : ")");
  }
  if (lower) return (lower->inclusive ? ">= " : "> ") + format_real(lower->value);
  if (upper) return (upper->inclusive ? "<= " : "< ") + format_real(upper->value);
  return {};
}

std::string Constraint::text() const {
  std::string range = range_text();
  if (range.empty()) return rule;
  if (rule.empty()) return range;
  return range + ", " + rule;
}

Constraint greater_than(double v, std::string rule) {
  return Constraint{Bound{v, false}, std::nullopt, std::move(rule)};
}
Constraint at_least(double v, std::string rule) {
  return Constraint{Bound{v, true}, std::nullopt, std::move(rule)};
}
Constraint in_range(Bound lower, Bound upper, std::string rule) {
  return Constraint{lower, upper, std::move(rule)};
}
Constraint rule_only(std::string rule) {
  return Constraint{std::nullopt, std::nullopt, rule};
}

namespace {
ParamSpec make_param(std::string key, ParamType type, std::string default_text, std::string unit,
                     std::string doc, Constraint constraint) {
  ParamSpec p;
  p.key = std::move(key);
  p.type = type;
  p.default_text = std::move(default_text);
  p.unit = std::move(unit);
  p.doc = std::move(doc);
  p.constraint = std::move(constraint);
  return p;
}
}  // namespace

ParamSpec real_param(std::string key, std::string default_text, std::string unit, std::string doc,
                     Constraint constraint, Words only_for) {
  ParamSpec p = make_param(std::move(key), ParamType::real, std::move(default_text),
                           std::move(unit), std::move(doc), std::move(constraint));
  p.only_for = std::move(only_for);
  return p;
}

ParamSpec integer_param(std::string key, std::string default_text, std::string unit,
                        std::string doc, Constraint constraint) {
  return make_param(std::move(key), ParamType::integer, std::move(default_text), std::move(unit),
                    std::move(doc), std::move(constraint));
}

ParamSpec boolean_param(std::string key, std::string default_text, std::string doc) {
  return make_param(std::move(key), ParamType::boolean, std::move(default_text), "-",
                    std::move(doc), {});
}

ParamSpec string_param(std::string key, std::string default_text, std::string doc, Words allowed,
                       Constraint constraint) {
  ParamSpec p = make_param(std::move(key), ParamType::string, std::move(default_text), "-",
                           std::move(doc), std::move(constraint));
  p.allowed = std::move(allowed);
  return p;
}

ParamSpec real_array_param(std::string key, std::size_t length, std::string default_text,
                           std::string unit, std::string doc, Constraint constraint,
                           Words only_for) {
  ParamSpec p = make_param(std::move(key), ParamType::real_array, std::move(default_text),
                           std::move(unit), std::move(doc), std::move(constraint));
  p.length = length;
  p.only_for = std::move(only_for);
  return p;
}

ParamSpec real_list_param(std::string key, std::string default_text, std::string unit,
                          std::string doc, Constraint constraint) {
  return make_param(std::move(key), ParamType::real_list, std::move(default_text), std::move(unit),
                    std::move(doc), std::move(constraint));
}

ParamSpec string_list_param(std::string key, std::string default_text, std::string doc,
                            Words allowed) {
  ParamSpec p = make_param(std::move(key), ParamType::string_list, std::move(default_text), "-",
                           std::move(doc), {});
  p.allowed = std::move(allowed);
  return p;
}

ParamSpec value_list_param(std::string key, std::string default_text, std::string doc) {
  return make_param(std::move(key), ParamType::value_list, std::move(default_text), "-",
                    std::move(doc), {});
}

std::string ParamSpec::type_name() const {
  switch (type) {
    case ParamType::real:
      return "real";
    case ParamType::integer:
      return "integer";
    case ParamType::boolean:
      return "boolean";
    case ParamType::string:
      return "string";
    case ParamType::real_array:
      return "real[" + std::to_string(length) + "]";
    case ParamType::real_list:
      return "real list";
    case ParamType::string_list:
      return "string list";
    case ParamType::value_list:
      return "list";
  }
  return "?";
}

std::string ParamSpec::expected_text() const {
  switch (type) {
    case ParamType::real:
      return "a real number";
    case ParamType::integer:
      return "an integer";
    case ParamType::boolean:
      return "a boolean";
    case ParamType::string:
      return "a string";
    case ParamType::real_array:
      return "an array of " + std::to_string(length) + " real numbers";
    case ParamType::real_list:
      return "an array of real numbers";
    case ParamType::string_list:
      return "an array of strings";
    case ParamType::value_list:
      return "an array of values";
  }
  return "?";
}

const ParamSpec* SectionSpec::find(std::string_view key) const {
  for (const auto& p : params) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

std::string SectionSpec::header() const {
  return is_array_of_tables ? "[[" + name + "]]" : "[" + name + "]";
}

const SectionSpec* find_section(std::string_view name) {
  for (const auto& s : scene_sections()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string format_real(double value) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

namespace {
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(word, c);
    auto length_gap = [&](const std::string& s) {
      return s.size() > word.size() ? s.size() - word.size() : word.size() - s.size();
    };
    // Ties go to the candidate of the most similar length ("mc5" -> "mc4", not "mc").
    if (!best || d < best_distance || (d == best_distance && length_gap(c) < length_gap(*best))) {
      best = c;
      best_distance = d;
    }
  }
  // A typo: at most two edits, or a third of the word for long keys.
  if (best && (best_distance <= 2 || best_distance <= word.size() / 3) &&
      best_distance < std::max(word.size(), best->size())) {
    return best;
  }
  return std::nullopt;
}

}  // namespace blast
