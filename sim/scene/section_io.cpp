// SectionReader / SectionWriter: validated reading of one TOML section against its spec, and
// writing the resolved section back as TOML text in spec order.
#include "scene/section_io.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace blast {

std::string node_location(const toml::source_region& where, const std::string& source_name) {
  if (where.path && where.path->starts_with(k_override_prefix)) return *where.path;
  std::string file = where.path && !where.path->empty() ? *where.path : source_name;
  if (where.begin.line > 0) (file += ':') += std::to_string(where.begin.line);
  return file;
}

std::string toml_type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "real number";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    default:
      return "nothing";
  }
}

namespace {

bool is_number(const toml::node& n) {
  return n.is_integer() || n.is_floating_point();
}

double number_of(const toml::node& n) {
  if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
  return n.as_floating_point()->get();
}

/// The value as the user wrote it, for messages: 1, 0.5, "roe".
std::string value_text(const toml::node& n) {
  if (n.is_integer()) return std::to_string(n.as_integer()->get());
  if (n.is_floating_point()) return format_real(n.as_floating_point()->get());
  if (n.is_string()) return toml_quote(n.as_string()->get());
  if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
  return toml_type_name(n);
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace

SectionReader::SectionReader(const SectionSpec& spec, const toml::table* table, std::string label,
                             std::string source_name, ProblemLog& log)
    : spec_(spec),
      table_(table),
      label_(std::move(label)),
      source_name_(std::move(source_name)),
      log_(log) {
  if (table_) {
    std::vector<std::string> keys;
    for (const auto& p : spec_.params) keys.push_back(p.key);
    for (auto&& [key, node] : *table_) {
      if (spec_.find(key.str())) continue;
      std::string what = "unknown key '" + std::string(key.str()) + "'";
      if (auto match = closest_match(key.str(), keys)) what += " (did you mean '" + *match + "'?)";
      problem(key.str(), what);
    }
  }
  if (spec_.selector.empty()) return;
  std::string selected = string(spec_.selector);
  if (!given(spec_.selector) || !valid(spec_.selector)) return;
  selector_ = selected;
  if (!table_) return;
  for (auto&& [key, node] : *table_) {
    const ParamSpec* p = spec_.find(key.str());
    if (!p || applies(p->key)) continue;
    problem(p->key, "key '" + p->key + "' does not apply to " + spec_.selector + " = " +
                        toml_quote(selector_) + " (only to " + join(p->only_for) + ")");
  }
}

const ParamSpec& SectionReader::param(std::string_view key) const {
  const ParamSpec* p = spec_.find(key);
  if (!p) throw std::logic_error("[" + spec_.name + "] has no key '" + std::string(key) + "'");
  return *p;
}

bool SectionReader::applies(std::string_view key) const {
  const ParamSpec& p = param(key);
  if (p.only_for.empty()) return true;
  for (const auto& v : p.only_for) {
    if (v == selector_) return true;
  }
  return false;
}

const toml::node* SectionReader::lookup(std::string_view key) const {
  if (!table_ || !applies(key)) return nullptr;
  return table_->get(key);
}

void SectionReader::problem(std::string_view key, const std::string& what) {
  failed_.emplace(key);
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  if (!node) {
    section_problem(what);
    return;
  }
  log_.add(node_location(node->source(), source_name_) + ": " + label_ + " " + what);
}

void SectionReader::section_problem(const std::string& what) {
  std::string where = table_ ? node_location(table_->source(), source_name_) : source_name_;
  log_.add(where + ": " + label_ + " " + what);
}

const toml::node* SectionReader::value_node(const ParamSpec& p, bool optional) {
  if (const toml::node* node = lookup(p.key)) return node;
  if (p.required()) {
    if (applies(p.key)) problem(p.key, "missing required key '" + p.key + "'");
    failed_.emplace(p.key);
    return nullptr;
  }
  if (p.unset_by_default()) {
    if (!optional) throw std::logic_error(p.key + " has no default: read it as optional");
    return nullptr;
  }
  auto [it, inserted] = defaults_.try_emplace(p.key);
  if (inserted) it->second = toml::parse("v = " + p.default_text, "default of " + p.key);
  return it->second.get("v");
}

bool SectionReader::check_range(const ParamSpec& p, const toml::node& node,
                                const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::string name = p.key;
    std::string shown = value_text(node);
    if (const toml::array* array = node.as_array()) {
      ((name += '[') += std::to_string(i)) += ']';
      shown = value_text(*array->get(i));
    }
    if (!std::isfinite(values[i])) {
      problem(p.key, name + " = " + shown + " must be a finite number");
      return false;
    }
    if (!p.constraint.admits(values[i])) {
      problem(p.key, name + " = " + shown + " must be " + p.constraint.range_text());
      return false;
    }
  }
  return true;
}

double SectionReader::real(std::string_view key) {
  const ParamSpec& p = param(key);
  const toml::node* node = value_node(p, false);
  if (!node) return 0.0;
  if (!is_number(*node)) {
    problem(key, p.key + " must be a real number, got " + toml_type_name(*node));
    return 0.0;
  }
  double v = number_of(*node);
  return check_range(p, *node, {v}) ? v : 0.0;
}

std::optional<double> SectionReader::optional_real(std::string_view key) {
  const ParamSpec& p = param(key);
  if (!lookup(key) && (p.unset_by_default() || !applies(key))) return std::nullopt;
  double v = real(key);
  if (!valid(key)) return std::nullopt;
  return v;
}

std::int64_t SectionReader::integer(std::string_view key) {
  const ParamSpec& p = param(key);
  const toml::node* node = value_node(p, false);
  if (!node) return 0;
  if (!node->is_integer()) {
    problem(key, p.key + " must be an integer, got " + toml_type_name(*node));
    return 0;
  }
  std::int64_t v = node->as_integer()->get();
  return check_range(p, *node, {static_cast<double>(v)}) ? v : 0;
}

int SectionReader::small_integer(std::string_view key) {
  std::int64_t v = integer(key);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    problem(key, std::string(key) + " = " + std::to_string(v) + " is too large");
    return 0;
  }
  return static_cast<int>(v);
}

