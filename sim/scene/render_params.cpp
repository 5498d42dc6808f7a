// The [render] and [[lineout]] sections: parameter lists, readers (with the rules that involve
// several keys: range order, log ranges, view inside the domain, lineout inside the domain) and
// writers. Defaults must agree with the member initialisers in scene/render_controls.hpp.
#include "scene/render_params.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace blast {
namespace {

const char* const k_length = "length [m]";

const Words k_field_names{"density", "pressure",        "velocity_x", "velocity_y",
                          "speed",   "internal_energy", "schlieren"};

template <class Enum, std::size_t N>
Enum enum_from(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t k = 0; k < N; ++k) {
    if (names[k] == name) return static_cast<Enum>(k);
  }
  return static_cast<Enum>(0);
}

// Names in enumerator order.
constexpr std::array<std::string_view, 2> k_scale_names{"linear", "log"};
constexpr std::array<std::string_view, 2> k_auto_range_names{"first-frame", "every-frame"};
constexpr std::array<std::string_view, 5> k_colormap_names{"viridis", "inferno", "magma",
                                                           "coolwarm", "grey"};
constexpr std::array<std::string_view, 3> k_particle_colouring_names{"region", "field", "none"};
constexpr std::array<std::string_view, 2> k_particle_mode_names{"splat", "points"};
constexpr std::array<std::string_view, 3> k_backend_names{"auto", "osmesa", "egl"};

Words colormap_choices() {
  Words names;
  for (auto n : k_colormap_names) names.emplace_back(n);
  for (auto n : k_colormap_names) names.push_back(std::string(n) + "_r");
  return names;
}

std::string range_text(double a, double b) {
  return "[" + format_real(a) + ", " + format_real(b) + "]";
}

bool valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  });
}

/// Whether the segment a-b meets the domain rectangle (Liang-Barsky clipping).
bool segment_meets(const Domain& d, const std::array<double, 2>& a,
                   const std::array<double, 2>& b) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a[0] - d.x_min, d.x_max - a[0], a[1] - d.y_min, d.y_max - a[1]};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

Lineout read_lineout(SectionReader& in, const Domain* domain) {
  Lineout l;
  if (in.given("name")) {
    l.name = in.string("name");
    if (in.valid("name") && !valid_name(l.name)) {
      in.problem("name", "name = " + toml_quote(l.name) +
                             " must use only the characters A-Z a-z 0-9 . _ - (it names files)");
    }
  }
  l.start = in.real_array<2>("start");
  l.end = in.real_array<2>("end");
  l.field = *render_field_from_name(in.string("field"));
  l.samples = in.small_integer("samples");
  l.log_axis = in.boolean("log");
  l.particle_distance = in.optional_real("particle_distance");
  l.reference = in.boolean("reference");
  l.width = in.small_integer("width");
  l.height = in.small_integer("height");
  if (in.valid("samples") && l.samples == 1) {
    in.problem("samples", "samples = 1 must be 0 (automatic) or at least 2");
  }
  if (in.valid("start") && in.valid("end")) {
    if (l.start == l.end) {
      in.problem("end", "end = start: a lineout needs a segment of non-zero length");
    } else if (domain && !segment_meets(*domain, l.start, l.end)) {
      in.problem("start", "the segment from " + range_text(l.start[0], l.start[1]) + " to " +
                              range_text(l.end[0], l.end[1]) + " lies outside the domain");
    }
  }
  return l;
}

}  // namespace

std::string_view render_field_name(RenderField field) {
  return k_field_names[static_cast<std::size_t>(field)];
}

std::optional<RenderField> render_field_from_name(std::string_view name) {
  for (std::size_t k = 0; k < k_field_names.size(); ++k) {
    if (k_field_names[k] == name) return static_cast<RenderField>(k);
  }
  return std::nullopt;
}

std::string_view colormap_scene_name(ColormapName name) {
  return k_colormap_names[static_cast<std::size_t>(name)];
}

