// The study file parser: TOML -> [study] and [[axis]] validated against study_params ->
// blast::Study, then every point's scene parsed once so that a bad axis value is reported
// before anything runs, at the study line that asked for it.
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "scene/scene_error.hpp"
#include "scene/scene_parser.hpp"
#include "scene/section_io.hpp"
#include "study/study.hpp"
#include "study/study_params.hpp"

namespace blast {
namespace {

std::optional<Method> method_from(std::string_view text) {
  for (Method m : {Method::fvm, Method::sph, Method::hybrid}) {
    if (method_name(m) == text) return m;
  }
  return std::nullopt;
}

/// A TOML literal that reads back as `node`: the form a --set override takes.
std::string literal(const toml::node& node) {
  if (const auto* s = node.as_string()) return toml_quote(s->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return toml_real(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    std::string text;
    for (const toml::node& element : *a) text += (text.empty() ? "" : ", ") + literal(element);
    return "[" + text + "]";
  }
  return {};
}

std::vector<Method> methods_list(const toml::table* table, SectionReader& in, bool required) {
  std::vector<Method> methods;
  for (const std::string& word : read_string_list(table, in, "methods", required)) {
    if (auto m = method_from(word)) {
      methods.push_back(*m);
    } else {
      in.problem("methods", "methods: unknown method \"" + word + "\" (one of: fvm, sph, hybrid)");
    }
  }
  return methods;
}

std::string location_of(const toml::table* table, std::string_view key,
                        const std::string& source) {
  const toml::node* node = table ? table->get(key) : nullptr;
  if (node) return node_location(node->source(), source);
  return table ? node_location(table->source(), source) : source;
}

void read_study_section(const toml::table& root, const std::string& source, Study& study,
                        ProblemLog& log) {
  const toml::table* table = root["study"].as_table();
  SectionReader in(study_section(), table, "[study]", source, log);
  if (!table) {
    in.section_problem("missing section [study]");
    return;
  }
  study.name = in.string("name");
  if (in.valid("name") &&
      (study.name.empty() || !std::all_of(study.name.begin(), study.name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
      }))) {
    in.problem("name", "name = \"" + study.name + "\" may use only A-Z a-z 0-9 . _ -");
  }
  study.description = in.string("description");
  const std::string scene = in.string("scene");
  if (in.valid("scene")) {
    namespace fs = std::filesystem;
    const fs::path resolved = fs::path(source).parent_path() / scene;
    if (!fs::is_regular_file(resolved)) {
      in.problem("scene", "scene = \"" + scene + "\": no such file (looked for " +
                              resolved.lexically_normal().string() + ")");
    }
    study.scene_path = resolved.lexically_normal().string();
  }
  study.methods = methods_list(table, in, true);
  if (in.valid("methods") && table->contains("methods") && study.methods.empty()) {
    in.problem("methods", "methods must name at least one method");
  }
  study.resolutions = in.real_list("resolutions");
  if (in.valid("resolutions") && study.resolutions.empty()) {
    in.problem("resolutions", "resolutions must hold at least one cell size");
  }
  study.resolutions_location = location_of(table, "resolutions", source);
  for (Method m : {Method::fvm, Method::sph, Method::hybrid}) {
    const std::string key = std::string(method_name(m)) + "_resolutions";
    if (!in.given(key)) continue;
    std::vector<double> list = in.real_list(key);
    if (in.valid(key) && list.empty()) in.problem(key, key + " must hold at least one cell size");
    study.method_resolutions[m] = std::move(list);
  }
  study.overrides = read_string_list(table, in, "set", false);
  study.set_location = location_of(table, "set", source);
  study.reference = in.string("reference") == "radial" ? StudyReference::radial
                                                        : StudyReference::scene;
  if (in.given("error")) {
    const std::string error = in.string("error");
    study.error = error == "shock_radius" ? StudyError::shock_radius
                  : error == "profile_l1" ? StudyError::profile_l1
                                          : StudyError::density_l1;
  }
  study.radial_cells = in.small_integer("radial_cells");
  study.threads = in.small_integer("threads");
  study.repeats = in.small_integer("repeats");
  study.point_wall_limit = in.optional_real("point_wall_limit");
  study.output_directory = in.string("output");
  study.plot_cpu_time = in.string("cost") == "cpu";
  if (in.given("tube_rows")) study.tube_rows = in.small_integer("tube_rows");
}

void read_axes(const toml::table& root, const std::string& source, Study& study,
               ProblemLog& log) {
  const toml::node* node = root.get("axis");
  if (!node) return;
  const toml::array* tables = node->as_array();
  if (!tables || !tables->is_array_of_tables()) {
    log.add(node_location(node->source(), source) + ": 'axis' must be [[axis]] tables");
    return;
  }
  for (std::size_t k = 0; k < tables->size(); ++k) {
    const toml::table* table = tables->get(k)->as_table();
    SectionReader in(study_axis_section(), table, "[axis." + std::to_string(k) + "]", source,
                     log);
    StudyAxis axis;
    axis.location = node_location(table->source(), source);
    axis.key = in.string("key");
    const auto dot = axis.key.find('.');
    if (in.valid("key") && (dot == std::string::npos || dot == 0 || dot + 1 == axis.key.size())) {
      in.problem("key", "key = \"" + axis.key + "\" must be section.key (as for --set)");
    }
    if (in.valid("key") && (axis.key == "scene.method" || axis.key == "domain.cell_size")) {
      in.problem("key", "key = \"" + axis.key + "\" is swept by [study] " +
                            (axis.key == "scene.method" ? "methods" : "resolutions"));
    }
    const toml::node* values = table->get("values");
    if (!values) {
      in.section_problem("missing required key 'values'");
    } else if (const toml::array* list = values->as_array(); !list || list->empty()) {
      in.problem("values", "values must be a non-empty list");
    } else {
      for (const toml::node& v : *list) axis.values.push_back(literal(v));
      if (table->contains("values")) axis.location = location_of(table, "values", source);
    }
    axis.methods = methods_list(table, in, false);
    study.axes.push_back(std::move(axis));
  }
}

void check_top_level(const toml::table& root, const std::string& source, ProblemLog& log) {
  for (auto&& [key, node] : root) {
    if (key.str() == "study" || key.str() == "axis") continue;
    std::string what = "unknown section or key '" + std::string(key.str()) + "'";
    if (auto match = closest_match(key.str(), {"study", "axis"}))
      what += " (did you mean '" + *match + "'?)";
    log.add(node_location(node.source(), source) + ": " + what);
  }
}

/// Parses every point's scene; a problem is reported at the study key that made the override.
void check_points(const Study& study, ProblemLog& log) {
  std::map<std::string, std::string> where;  // override -> study location
  for (const auto& o : study.overrides) where[o] = study.set_location;
  for (const auto& axis : study.axes) {
    for (const auto& v : axis.values) where[axis.key + "=" + v] = axis.location;
  }
  std::set<std::string> seen;  // one report per distinct problem
  for (const StudyPoint& point : study_points(study)) {
    try {
      const Scene scene = point_scene(study, point);
      if (study.reference == StudyReference::scene && scene.reference.kind == ReferenceKind::none &&
          seen.insert("reference").second) {
        log.add(study.source_path + ": [study] scene = \"" + study.scene_path +
                "\" has no [reference]: give the scene one, or reference = \"radial\"");
      }
      const bool tube = study.reference == StudyReference::scene &&
                        scene.reference.kind == ReferenceKind::riemann;
      if (tube != (study.error == StudyError::density_l1) && seen.insert("error").second) {
        log.add(study.source_path + ": [study] error = \"" +
                std::string(study_error_name(study.error)) + "\" does not fit the reference (" +
                (tube ? "a shock tube: density_l1" : "a blast: shock_radius or profile_l1") + ")");
      }
    } catch (const SceneError& e) {
      for (const std::string& problem : e.problems()) {
        std::string location = study.resolutions_location;
        for (const auto& [override_text, at] : where) {
          if (problem.starts_with(std::string(k_override_prefix) + override_text + ":")) {
            location = at;
          }
        }
        if (!problem.starts_with(k_override_prefix)) location = study.source_path;
        if (seen.insert(problem).second) {
          log.add(location + ": point " + point.label + ": " + problem);
        }
      }
    }
  }
}

}  // namespace

std::string_view study_error_name(StudyError error) {
  switch (error) {
    case StudyError::density_l1:
      return "density_l1";
    case StudyError::shock_radius:
      return "shock_radius";
    case StudyError::profile_l1:
      return "profile_l1";
  }
  return "?";
}

Study load_study(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source();
    throw SceneError(path + ":" + std::to_string(where.begin.line) + ": " +
                     std::string(e.description()));
  }
  Study study;
  study.source_path = path;
  ProblemLog log;
  check_top_level(root, path, log);
  read_study_section(root, path, study, log);
  read_axes(root, path, study, log);
  if (!log.empty()) throw SceneError(log.problems());
  // The error measure follows the reference unless the study chose one.
  const toml::table* table = root["study"].as_table();
  if (study.tube_rows) {
    try {
      const Scene base = load_scene(study.scene_path, study.overrides);
      if (base.reference.kind != ReferenceKind::riemann) {
        log.add(location_of(table, "tube_rows", path) +
                ": [study] tube_rows is for shock tubes (a scene with [reference] kind = "
                "\"riemann\")");
      }
      const bool along_x = base.reference.direction == "x";
      study.tube_axis = along_x ? "y" : "x";
      study.tube_low = along_x ? base.domain.y_min : base.domain.x_min;
    } catch (const SceneError&) {
      // reported by check_points with the point that fails
    }
  }
  if (!table->contains("error")) {
    study.error = StudyError::profile_l1;
    if (study.reference == StudyReference::scene) {
      try {
        if (load_scene(study.scene_path).reference.kind == ReferenceKind::riemann) {
          study.error = StudyError::density_l1;
        }
      } catch (const SceneError&) {
        // reported by check_points with the point that fails
      }
    }
  }
  check_points(study, log);
  if (!log.empty()) throw SceneError(log.problems());
  return study;
}

}  // namespace blast
