// See resource_meter.hpp. ru_maxrss never goes down, so after a big point it would charge every
// smaller one with the big one's memory; VmHWM in /proc/self/status can be reset, so the
// meter uses it when the reset works, and says when it had to fall back to ru_maxrss.
#include "study/resource_meter.hpp"

#include <sys/resource.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

namespace blast::tools {
namespace {

double now() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

double cpu_now() {
  rusage use{};
  getrusage(RUSAGE_SELF, &use);
  auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return seconds(use.ru_utime) + seconds(use.ru_stime);
}

/// VmHWM in KiB, or -1.
double high_water_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      double kib = -1.0;
      fields >> kib;
      return kib;
    }
  }
  return -1.0;
}

}  // namespace

ResourceMeter::ResourceMeter() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  peak_reset_ = static_cast<bool>(clear) && high_water_kib() > 0.0;
  wall_start_ = now();
  cpu_start_ = cpu_now();
}

ResourceUse ResourceMeter::finish() const {
  ResourceUse use;
  use.wall_seconds = now() - wall_start_;
  use.cpu_seconds = cpu_now() - cpu_start_;
  const double hwm = peak_reset_ ? high_water_kib() : -1.0;
  if (hwm > 0.0) {
    use.peak_rss_mib = hwm / 1024.0;
  } else {
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    use.peak_rss_mib = static_cast<double>(r.ru_maxrss) / 1024.0;  // KiB on Linux
    use.peak_is_stretch = false;
  }
  return use;
}

}  // namespace blast::tools
