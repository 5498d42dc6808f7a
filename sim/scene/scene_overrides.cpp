// --set overrides: "section.key=value" and "region.N.key=value", where value is a TOML value or,
// failing that, a bare string.
#include "scene/scene_overrides.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>

#include "scene/param_spec.hpp"

namespace blast {
namespace {

std::string trim(std::string_view s) {
  auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

std::vector<std::string> split_dots(const std::string& s) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    auto dot = s.find('.', start);
    parts.push_back(s.substr(start, dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

bool is_bare_key(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

/// Parses `prefix + value`, else `prefix + "value"` (a bare string), named `label`.
std::optional<toml::table> parse_override(const std::string& prefix, const std::string& value,
                                          const std::string& label, ProblemLog& log) {
  if (value.find_first_of("\r\n") != std::string::npos) {
    log.add(label + ": the value must be on one line");
    return std::nullopt;
  }
  try {
    return toml::parse(prefix + value, label);
  } catch (const toml::parse_error&) {
  }
  try {
    return toml::parse(prefix + toml_quote(value), label);
  } catch (const toml::parse_error& e) {
    log.add(label + ": cannot parse the value: " + std::string(e.description()));
  }
  return std::nullopt;
}

void apply_override(toml::table& root, const std::string& text, ProblemLog& log) {
  const std::string label = std::string(k_override_prefix) + text;
  const auto equals = text.find('=');
  const std::string usage = ": expected section.key=value or region.N.key=value";
  if (equals == std::string::npos) {
    log.add(label + usage);
    return;
  }
  const std::vector<std::string> path = split_dots(trim(text.substr(0, equals)));
  const std::string value = trim(text.substr(equals + 1));
  if (!std::all_of(path.begin(), path.end(), is_bare_key)) {
    log.add(label + usage);
    return;
  }
  const std::string& section = path.front();
  const std::string& key = path.back();

  if (path.size() == 3 && std::all_of(path[1].begin(), path[1].end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      })) {
    // region.N.key=value: the N-th [[region]] table.
    toml::array* tables = root[section].as_array();
    if (!tables || !tables->is_array_of_tables()) {
      log.add(label + ": the scene has no [[" + section + "]] tables");
      return;
    }
    const std::size_t index = std::stoul(path[1]);
    if (index >= tables->size()) {
      log.add(label + ": there is no " + section + " " + path[1] + " (the scene has " +
              std::to_string(tables->size()) + ", counted from 0)");
      return;
    }
    auto parsed = parse_override(key + " = ", value, label, log);
    if (parsed) tables->get(index)->as_table()->insert_or_assign(key, std::move(*parsed->get(key)));
    return;
  }
  if (path.size() != 2) {
    log.add(label + usage);
    return;
  }
  auto parsed = parse_override("[" + section + "]\n" + key + " = ", value, label, log);
  if (!parsed) return;
  toml::table& parsed_section = *parsed->get(section)->as_table();
  toml::node* existing = root.get(section);
  if (!existing) {
    root.insert(section, std::move(parsed_section));
  } else if (toml::table* table = existing->as_table()) {
    table->insert_or_assign(key, std::move(*parsed_section.get(key)));
  } else if (existing->is_array_of_tables()) {
    log.add(label + ": [[" + section + "]] holds several tables: use " + section + ".N." + key +
            "=" + value);
  } else {
    log.add(label + ": '" + section + "' is not a section of the scene");
  }
}

std::string key_text(std::string_view key) {
  return is_bare_key(std::string(key)) ? std::string(key) : toml_quote(key);
}

std::string value_text(const toml::node& node) {
  if (const auto* s = node.as_string()) return toml_quote(s->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return toml_real(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  std::string text;
  if (const auto* array = node.as_array()) {
    for (const toml::node& element : *array)
      text += (text.empty() ? "" : ", ") + value_text(element);
    return "[" + text + "]";
  }
  if (const auto* table = node.as_table()) {
    for (auto&& [key, value] : *table) {
      text += (text.empty() ? "" : ", ") + key_text(key.str()) + " = " + value_text(value);
    }
    return "{ " + text + " }";
  }
  std::ostringstream other;  // dates and times
  node.visit([&](auto&& v) {
    if constexpr (toml::is_date<decltype(v)> || toml::is_time<decltype(v)> ||
                  toml::is_date_time<decltype(v)>)
      other << v.get();
  });
  return other.str();
}

/// The table's keys: those of the spec first, in spec order, then any others.
std::vector<std::string> ordered_keys(const toml::table& table, const SectionSpec* spec) {
  std::vector<std::string> keys;
  if (spec) {
    for (const auto& p : spec->params) {
      if (table.contains(p.key)) keys.push_back(p.key);
    }
  }
  for (auto&& [key, value] : table) {
    if (!spec || !spec->find(key.str())) keys.emplace_back(key.str());
  }
  return keys;
}

std::string body_text(const toml::table& table, const SectionSpec* spec) {
  std::string text;
  for (const auto& key : ordered_keys(table, spec)) {
    text += key_text(key) + " = " + value_text(*table.get(key)) + "\n";
  }
  return text;
}

}  // namespace

std::string scene_table_text(const toml::table& root) {
  std::vector<std::string> sections;
  for (const auto& s : scene_sections()) {
    if (root.contains(s.name)) sections.push_back(s.name);
  }
  std::string text;
  for (auto&& [key, node] : root) {
    if (!find_section(key.str())) sections.emplace_back(key.str());
    if (!node.is_table() && !node.is_array_of_tables()) {
      text += key_text(key.str()) + " = " + value_text(node) + "\n";
    }
  }
  for (const auto& name : sections) {
    const toml::node& node = *root.get(name);
    const SectionSpec* spec = find_section(name);
    if (const toml::table* table = node.as_table()) {
      text += "\n[" + key_text(name) + "]\n" + body_text(*table, spec);
    } else if (node.is_array_of_tables()) {
      for (const toml::node& element : *node.as_array()) {
        text += "\n[[" + key_text(name) + "]]\n" + body_text(*element.as_table(), spec);
      }
    }
  }
  return text;
}

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     ProblemLog& log) {
  for (const auto& text : overrides) apply_override(root, text, log);
}

}  // namespace blast
