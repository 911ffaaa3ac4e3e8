#include "bench_support.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <vector>

namespace trady::bench {

std::string utc_date() {
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  return date;
}

std::string machine_description(bool include_version) {
  utsname u{};
  uname(&u);
  std::string text = std::string(u.sysname) + " " + u.release + " ";
  if (include_version) text += std::string(u.version) + " ";
  return text + u.machine;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  std::string model = "unknown";
  int processors = 0;
  while (std::getline(in, line)) {
    if (line.rfind("processor", 0) == 0) ++processors;
    if (model == "unknown" && line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 2);
    }
  }
  return model + " (" + std::to_string(processors) + " logical CPUs in /proc/cpuinfo)";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return in ? one + " " + five + " " + fifteen : std::string("unknown");
}

Timing time_per_call(const std::function<void()>& work, int repetitions, double min_sample_s) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> per_call_us;
  for (int r = 0; r < repetitions; ++r) {
    long calls = 0;
    const auto start = Clock::now();
    double elapsed = 0.0;
    do {
      work();
      ++calls;
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    } while (elapsed < min_sample_s);
    per_call_us.push_back(1e6 * elapsed / static_cast<double>(calls));
  }
  std::sort(per_call_us.begin(), per_call_us.end());
  return {per_call_us[per_call_us.size() / 2], per_call_us.front()};
}

}  // namespace trady::bench
