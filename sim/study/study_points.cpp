// The points of a study and their scenes: methods x resolutions x every axis that applies.
#include <algorithm>
#include <cstdio>

#include "scene/scene_parser.hpp"
#include "scene/section_io.hpp"
#include "study/study.hpp"

namespace blast {

const std::vector<double>& resolutions_of(const Study& study, Method method) {
  auto it = study.method_resolutions.find(method);
  return it != study.method_resolutions.end() ? it->second : study.resolutions;
}

std::vector<StudyPoint> study_points(const Study& study) {
  std::vector<StudyPoint> points;
  for (Method method : study.methods) {
    // The axes of this method, and every combination of their values (odometer order).
    std::vector<const StudyAxis*> axes;
    for (const auto& axis : study.axes) {
      if (axis.methods.empty() ||
          std::find(axis.methods.begin(), axis.methods.end(), method) != axis.methods.end()) {
        axes.push_back(&axis);
      }
    }
    for (double resolution : resolutions_of(study, method)) {
      std::vector<std::size_t> choice(axes.size(), 0);
      while (true) {
        StudyPoint p;
        p.method = method;
        p.resolution = resolution;
        p.overrides = study.overrides;
        p.overrides.push_back("scene.method=" + toml_quote(method_name(method)));
        p.overrides.push_back("domain.cell_size=" + toml_real(resolution));
        if (study.tube_rows && !study.tube_axis.empty()) {
          p.overrides.push_back("domain." + study.tube_axis + "=[" + toml_real(study.tube_low) +
                                ", " + toml_real(study.tube_low + *study.tube_rows * resolution) +
                                "]");
        }
        // The particles are an SPH run's resolution, also where the base scene sets them.
        if (method == Method::sph) p.overrides.push_back("sph.particle_spacing=" + toml_real(resolution));
        char dx[32];
        std::snprintf(dx, sizeof dx, "%.6g", resolution);
        p.label = std::string(method_name(method)) + " dx=" + dx;
        for (std::size_t a = 0; a < axes.size(); ++a) {
          const std::string& value = axes[a]->values[choice[a]];
          p.settings.emplace_back(axes[a]->key, value);
          p.overrides.push_back(axes[a]->key + "=" + value);
          p.label += " " + axes[a]->key + "=" + value;
        }
        points.push_back(std::move(p));
        // Next combination.
        std::size_t a = 0;
        while (a < axes.size() && ++choice[a] == axes[a]->values.size()) choice[a++] = 0;
        if (a == axes.size()) break;
      }
    }
  }
  return points;
}

Scene point_scene(const Study& study, const StudyPoint& point) {
  Scene scene = load_scene(study.scene_path, point.overrides);
  scene.output.progress = false;
  return scene;
}

}  // namespace blast
