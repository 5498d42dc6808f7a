// resolved_scene_toml(): the scene with every default filled in, as TOML, written next to the
// copy of the scene in every run folder. Each section goes through SectionWriter, which throws
// if a key of the spec was forgotten, so the output always lists every key.
#include <string>

#include "domain/growth_params.hpp"
#include "fvm/fvm_params.hpp"
#include "io/state_params.hpp"
#include "scene/param_spec.hpp"
#include "scene/render_params.hpp"
#include "scene/scene_parser.hpp"
#include "scene/section_io.hpp"
#include "hybrid/hybrid_params.hpp"
#include "sph/sph_params.hpp"
#include "timestep/timestep_params.hpp"

namespace blast {
namespace {

void write_state(const GasState& s, SectionWriter& out, bool with_pressure) {
  out.real("density", s.density);
  out.real("velocity_x", s.velocity_x);
  out.real("velocity_y", s.velocity_y);
  if (with_pressure) out.real("pressure", s.pressure);
}

std::string region_text(const Region& r) {
  SectionWriter out(*find_section("region"));
  out.string("shape", region_shape_name(r.shape));
  switch (r.shape) {
    case RegionShape::half_plane:
      out.reals("point", r.point);
      out.reals("normal", r.normal);
      break;
    case RegionShape::box:
      out.reals("box", r.box);
      break;
    case RegionShape::circle:
      out.reals("center", r.center);
      out.real("radius", r.radius);
      break;
  }
  write_state(r.state, out, !r.energy);
  if (r.energy) out.real("energy", *r.energy);
  out.integer("subsamples", r.subsamples);
  return out.text();
}

}  // namespace

std::string resolved_scene_toml(const Scene& scene) {
  std::string text = "# The resolved scene '" + scene.name + "' (from " + scene.source_path +
                     "): every key with its value, defaults included.\n";
  auto section = [&](std::string_view name, auto&& write) {
    SectionWriter out(*find_section(name));
    write(out);
    text += '\n';
    text += out.text();
  };
  section("scene", [&](SectionWriter& out) {
    out.string("name", scene.name);
    out.string("description", scene.description);
    out.string("method", method_name(scene.method));
  });
  section("domain", [&](SectionWriter& out) {
    const Domain& d = scene.domain;
    out.reals("x", std::array{d.x_min, d.x_max});
    out.reals("y", std::array{d.y_min, d.y_max});
    out.real("cell_size", d.cell_size);
    out.string("boundary", boundary_name(d.boundary[0]));
    out.string("boundary_x_low", boundary_name(d.boundary[0]));
    out.string("boundary_x_high", boundary_name(d.boundary[1]));
    out.string("boundary_y_low", boundary_name(d.boundary[2]));
    out.string("boundary_y_high", boundary_name(d.boundary[3]));
    out.string("symmetry", d.symmetry == DomainSymmetry::quadrant ? "quadrant" : "none");
  });
  section("domain_growth",
          [&](SectionWriter& out) { write_domain_growth_params(scene.growth, out); });
  section("gas", [&](SectionWriter& out) { out.real("gamma", scene.gamma); });
  section("ambient", [&](SectionWriter& out) { write_state(scene.ambient, out, true); });
  for (const Region& r : scene.regions) (text += '\n') += region_text(r);
  if (scene.regions.empty()) text += "\n# no [[region]]: the ambient gas fills the domain\n";
  section("fvm", [&](SectionWriter& out) { write_fvm_params(scene.fvm, out); });
  section("sph", [&](SectionWriter& out) { write_sph_params(scene.sph, out); });
  section("hybrid", [&](SectionWriter& out) { write_hybrid_params(scene.hybrid, out); });
  section("time", [&](SectionWriter& out) {
    out.real("end", scene.time.end_time);
    out.integer("max_steps", scene.time.max_steps);
    if (scene.time.fixed_dt) out.real("fixed_dt", *scene.time.fixed_dt);
  });
  section("timestep", [&](SectionWriter& out) { write_timestep_params(scene.timestep, out); });
  section("output", [&](SectionWriter& out) {
    out.string("directory", scene.output.directory);
    if (scene.output.interval) out.real("interval", *scene.output.interval);
    out.reals("times", scene.output.times);
    out.boolean("progress", scene.output.progress);
  });
  section("probes", [&](SectionWriter& out) {
    out.boolean("enabled", scene.probes.enabled);
    if (scene.probes.center) out.reals("center", *scene.probes.center);
    out.integer("every_steps", scene.probes.every_steps);
  });
  section("states", [&](SectionWriter& out) { write_state_controls(scene.states, out); });
  section("reference", [&](SectionWriter& out) {
    out.string("kind", reference_kind_name(scene.reference.kind));
    out.string("direction", scene.reference.direction);
    out.real("position", scene.reference.position);
  });
  section("render", [&](SectionWriter& out) { write_render_controls(scene.render, out); });
  text += lineouts_text(scene.lineouts);
  return text;
}

}  // namespace blast
