// Wall time, CPU time and peak memory of a stretch of work in this process (getrusage, and the
// kernel's resident-set high-water mark), for the cost columns of a study.
#pragma once

namespace blast::tools {

struct ResourceUse {
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;    ///< user + system, all threads
  double peak_rss_mib = 0.0;   ///< peak resident memory of the process during the stretch
  bool peak_is_stretch = true; ///< false: the peak could not be reset, it is the process's
};

/// Measures from construction to finish().
class ResourceMeter {
 public:
  /// Resets the kernel's peak-RSS mark (/proc/self/clear_refs, "5"; Linux >= 4.0) so that the
  /// peak seen at finish() belongs to this stretch, not to an earlier, bigger point.
  ResourceMeter();
  [[nodiscard]] ResourceUse finish() const;

 private:
  double wall_start_ = 0.0, cpu_start_ = 0.0;
  bool peak_reset_ = false;
};

}  // namespace blast::tools
