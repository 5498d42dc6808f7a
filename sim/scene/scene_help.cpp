// The scene reference (text and Markdown), generated from scene_sections().
#include "scene/scene_help.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "scene/param_spec.hpp"

namespace blast {
namespace {

const char* const k_units_note =
    "Units: the paper's blasts use SI (m, kg/m^3, Pa, s); any consistent unit system works, so "
    "dimensionless scenes are fine. The unit column names the quantity, with its SI unit.";

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
}

/// The constraint, the admissible strings and the shapes a key belongs to, in words.
std::string rules_text(const ParamSpec& p) {
  std::vector<std::string> parts;
  if (!p.allowed.empty()) parts.push_back("one of: " + join(p.allowed, ", "));
  if (std::string c = p.constraint.text(); !c.empty()) parts.push_back(c);
  if (!p.only_for.empty()) parts.push_back(join(p.only_for, ", ") + " only");
  return join(parts, "; ");
}

std::string default_shown(const ParamSpec& p) {
  return p.unset_by_default() ? "(unset)" : p.default_text;
}

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

std::string section_title(const SectionSpec& s) {
  bool required = std::any_of(s.params.begin(), s.params.end(), [](const ParamSpec& p) {
    return p.required() && p.only_for.empty();
  });
  std::string title = s.header();
  if (s.is_array_of_tables)
    title += " (any number)";
  else if (required)
    title += " (required)";
  return title;
}

std::string markdown_cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string scene_reference_text() {
  std::string out = "Scene files are TOML. Sections and keys:\n";
  out += std::string(k_units_note) + "\n";
  out +=
      "Every key may be overridden on the command line: --set section.key=value "
      "(region.N.key=value for the N-th [[region]], from 0).\n";
  for (const auto& s : scene_sections()) {
    out += '\n';
    out += section_title(s) + "  " + s.doc + "\n";
    std::array<std::size_t, 4> width{0, 0, 0, 0};
    for (const auto& p : s.params) {
      width[0] = std::max(width[0], p.key.size());
      width[1] = std::max(width[1], p.type_name().size());
      width[2] = std::max(width[2], default_shown(p).size());
      width[3] = std::max(width[3], p.unit.size());
    }
    for (const auto& p : s.params) {
      std::string line = "  " + pad(p.key, width[0] + 2) + pad(p.type_name(), width[1] + 2) +
                         pad(default_shown(p), width[2] + 2) + pad(p.unit, width[3] + 2) + p.doc;
      if (std::string rules = rules_text(p); !rules.empty()) line += " [" + rules + "]";
      out += line + "\n";
    }
  }
  return out;
}

std::string scene_reference_markdown() {
  std::vector<const SectionSpec*> sections;
  for (const auto& s : scene_sections()) sections.push_back(&s);
  return std::string(k_units_note) + "\n" + sections_markdown(sections);
}

std::string sections_markdown(const std::vector<const SectionSpec*>& sections) {
  std::string out;
  for (const SectionSpec* section : sections) {
    const SectionSpec& s = *section;
    out += "\n### `" + section_title(s) + "`\n\n" + s.doc + "\n\n";
    out += "| key | type | default | unit | allowed | description |\n";
    out += "|---|---|---|---|---|---|\n";
    for (const auto& p : s.params) {
      out += "| `" + p.key + "` | " + p.type_name() + " | `" + markdown_cell(default_shown(p)) +
             "` | " + markdown_cell(p.unit) + " | " + markdown_cell(rules_text(p)) + " | " +
             markdown_cell(p.doc) + " |\n";
    }
  }
  return out;
}

}  // namespace blast
