// The scene parser: TOML text -> overrides -> section-by-section validation -> blast::Scene.
// The keys, defaults and single-value constraints come from the section specs; this file adds
// the rules that involve several keys (x_min < x_max, cells that tile the domain, periodic
// pairs, pressure xor energy, output times within the run, ...).
#include "scene/scene_parser.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include "fvm/fvm_params.hpp"
#include "io/state_params.hpp"
#include "domain/growth_params.hpp"
#include "domain/symmetry.hpp"
#include "scene/param_spec.hpp"
#include "scene/quadrant_rules.hpp"
#include "scene/render_params.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/section_io.hpp"
#include "hybrid/hybrid_params.hpp"
#include "sph/sph_params.hpp"
#include "timestep/timestep_params.hpp"

namespace blast {
namespace {

/// The parsed document and what the sections read so far, shared by the section readers.
struct Context {
  const toml::table& root;
  const std::string& source;
  ProblemLog& log;
  std::set<std::string, std::less<>> broken;  ///< sections of the wrong TOML kind
  bool domain_ok = false, end_ok = false;     ///< cross-section checks need these

  SectionReader reader(std::string_view name) {
    const SectionSpec& spec = *find_section(name);
    const toml::table* table = broken.contains(name) ? nullptr : root[name].as_table();
    return SectionReader(spec, table, spec.header(), source, log);
  }
};

std::string pair_text(const std::array<double, 2>& v) {
  std::string text = "[";
  text += format_real(v[0]) + ", " + format_real(v[1]) + "]";
  return text;
}

/// Reports unknown sections, keys outside any section and sections of the wrong kind.
void check_top_level(Context& ctx) {
  std::vector<std::string> names;
  for (const auto& s : scene_sections()) names.push_back(s.name);
  for (auto&& [key, node] : ctx.root) {
    const std::string name(key.str());
    const std::string where = node_location(node.source(), ctx.source) + ": ";
    const SectionSpec* spec = find_section(name);
    if (!spec && !node.is_table() && !node.is_array_of_tables()) {
      std::string what = where + "key '" + name + "' is outside of any section";
      for (const auto& s : scene_sections()) {
        if (s.find(name)) what += " (it belongs in " + s.header() + "?)";
      }
      ctx.log.add(what);
    } else if (!spec) {
      std::string what = where + "unknown section [" + name + "]";
      if (auto match = closest_match(name, names)) what += " (did you mean [" + *match + "]?)";
      ctx.log.add(what);
    } else if (spec->is_array_of_tables && !node.is_array_of_tables()) {
      ctx.log.add(where + spec->header() + " must be written " + spec->header() +
                  " (an array of tables)");
      ctx.broken.insert(name);
    } else if (!spec->is_array_of_tables && !node.is_table()) {
      ctx.log.add(where + spec->header() + " must be a single table " + spec->header() + ", got " +
                  toml_type_name(node));
      ctx.broken.insert(name);
    }
  }
}

void read_scene_section(Context& ctx, Scene& scene) {
  SectionReader in = ctx.reader("scene");
  scene.name = in.string("name");
  bool name_ok =
      !scene.name.empty() && std::all_of(scene.name.begin(), scene.name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
      });
  if (in.given("name") && in.valid("name") && !name_ok) {
    in.problem("name",
               "name = " + toml_quote(scene.name) +
                   " must use only the characters A-Z a-z 0-9 . _ - (it names the run folder)");
  }
  scene.description = in.string("description");
  const std::string method = in.string("method");
  scene.method = method == "sph"      ? Method::sph
                 : method == "hybrid" ? Method::hybrid
                                      : Method::fvm;
}

BoundaryKind boundary_kind(const std::string& name) {
  if (name == "reflect") return BoundaryKind::reflect;
  if (name == "periodic") return BoundaryKind::periodic;
  return BoundaryKind::outflow;
}

/// cell_size must be smaller than the extent and divide it into whole cells.
bool check_cells(SectionReader& in, const char* axis, double extent, double h) {
  std::string prefix = "cell_size = " + format_real(h);
  if (h >= extent) {
    in.problem("cell_size", prefix + " is not smaller than the " + axis + " extent " +
                                format_real(extent) + " (cell size larger than the domain)");
    return false;
  }
  double cells = extent / h;
  if (std::abs(std::round(cells) * h - extent) > 1e-9 * extent) {
    in.problem("cell_size", prefix + " does not divide the " + axis + " extent " +
                                format_real(extent) + " into whole cells (" + format_real(cells) +
                                " cells)");
    return false;
  }
  return true;
}

Domain read_domain(Context& ctx) {
  SectionReader in = ctx.reader("domain");
  Domain d;
  auto x = in.real_array<2>("x");
  auto y = in.real_array<2>("y");
  d.cell_size = in.real("cell_size");
  bool ok = in.valid("x") && in.valid("y") && in.valid("cell_size");
  for (auto [key, range] : {std::pair{"x", x}, std::pair{"y", y}}) {
    if (in.valid(key) && !(range[0] < range[1])) {
      in.problem(key, std::string(key) + " = " + pair_text(range) + " must have " + key +
                          "_min < " + key + "_max");
      ok = false;
    }
  }
  d.x_min = x[0], d.x_max = x[1], d.y_min = y[0], d.y_max = y[1];
  if (ok) {
    ok = check_cells(in, "x", d.x_max - d.x_min, d.cell_size);
    ok = check_cells(in, "y", d.y_max - d.y_min, d.cell_size) && ok;
  }
  const std::string all_sides = in.string("boundary");
  const char* side_keys[4] = {"boundary_x_low", "boundary_x_high", "boundary_y_low",
                              "boundary_y_high"};
  for (int s = 0; s < 4; ++s) {
    d.boundary[s] = boundary_kind(in.given(side_keys[s]) ? in.string(side_keys[s]) : all_sides);
  }
  for (int axis = 0; axis < 2; ++axis) {
    const int low = 2 * axis, high = 2 * axis + 1;
    bool periodic_low = d.boundary[low] == BoundaryKind::periodic;
    bool periodic_high = d.boundary[high] == BoundaryKind::periodic;
    if (periodic_low == periodic_high) continue;
    // Point at the per-side key that broke the pair (the periodic one if it was given).
    const char* periodic_side = side_keys[periodic_low ? low : high];
    const char* other_side = side_keys[periodic_low ? high : low];
    const char* key = in.given(periodic_side) ? periodic_side
                      : in.given(other_side)  ? other_side
                                              : "boundary";
    in.problem(key, std::string(key) + ": periodic must be on both sides of the " +
                        (axis == 0 ? "x" : "y") + " axis, got " +
                        std::string(boundary_name(d.boundary[low])) + " (low) and " +
                        std::string(boundary_name(d.boundary[high])) + " (high)");
  }
  d.symmetry = in.string("symmetry") == "quadrant" ? DomainSymmetry::quadrant : DomainSymmetry::none;
  if (d.symmetry == DomainSymmetry::quadrant) ok = check_quadrant_domain(in, d, ok) && ok;
  ctx.domain_ok = ok;
  return d;
}

GasState read_ambient(Context& ctx, const Domain& d) {
  SectionReader in = ctx.reader("ambient");
  GasState g;
  g.density = in.real("density");
  g.velocity_x = in.real("velocity_x");
  g.velocity_y = in.real("velocity_y");
  g.pressure = in.real("pressure");
  for (auto [key, v] : {std::pair{"velocity_x", g.velocity_x}, std::pair{"velocity_y", g.velocity_y}}) {
    if (d.symmetry == DomainSymmetry::quadrant && v != 0.0 && in.valid(key)) {
      in.problem(key, std::string(key) + " = " + format_real(v) +
                          " must be 0 with [domain] symmetry = \"quadrant\"");
    }
  }
  return g;
}

Region read_region(Context& ctx, const toml::table& table, std::size_t index, double gamma,
                   const Domain& d) {
  SectionReader in(*find_section("region"), &table, "[region." + std::to_string(index) + "]",
                   ctx.source, ctx.log);
  Region r;
  const std::string shape = in.selector_value();
  if (shape == "half-plane") {
    r.shape = RegionShape::half_plane;
    r.point = in.real_array<2>("point");
    r.normal = in.real_array<2>("normal");
    const double length = std::hypot(r.normal[0], r.normal[1]);
    if (in.valid("normal") && length == 0.0) {
      in.problem("normal", "normal = " + pair_text(r.normal) + " must be non-zero");
    } else if (in.valid("normal") &&
               std::abs(length - 1.0) > 4 * std::numeric_limits<double>::epsilon()) {
      r.normal = {r.normal[0] / length, r.normal[1] / length};
    }
  } else if (shape == "box") {
    r.shape = RegionShape::box;
    r.box = in.real_array<4>("box");
    if (in.valid("box") && !(r.box[0] < r.box[1] && r.box[2] < r.box[3])) {
      in.problem("box", "box = [" + format_real(r.box[0]) + ", " + format_real(r.box[1]) + ", " +
                            format_real(r.box[2]) + ", " + format_real(r.box[3]) +
                            "] must have x0 < x1 and y0 < y1");
    }
  } else if (shape == "circle") {
    r.shape = RegionShape::circle;
    r.center = in.real_array<2>("center");
    r.radius = in.real("radius");
  }
  r.state.density = in.real("density");
  r.state.velocity_x = in.real("velocity_x");
  r.state.velocity_y = in.real("velocity_y");
  auto pressure = in.optional_real("pressure");
  r.energy = in.optional_real("energy");
  r.subsamples = in.small_integer("subsamples");
  if (in.given("pressure") && in.given("energy")) {
    in.problem("energy", "give either pressure or energy, not both");
  } else if (!shape.empty() && !in.given("pressure") && !in.given("energy")) {
    in.section_problem(shape == "circle" ? "missing required key 'pressure' (or 'energy')"
                                         : "missing required key 'pressure'");
  }
  if (d.symmetry == DomainSymmetry::quadrant && ctx.domain_ok && !shape.empty()) {
    check_quadrant_region(in, r, d);
  }
  if (pressure) r.state.pressure = *pressure;
  if (r.energy && in.valid("radius") && r.radius > 0.0) {
    r.state.pressure = (gamma - 1.0) * *r.energy / (std::numbers::pi * r.radius * r.radius);
  }
  return r;
}

std::vector<Region> read_regions(Context& ctx, double gamma, const Domain& d) {
  std::vector<Region> regions;
  const toml::array* tables = ctx.root["region"].as_array();
  if (!tables || ctx.broken.contains("region")) return regions;
  for (std::size_t i = 0; i < tables->size(); ++i) {
    regions.push_back(read_region(ctx, *tables->get(i)->as_table(), i, gamma, d));
  }
  return regions;
}

TimeControls read_time(Context& ctx) {
  SectionReader in = ctx.reader("time");
  TimeControls t;
  t.end_time = in.real("end");
  t.max_steps = static_cast<long>(in.integer("max_steps"));
  t.fixed_dt = in.optional_real("fixed_dt");
  ctx.end_ok = in.valid("end");
  return t;
}

OutputControls read_output(Context& ctx, double end_time) {
  SectionReader in = ctx.reader("output");
  OutputControls o;
  o.directory = in.string("directory");
  if (in.valid("directory") && o.directory.empty()) in.problem("directory", "directory is empty");
  o.interval = in.optional_real("interval");
  o.times = in.real_list("times");
  for (std::size_t i = 0; ctx.end_ok && i < o.times.size(); ++i) {
    if (o.times[i] > end_time) {
      in.problem("times", "times[" + std::to_string(i) + "] = " + format_real(o.times[i]) +
                              " must be <= [time] end = " + format_real(end_time));
      break;
    }
  }
  std::sort(o.times.begin(), o.times.end());
  o.progress = in.boolean("progress");
  return o;
}

ProbeControls read_probes(Context& ctx, const Scene& scene) {
  SectionReader in = ctx.reader("probes");
  ProbeControls p;
  p.enabled = in.boolean("enabled");
  p.center = in.optional_real_array<2>("center");
  p.every_steps = in.small_integer("every_steps");
  if (!p.center) {
    const Domain& d = scene.domain;
    p.center = std::array<double, 2>{0.5 * (d.x_min + d.x_max), 0.5 * (d.y_min + d.y_max)};
    for (const Region& r : scene.regions) {
      if (r.shape == RegionShape::circle) {
        p.center = r.center;
        break;
      }
    }
  }
  return p;
}

/// [domain_growth]: the growing domain is for the stand-alone methods (the paper's hybrid runs on
/// its full domain from the start) and needs open or mirror sides: a periodic pair has no
/// meaning on a window of the domain.
DomainGrowthParams read_domain_growth(Context& ctx, const Scene& scene) {
  SectionReader in = ctx.reader("domain_growth");
  DomainGrowthParams p = read_domain_growth_params(in);
  if (!p.enabled) return p;
  if (scene.method == Method::hybrid) {
    in.problem("enabled", "enabled = true is for method \"fvm\" or \"sph\"; the hybrid runs on "
                          "its whole [domain] from the start (paper sec. 5.1)");
  }
  const Domain& d = scene.domain;
  for (BoundaryKind kind : d.boundary) {
    if (kind == BoundaryKind::periodic) {
      in.problem("enabled", "enabled = true cannot be used with periodic [domain] sides");
      break;
    }
  }
  if (ctx.domain_ok && in.valid("initial_size") &&
      !(p.initial_size < std::max(d.x_max - d.x_min, d.y_max - d.y_min))) {
    in.problem("initial_size", "initial_size = " + format_real(p.initial_size) +
                                   " must be smaller than the [domain], where growth ends");
  }
  return p;
}

Reference read_reference(Context& ctx, const Domain& d) {
  SectionReader in = ctx.reader("reference");
  Reference r;
  const std::string kind = in.string("kind");
  r.kind = kind == "riemann" ? ReferenceKind::riemann
           : kind == "sedov" ? ReferenceKind::sedov
                             : ReferenceKind::none;
  r.direction = in.string("direction");
  r.position = in.real("position");
  if (r.kind == ReferenceKind::riemann && ctx.domain_ok && in.valid("position")) {
    const bool along_x = r.direction == "x";
    const double low = along_x ? d.x_min : d.y_min, high = along_x ? d.x_max : d.y_max;
    if (!(r.position > low && r.position < high)) {
      in.problem("position", "position = " + format_real(r.position) + " must be inside the " +
                                 r.direction + " range " + pair_text({low, high}) +
                                 " of the domain");
    }
  }
  return r;
}

toml::table parse_document(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw SceneError(source + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
}

}  // namespace

Scene parse_scene(std::string_view toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides) {
  toml::table root = parse_document(toml_text, source_name);
  ProblemLog log;
  apply_overrides(root, overrides, log);

  Scene scene;
  scene.source_path = source_name;
  if (overrides.empty()) {
    scene.source_text = std::string(toml_text);
  } else {
    std::string header = "# " + source_name + " with";
    for (const auto& o : overrides) header += " --set " + toml_quote(o);
    scene.source_text = header + "\n" + scene_table_text(root);
  }

  Context ctx{root, source_name, log, {}};
  check_top_level(ctx);
  read_scene_section(ctx, scene);
  scene.domain = read_domain(ctx);
  scene.gamma = ctx.reader("gas").real("gamma");
  scene.ambient = read_ambient(ctx, scene.domain);
  scene.regions = read_regions(ctx, scene.gamma, scene.domain);
  SectionReader fvm = ctx.reader("fvm");
  scene.fvm = read_fvm_params(fvm);
  if (ctx.domain_ok && fvm.valid("ghost_cells")) {
    // The ghost cells of each side are filled from as many interior cells.
    const Domain simulated = simulated_domain(scene.domain);  // a quadrant has half the cells
    const int fewest = std::min(simulated.cells_x(), simulated.cells_y());
    if (fewest < scene.fvm.ghost_cells) {
      ctx.reader("domain").problem(
          "cell_size", "cell_size = " + format_real(scene.domain.cell_size) + " gives " +
                           std::to_string(fewest) + " cells across the domain; the FVM needs at "
                           "least ghost_cells = " + std::to_string(scene.fvm.ghost_cells));
    }
  }
  SectionReader sph = ctx.reader("sph");
  scene.sph = read_sph_params(sph);
  SectionReader hybrid = ctx.reader("hybrid");
  scene.hybrid = read_hybrid_params(hybrid);
  scene.time = read_time(ctx);
  {
    SectionReader timestep = ctx.reader("timestep");
    scene.timestep = read_timestep_params(timestep);
    if (scene.timestep.rule == TimestepRule::paper && scene.time.fixed_dt) {
      timestep.problem("schedule", "schedule = \"paper\" and [time] fixed_dt exclude each other");
    }
  }
  scene.output = read_output(ctx, scene.time.end_time);
  scene.probes = read_probes(ctx, scene);
  scene.growth = read_domain_growth(ctx, scene);
  SectionReader states = ctx.reader("states");
  scene.states = read_state_controls(states);
  scene.reference = read_reference(ctx, scene.domain);
  SectionReader render = ctx.reader("render");
  scene.render = read_render_controls(render, ctx.domain_ok ? &scene.domain : nullptr);
  scene.lineouts =
      read_lineouts(ctx.broken.contains("lineout") ? nullptr : root["lineout"].as_array(),
                    source_name, log, ctx.domain_ok ? &scene.domain : nullptr);

  if (!log.empty()) throw SceneError(log.problems());
  return scene;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw SceneError(path + ": cannot open the scene file");
  std::ostringstream text;
  text << file.rdbuf();
  return parse_scene(text.str(), path, overrides);
}

}  // namespace blast
