// `blast inspect FILE.h5`: a summary of one state file (scene, time, step, sizes, the range of
// every field). A file that is not a complete state of a known format gets one clear error line
// naming the file and the problem, and exit code 1.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "io/state_reader.hpp"

namespace blast::tools {
namespace {

/// "min .. max", with the count of non-finite values when there are any.
template <class T>
std::string range_text(const std::vector<T>& values) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  std::size_t bad = 0;
  for (T v : values) {
    const double x = static_cast<double>(v);
    if (!std::isfinite(x)) {
      ++bad;
      continue;
    }
    low = std::min(low, x);
    high = std::max(high, x);
  }
  char buffer[96];
  if (bad == values.size()) {
    std::snprintf(buffer, sizeof buffer, "%s", values.empty() ? "(empty)" : "(no finite values)");
  } else {
    std::snprintf(buffer, sizeof buffer, "%-22.15g %.15g", low, high);
  }
  std::string text = buffer;
  if (bad > 0 && bad < values.size()) text += "  (" + std::to_string(bad) + " not finite)";
  return text;
}

std::string field_line(const std::string& name, const std::string& range) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "    %-18s ", name.c_str());
  return buffer + range + "\n";
}

std::string region_counts(const std::vector<std::int8_t>& region,
                          const std::vector<std::pair<int, const char*>>& names) {
  std::ostringstream out;
  bool first = true;
  std::size_t known = 0;
  for (const auto& [value, name] : names) {
    const auto count = std::count(region.begin(), region.end(), static_cast<std::int8_t>(value));
    known += static_cast<std::size_t>(count);
    out << (first ? "" : ", ") << name << " " << count;
    first = false;
  }
  if (known != region.size()) out << ", other " << region.size() - known;
  return out.str();
}

std::string summary(const std::string& path, const LoadedState& s) {
  const StateMetadata& m = s.metadata;
  const StateSnapshot& snap = s.snapshot;
  std::ostringstream out;
  out.precision(15);
  out << path << "\n"
      << "  scene        " << (m.scene_name.empty() ? "(unnamed)" : m.scene_name) << " (method "
      << (m.method.empty() ? "?" : m.method) << ", " << m.scene_text.size()
      << " bytes of scene text)\n"
      << "  format       " << m.format_version << ", written by blast " << m.code_version;
  if (m.threads > 0) out << " on " << m.threads << " threads";
  out << "\n";
  if (!m.build.empty()) out << "  build        " << m.build << "\n";
  out << "  time         " << snap.time << "\n"
      << "  step         " << snap.step << " (last dt " << snap.dt << ")\n";
  if (const auto& g = snap.grid) {
    out << "  grid         " << g->nx << " x " << g->ny << " cells of " << g->dx << " x " << g->dy
        << ", origin (" << g->x_min << ", " << g->y_min << "), gamma " << snap.gamma << "\n"
        << field_line("field", "min                    max");
    const std::pair<const char*, const std::vector<double>*> conserved[] = {
        {"density", &g->density},
        {"momentum_x", &g->momentum_x},
        {"momentum_y", &g->momentum_y},
        {"energy", &g->energy}};
    for (const auto& [name, values] : conserved) out << field_line(name, range_text(*values));
    for (const NamedGridField& f : s.extra_grid_fields) {
      out << field_line(f.name, range_text(f.values));
    }
    if (!g->region.empty()) {
      out << field_line(
          "region",
          region_counts(g->region, {{0, "fvm only"}, {1, "sph boundary"}, {2, "sph active"}}));
    }
  } else {
    out << "  grid         none\n";
  }
  if (const auto& p = snap.particles) {
    out << "  particles    " << p->id.size() << "\n";
    const std::pair<const char*, const std::vector<double>*> fields[] = {
        {"position_x", &p->position_x},
        {"position_y", &p->position_y},
        {"velocity_x", &p->velocity_x},
        {"velocity_y", &p->velocity_y},
        {"density", &p->density},
        {"pressure", &p->pressure},
        {"internal_energy", &p->internal_energy},
        {"mass", &p->mass},
        {"smoothing_length", &p->smoothing_length}};
    for (const auto& [name, values] : fields) out << field_line(name, range_text(*values));
    out << field_line("id", range_text(p->id));
    if (p->next_id) out << field_line("next id", std::to_string(*p->next_id));
    out << field_line("region",
                      region_counts(p->region, {{1, "boundary"}, {2, "active"}, {3, "injected"}}));
  } else {
    out << "  particles    none\n";
  }
  return out.str();
}

}  // namespace

void add_inspect_command(CLI::App& app, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto* command = app.add_subcommand(
      "inspect", "Summarise HDF5 state files: scene, time, step, sizes, range of every field");
  command->add_option("files", *files, "State files (runs/<scene>/states/state_<step>.h5)")
      ->required();
  command->callback([files, &exit_code] {
    for (const std::string& path : *files) {
      try {
        std::cout << summary(path, read_state_file(path));
      } catch (const StateFileError& e) {
        std::cerr << "error: " << e.what() << "\n";
        exit_code = 1;
      }
    }
  });
}

}  // namespace blast::tools