const SectionSpec& render_section() {
  static const SectionSpec spec{
      "render",
      "PNG frames of a field with the SPH particles, written at every output (frames/).",
      false,
      {boolean_param("frames", "false", "write frames/<field>_<step>.png at every output"),
       string_param("field", "\"density\"", "what the frame shows; schlieren is |grad density|",
                    k_field_names),
       string_param("scale", "\"linear\"", "colour scale", {"linear", "log"}),
       real_array_param("range", 2, k_unset, "the field's unit",
                        "fixed colour range [low, high]; unset: automatic (auto_range)",
                        rule_only("low < high; low > 0 with scale = \"log\"")),
       string_param("auto_range", "\"first-frame\"",
                    "without range: from the first frame after t = 0, then fixed (no flicker), or "
                    "from every frame",
                    {"first-frame", "every-frame"}),
       string_param("colormap", "\"viridis\"", "colour map; _r reverses it", colormap_choices()),
       integer_param("width", "1024", "pixels", "width of the PNG",
                     in_range({64.0, true}, {8192.0, true})),
       integer_param("height", "1024", "pixels", "height of the PNG",
                     in_range({64.0, true}, {8192.0, true})),
       real_array_param("view", 4, k_unset, k_length,
                        "[x0, x1, y0, y1] shown (zoom); unset: the whole domain",
                        rule_only("x0 < x1, y0 < y1, overlapping the domain")),
       string_param("particles", "\"region\"",
                    "SPH particle colour: by region (active, boundary, injected, removed), by "
                    "the field, or none",
                    {"region", "field", "none"}),
       string_param("particle_mode", "\"splat\"",
                    "splat: kernel-weighted, totals independent of the image size; points",
                    {"splat", "points"}),
       integer_param("point_size", "2", "pixels", "particle size in points mode",
                     in_range({1.0, true}, {32.0, true})),
       real_param("particle_opacity", "0.5", "-", "opacity of the particle layer",
                  in_range({0.0, true}, {1.0, true})),
       boolean_param("cell_overlay", "false", "tint the SPH boundary and active cells"),
       boolean_param("colour_bar", "true", "a colour bar with tick labels"),
       boolean_param("title", "true", "a title with the scene name, field, time and step"),
       string_param("backend", "\"auto\"",
                    "off-screen OpenGL: OSMesa, or EGL without a surface (when built)",
                    {"auto", "osmesa", "egl"}),
       integer_param("png_compression", "1", "-", "zlib level of the PNG files: 1 fast, 9 small",
                     in_range({0.0, true}, {9.0, true}))},
      {}};
  return spec;
}

const SectionSpec& lineout_section() {
  static const SectionSpec spec{
      "lineout",
      "A field along a segment, any number: lineouts/<name>_<step>.png and .csv at every output.",
      true,
      {string_param("name", k_unset,
                    "file stem; default: the field, numbered when several lineouts share it", {},
                    rule_only("only A-Z a-z 0-9 . _ -")),
       real_array_param("start", 2, k_required, k_length, "first end of the segment [x, y]"),
       real_array_param("end", 2, k_required, k_length, "second end of the segment [x, y]",
                        rule_only("!= start; the segment must meet the domain")),
       string_param("field", "\"density\"", "the field sampled", k_field_names),
       integer_param("samples", "0", "-", "points along the segment; 0: two per cell",
                     at_least(0.0, "0 or >= 2")),
       boolean_param("log", "false", "logarithmic value axis"),
       real_param("particle_distance", k_unset, k_length,
                  "SPH particles closer than this to the segment are plotted; unset: one cell",
                  greater_than(0.0)),
       boolean_param("reference", "true", "plot the scene's [reference] solution, if it has one"),
       integer_param("width", "800", "pixels", "width of the plot",
                     in_range({200.0, true}, {8192.0, true})),
       integer_param("height", "500", "pixels", "height of the plot",
                     in_range({150.0, true}, {8192.0, true}))},
      {}};
  return spec;
}

