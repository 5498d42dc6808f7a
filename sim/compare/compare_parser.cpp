// The compare file parser: TOML (+ --set compare.key=value) -> [compare] validated against
// compare_params -> blast::Compare, then every method's scene parsed with its overrides so that
// a bad scene or override is reported before anything runs, at the compare line that named it.
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "compare/compare.hpp"
#include "compare/compare_params.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_parser.hpp"
#include "scene/section_io.hpp"

namespace blast {
namespace {

constexpr Method k_methods[] = {Method::fvm, Method::sph, Method::hybrid};

std::string location_of(const toml::table* table, std::string_view key,
                        const std::string& source) {
  const toml::node* node = table ? table->get(key) : nullptr;
  if (node) return node_location(node->source(), source);
  return table ? node_location(table->source(), source) : source;
}

void check_top_level(const toml::table& root, const std::string& source, ProblemLog& log) {
  for (auto&& [key, node] : root) {
    if (key.str() == "compare") continue;
    std::string what = "unknown section or key '" + std::string(key.str()) + "'";
    if (auto match = closest_match(key.str(), {"compare"})) {
      what += " (did you mean '" + *match + "'?)";
    }
    log.add(node_location(node.source(), source) + ": " + what);
  }
}

/// The overrides that make a method scene the compare's run: its end, the report times as
/// output times, states there (for the lineouts), probes at the compare's rate.
std::vector<std::string> forced_overrides(const Compare& c) {
  std::string times;
  for (double t : c.times) times += (times.empty() ? "" : ", ") + toml_real(t);
  return {"time.end=" + toml_real(c.end_time), "output.times=[" + times + "]",
          "states.enabled=true", "states.every_outputs=1", "probes.enabled=true",
          "probes.every_steps=" + std::to_string(c.probe_every_steps)};
}

void read_section(const toml::table& root, const std::string& source, Compare& c,
                  std::map<Method, std::vector<std::string>>& file_method_sets,
                  std::vector<std::string>& file_set, ProblemLog& log) {
  const toml::table* table = root["compare"].as_table();
  SectionReader in(compare_section(), table, "[compare]", source, log);
  if (!table) {
    in.section_problem("missing section [compare]");
    return;
  }
  c.name = in.string("name");
  if (in.valid("name") &&
      (c.name.empty() || !std::all_of(c.name.begin(), c.name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' ||
               ch == '-';
      }))) {
    in.problem("name", "name = \"" + c.name + "\" may use only A-Z a-z 0-9 . _ -");
  }
  c.description = in.string("description");
  std::set<std::string> seen;
  for (const std::string& word : read_string_list(table, in, "methods", true)) {
    if (!seen.insert(word).second) {
      in.problem("methods", "methods: \"" + word + "\" is named twice");
      continue;
    }
    if (word == k_reference_name) {
      c.reference = true;
      continue;
    }
    bool known = false;
    for (Method m : k_methods) {
      if (method_name(m) == word) {
        c.methods.push_back(m);
        known = true;
      }
    }
    if (!known) {
      std::string what = "methods: unknown method \"" + word + "\" (one of: fvm, sph, hybrid, " +
                         "reference)";
      if (auto match = closest_match(word, {"fvm", "sph", "hybrid", "reference"})) {
        what += " (did you mean '" + *match + "'?)";
      }
      in.problem("methods", what);
    }
  }
  if (in.valid("methods") && table->contains("methods") && c.methods.empty()) {
    // The reference takes its charge, gas and domain from the first method's scene.
    in.problem("methods", c.reference ? "methods = [\"reference\"] alone: the reference takes "
                                        "its charge, gas and radius from a method's scene; name "
                                        "at least one of fvm, sph, hybrid"
                                      : "methods must name at least one method");
  }
  namespace fs = std::filesystem;
  for (Method m : k_methods) {
    const std::string key(method_name(m));
    const bool listed = std::find(c.methods.begin(), c.methods.end(), m) != c.methods.end();
    if (!in.given(key)) {
      if (listed) {
        in.problem("methods", "methods names \"" + key + "\" but the compare file has no " + key +
                                  " = \"<scene file>\"");
      }
      continue;
    }
    const std::string scene = in.string(key);
    if (!in.valid(key)) continue;
    const fs::path resolved = (fs::path(source).parent_path() / scene).lexically_normal();
    if (!fs::is_regular_file(resolved)) {
      in.problem(key, key + " = \"" + scene + "\": no such file (looked for " +
                          resolved.string() + ")");
      continue;
    }
    c.scene_paths[m] = resolved.string();
    file_method_sets[m] = read_string_list(table, in, key + "_set", false);
  }
  std::vector<double> times = in.real_list("times");
  if (in.valid("times") && times.empty()) in.problem("times", "times must hold at least one time");
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  const std::optional<double> end = in.optional_real("end");
  c.end_time = end ? *end : (times.empty() ? 0.0 : times.back());
  for (double t : times) {
    if (t < c.end_time * (1.0 - 1e-12)) c.times.push_back(t);
  }
  if (c.end_time > 0.0) c.times.push_back(c.end_time);
  file_set = read_string_list(table, in, "set", false);
  c.reference_cells = in.small_integer("reference_cells");
  c.reference_radius = in.optional_real("reference_radius");
  c.curve_samples = in.small_integer("curve_samples");
  c.probe_every_steps = in.small_integer("probe_every_steps");
  c.lineout_band = in.real("lineout_band");
  c.lineout_length = in.optional_real("lineout_length");
  c.output_directory = in.string("output");
}

/// Parses each method's scene; a problem is reported at the compare key (or --set) behind it.
void read_scenes(const toml::table& root, const std::string& source, Compare& c,
                 const std::vector<std::string>& file_set,
                 const std::map<Method, std::vector<std::string>>& file_method_sets,
                 const std::vector<std::string>& scene_overrides,
                 const std::map<Method, std::vector<std::string>>& method_overrides,
                 ProblemLog& log) {
  const toml::table* table = root["compare"].as_table();
  std::set<std::string> seen;  // one report per distinct problem
  for (Method m : c.methods) {
    auto path = c.scene_paths.find(m);
    if (path == c.scene_paths.end()) continue;
    const std::string key(method_name(m));
    std::vector<std::string> overrides = file_set;
    auto own = file_method_sets.find(m);
    if (own != file_method_sets.end()) {
      overrides.insert(overrides.end(), own->second.begin(), own->second.end());
    }
    overrides.insert(overrides.end(), scene_overrides.begin(), scene_overrides.end());
    auto cli = method_overrides.find(m);
    if (cli != method_overrides.end()) {
      overrides.insert(overrides.end(), cli->second.begin(), cli->second.end());
    }
    const std::vector<std::string> forced = forced_overrides(c);
    overrides.insert(overrides.end(), forced.begin(), forced.end());
    try {
      Scene scene = load_scene(path->second, overrides);
      if (scene.method != m) {
        log.add(location_of(table, key, source) + ": [compare] " + key + " = \"" +
                path->second + "\" is a " + std::string(method_name(scene.method)) +
                " scene ([scene] method), not a " + key + " one");
      }
      c.scenes[m] = std::move(scene);
      c.scene_overrides[m] = std::move(overrides);
    } catch (const SceneError& e) {
      const std::string at = location_of(table, key, source);
      for (const std::string& problem : e.problems()) {
        // A problem of an override is located by its own "--set ..." prefix; one of the scene
        // file by the scene's file:line. Both say which method's scene it came from.
        if (seen.insert(key + problem).second) {
          log.add(at + ": [compare] " + key + " scene: " + problem);
        }
      }
    }
  }
}

}  // namespace

