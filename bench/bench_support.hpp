#pragma once
// What every benchmark program shares: the machine it ran on and a per-call timer.

#include <functional>
#include <string>

namespace trady::bench {

/// Now, as "YYYY-MM-DD HH:MM:SS UTC".
std::string utc_date();
/// uname(2): "sysname release machine", with the kernel's version string before machine if asked.
std::string machine_description(bool include_version = false);
/// "model name (N logical CPUs in /proc/cpuinfo)", or "unknown (…)".
std::string cpu_model();
/// The 1, 5 and 15 minute load averages from /proc/loadavg, or "unknown".
std::string load_average();

/// Time of one call [µs]: the median and the fastest sample.
struct Timing {
  double median_us = 0.0;
  double fastest_us = 0.0;
};

/// Each of `repetitions` samples repeats `work` until it has run for at least `min_sample_s`
/// (std::chrono::steady_clock); returns the median and the fastest sample, per call.
Timing time_per_call(const std::function<void()>& work, int repetitions, double min_sample_s);

}  // namespace trady::bench