RenderControls read_render_controls(SectionReader& in, const Domain* domain) {
  RenderControls r;
  r.frames = in.boolean("frames");
  r.field = *render_field_from_name(in.string("field"));
  r.scale = enum_from<ColourScale>(k_scale_names, in.string("scale"));
  r.range = in.optional_real_array<2>("range");
  r.auto_range = enum_from<AutoRange>(k_auto_range_names, in.string("auto_range"));
  std::string colormap = in.string("colormap");
  r.colormap_reversed = colormap.ends_with("_r");
  if (r.colormap_reversed) colormap.resize(colormap.size() - 2);
  r.colormap = enum_from<ColormapName>(k_colormap_names, colormap);
  r.width = in.small_integer("width");
  r.height = in.small_integer("height");
  r.view = in.optional_real_array<4>("view");
  r.particles = enum_from<ParticleColouring>(k_particle_colouring_names, in.string("particles"));
  r.particle_mode = enum_from<ParticleMode>(k_particle_mode_names, in.string("particle_mode"));
  r.point_size = in.small_integer("point_size");
  r.particle_opacity = in.real("particle_opacity");
  r.cell_overlay = in.boolean("cell_overlay");
  r.colour_bar = in.boolean("colour_bar");
  r.title = in.boolean("title");
  r.backend = enum_from<GlBackend>(k_backend_names, in.string("backend"));
  r.png_compression = in.small_integer("png_compression");

  if (r.range && in.valid("range")) {
    const auto [low, high] = *r.range;
    if (!(low < high)) {
      in.problem("range", "range = " + range_text(low, high) + " must have low < high");
    } else if (r.scale == ColourScale::log && !(low > 0.0)) {
      in.problem("range",
                 "range = " + range_text(low, high) + " must have low > 0 with scale = \"log\"");
    }
  }
  if (r.view && in.valid("view")) {
    const auto& v = *r.view;
    if (!(v[0] < v[1] && v[2] < v[3])) {
      in.problem("view", "view = [" + format_real(v[0]) + ", " + format_real(v[1]) + ", " +
                             format_real(v[2]) + ", " + format_real(v[3]) +
                             "] must have x0 < x1 and y0 < y1");
    } else if (domain && (v[1] <= domain->x_min || v[0] >= domain->x_max || v[3] <= domain->y_min ||
                          v[2] >= domain->y_max)) {
      in.problem("view", "view does not overlap the domain");
    }
  }
  if (r.particles == ParticleColouring::field && r.field == RenderField::schlieren &&
      in.valid("particles") && in.valid("field")) {
    in.problem("particles",
               "particles = \"field\" cannot colour particles by schlieren (a "
               "grid gradient); use \"region\" or another field");
  }
  return r;
}

std::vector<Lineout> read_lineouts(const toml::array* tables, const std::string& source,
                                   ProblemLog& log, const Domain* domain) {
  std::vector<Lineout> lineouts;
  if (!tables) return lineouts;
  for (std::size_t i = 0; i < tables->size(); ++i) {
    const toml::table* table = tables->get(i)->as_table();
    if (!table) continue;
    SectionReader in(lineout_section(), table, "[lineout." + std::to_string(i) + "]", source, log);
    lineouts.push_back(read_lineout(in, domain));
  }
  // Default names: the field; numbered (density-1, density-2) when several would share it.
  std::map<std::string, int> uses;
  for (const Lineout& l : lineouts) {
    uses[l.name.empty() ? std::string(render_field_name(l.field)) : l.name]++;
  }
  for (std::size_t i = 0; i < lineouts.size(); ++i) {
    if (!lineouts[i].name.empty()) continue;
    const std::string field(render_field_name(lineouts[i].field));
    lineouts[i].name = uses[field] > 1 ? field + "-" + std::to_string(i) : field;
  }
  return lineouts;
}

void write_render_controls(const RenderControls& r, SectionWriter& out) {
  out.boolean("frames", r.frames);
  out.string("field", render_field_name(r.field));
  out.string("scale", k_scale_names[static_cast<std::size_t>(r.scale)]);
  if (r.range) out.reals("range", *r.range);
  out.string("auto_range", k_auto_range_names[static_cast<std::size_t>(r.auto_range)]);
  out.string("colormap",
             std::string(colormap_scene_name(r.colormap)) + (r.colormap_reversed ? "_r" : ""));
  out.integer("width", r.width);
  out.integer("height", r.height);
  if (r.view) out.reals("view", *r.view);
  out.string("particles", k_particle_colouring_names[static_cast<std::size_t>(r.particles)]);
  out.string("particle_mode", k_particle_mode_names[static_cast<std::size_t>(r.particle_mode)]);
  out.integer("point_size", r.point_size);
  out.real("particle_opacity", r.particle_opacity);
  out.boolean("cell_overlay", r.cell_overlay);
  out.boolean("colour_bar", r.colour_bar);
  out.boolean("title", r.title);
  out.string("backend", k_backend_names[static_cast<std::size_t>(r.backend)]);
  out.integer("png_compression", r.png_compression);
}

std::string lineouts_text(const std::vector<Lineout>& lineouts) {
  std::string text;
  for (const Lineout& l : lineouts) {
    SectionWriter out(lineout_section());
    out.string("name", l.name);
    out.reals("start", l.start);
    out.reals("end", l.end);
    out.string("field", render_field_name(l.field));
    out.integer("samples", l.samples);
    out.boolean("log", l.log_axis);
    if (l.particle_distance) out.real("particle_distance", *l.particle_distance);
    out.boolean("reference", l.reference);
    out.integer("width", l.width);
    out.integer("height", l.height);
    (text += '\n') += out.text();
  }
  return text;
}

}  // namespace blast