std::string compare_folder_name(const Compare& compare) { return "compare-" + compare.name; }

Compare load_compare(const std::string& path, const std::vector<std::string>& compare_overrides,
                     const std::vector<std::string>& scene_overrides,
                     const std::map<Method, std::vector<std::string>>& method_overrides) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw SceneError(path + ": cannot open the compare file");
  std::ostringstream text;
  text << file.rdbuf();
  toml::table root;
  try {
    root = toml::parse(text.str(), path);
  } catch (const toml::parse_error& e) {
    throw SceneError(path + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  Compare c;
  c.source_path = path;
  ProblemLog log;
  apply_overrides(root, compare_overrides, log);
  check_top_level(root, path, log);
  std::vector<std::string> file_set;
  std::map<Method, std::vector<std::string>> file_method_sets;
  read_section(root, path, c, file_method_sets, file_set, log);
  if (!log.empty()) throw SceneError(log.problems());
  std::ostringstream resolved;
  resolved << "# " << path << (compare_overrides.empty() ? "" : " with");
  for (const auto& o : compare_overrides) resolved << " --set " << o;
  resolved << "\n" << scene_table_text(root);
  c.source_text = resolved.str();
  read_scenes(root, path, c, file_set, file_method_sets, scene_overrides, method_overrides, log);
  if (!log.empty()) throw SceneError(log.problems());
  return c;
}

}  // namespace blast