bool SectionReader::boolean(std::string_view key) {
  const ParamSpec& p = param(key);
  const toml::node* node = value_node(p, false);
  if (!node) return false;
  if (!node->is_boolean()) {
    problem(key, p.key + " must be a boolean (true or false), got " + toml_type_name(*node));
    return false;
  }
  return node->as_boolean()->get();
}

std::string SectionReader::string(std::string_view key) {
  const ParamSpec& p = param(key);
  std::string fallback = p.allowed.empty() ? "" : p.allowed.front();
  const toml::node* node = value_node(p, false);
  if (!node) return fallback;
  if (!node->is_string()) {
    problem(key, p.key + " must be a string, got " + toml_type_name(*node));
    return fallback;
  }
  std::string v = node->as_string()->get();
  if (p.allowed.empty()) return v;
  for (const auto& a : p.allowed) {
    if (a == v) return v;
  }
  std::string what = p.key + " = " + toml_quote(v) + " must be one of: " + join(p.allowed);
  if (auto match = closest_match(v, p.allowed))
    what += " (did you mean " + toml_quote(*match) + "?)";
  problem(key, what);
  return fallback;
}

std::optional<std::vector<double>> SectionReader::reals(std::string_view key, bool optional) {
  const ParamSpec& p = param(key);
  if (optional && !lookup(key) && (p.unset_by_default() || !applies(key))) return std::nullopt;
  const toml::node* node = value_node(p, false);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  std::string expected = p.key + " must be " + p.expected_text() + ", got ";
  if (!array) {
    problem(key, expected + toml_type_name(*node));
    return std::nullopt;
  }
  std::vector<double> values;
  for (const toml::node& element : *array) {
    if (!is_number(element)) {
      problem(key, expected + "an array containing a " + toml_type_name(element));
      return std::nullopt;
    }
    values.push_back(number_of(element));
  }
  if (p.type == ParamType::real_array && values.size() != p.length) {
    problem(key, expected + std::to_string(values.size()) + " of them");
    return std::nullopt;
  }
  if (!check_range(p, *node, values)) return std::nullopt;
  return values;
}

std::vector<double> SectionReader::real_list(std::string_view key) {
  return reals(key, false).value_or(std::vector<double>{});
}

// ---------------------------------------------------------------------------------------------

std::string toml_quote(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char code[8];
          std::snprintf(code, sizeof code, "\\u%04x", static_cast<unsigned char>(c));
          out += code;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string toml_real(double value) {
  std::string text = format_real(value);
  if (text.find_first_of(".eni") == std::string::npos) text += ".0";
  return text;
}

void SectionWriter::set(std::string_view key, std::string toml_value) {
  if (!spec_.find(key)) {
    throw std::logic_error("[" + spec_.name + "] has no key '" + std::string(key) + "'");
  }
  values_.insert_or_assign(std::string(key), std::move(toml_value));
}

void SectionWriter::real(std::string_view key, double value) {
  set(key, toml_real(value));
}
void SectionWriter::integer(std::string_view key, std::int64_t value) {
  set(key, std::to_string(value));
}
void SectionWriter::boolean(std::string_view key, bool value) {
  set(key, value ? "true" : "false");
}
void SectionWriter::string(std::string_view key, std::string_view value) {
  set(key, toml_quote(value));
}
void SectionWriter::reals(std::string_view key, const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + toml_real(values[i]);
  set(key, text + "]");
}

std::string SectionWriter::text() const {
  std::string selected;
  if (auto it = values_.find(spec_.selector); it != values_.end()) selected = it->second;
  std::string out = spec_.header() + "\n";
  for (const auto& p : spec_.params) {
    bool applies = p.only_for.empty();
    for (const auto& v : p.only_for) applies = applies || toml_quote(v) == selected;
    auto it = values_.find(p.key);
    if (it != values_.end()) {
      out += p.key + " = " + it->second + "\n";
    } else if (applies && p.unset_by_default()) {
      out += "# " + p.key + ": unset\n";
    } else if (applies) {
      throw std::logic_error("resolved " + spec_.header() + " lacks key '" + p.key + "'");
    }
  }
  return out;
}

std::vector<std::string> read_string_list(const toml::table* table, SectionReader& in,
                                          std::string_view key, bool required) {
  std::vector<std::string> out;
  const toml::node* node = table ? table->get(key) : nullptr;
  if (!node) {
    if (required) in.section_problem("missing required key '" + std::string(key) + "'");
    return out;
  }
  const toml::array* array = node->as_array();
  if (!array) {
    in.problem(key, std::string(key) + " must be a list of strings, not a " +
                        toml_type_name(*node));
    return out;
  }
  for (const toml::node& element : *array) {
    if (!element.is_string()) {
      in.problem(key, std::string(key) + " must be a list of strings; it holds a " +
                          toml_type_name(element));
      return {};
    }
    out.push_back(element.as_string()->get());
  }
  return out;
}

}  // namespace blast
