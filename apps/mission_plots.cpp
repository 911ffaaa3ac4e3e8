#include "mission_plots.hpp"

#include "gnuplot_text.hpp"

#include <unistd.h>

#include <sys/wait.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace trady::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kRotors = 8;
constexpr double kRobustnessClip = 2.0;

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// trace.csv is time_s, location, then the table's columns after time_s: gnuplot's (1-based) index
// of table column c ≥ 1 is c + 2.
struct Columns {
  explicit Columns(const MissionTable& t) : table(t) {}
  const MissionTable& table;
  [[nodiscard]] int operator()(const std::string& name) const { return static_cast<int>(table.column(name)) + 2; }
};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] bool valid() const { return lo <= hi; }
  [[nodiscard]] double centre() const { return 0.5 * (lo + hi); }
  [[nodiscard]] double span() const { return hi - lo; }
};

// x and y ranges with equal scale that fill a plot area of aspect `width : height`, with padding.
std::string equal_scale_ranges(Range x, Range y, double width, double height) {
  if (!x.valid()) x = {-1.0, 1.0};
  if (!y.valid()) y = {-1.0, 1.0};
  const double scale = std::max({x.span() / width, y.span() / height, 0.1 / height}) * 1.15;
  return "set xrange [" + fixed(x.centre() - 0.5 * scale * width, 3) + ":" +
         fixed(x.centre() + 0.5 * scale * width, 3) + "]\nset yrange [" + fixed(y.centre() - 0.5 * scale * height, 3) +
         ":" + fixed(y.centre() + 0.5 * scale * height, 3) + "]\nset size ratio -1\n";
}

Range column_range(const MissionTable& table, const std::string& a, const std::string& b) {
  Range r;
  const std::size_t ia = table.column(a);
  const std::size_t ib = table.column(b);
  for (const auto& row : table.rows) {
    if (ia < row.size()) r.add(row[ia]);
    if (ib < row.size()) r.add(row[ib]);
  }
  return r;
}

// A light background colour per location (the abort locations in red).
std::string location_colour(const std::string& location) {
  if (location == "standby") return "#fff5cc";
  if (location == "approach") return "#dcebfa";
  if (location == "docking") return "#d5f0d5";
  if (location == "to_assembled" || location == "to_unit") return "#ffe3c7";
  if (location == "assembled") return "#e6f5e6";
  if (location == "undocking") return "#eadcf5";
  if (location == "separation") return "#d9f3f3";
  if (location == "complete") return "#ccf0cc";
  if (location == "abort" || location == "abort_docked") return "#f8d0d0";
  return "#f0f0f0";  // separated and anything else
}

std::string switch_name(const SwitchSummary& w) { return w.to_assembled ? "docking" : "undocking"; }

// One figure in both formats: `body` is run once per format, after the terminal and output are set.
void figure(std::ostream& gp, const std::string& name, const std::string& comment, const std::string& settings,
            const std::string& body) {
  gp << "\n# --- " << name << ": " << comment << "\n";
  gp << "reset\n@common\n" << settings;
  gp << "do for [format in formats] {\n  eval terminal(format)\n  set output " << gnuplot_string(name + ".")
     << ".format\n";
  std::istringstream lines(body);
  for (std::string line; std::getline(lines, line);) gp << "  " << line << '\n';
  gp << "  set output\n}\n";
}

}  // namespace

std::string mission_plot_script(const MissionTable& table, const MissionSummary& summary) {
  const Columns col(table);
  const int time = 1;
  const int desired1 = col("desired1");
  for (int i = 2; i <= kRotors; ++i) {  // the script addresses desired1..8 as consecutive columns
    if (col("desired" + std::to_string(i)) != desired1 + i - 1) {
      throw std::out_of_range("mission table: desired1..desired8 are not consecutive columns");
    }
  }
  const int female_error = col("female_z_error");
  const int male_error = col("male_z_error");
  const int fx = col("female_x"), fy = col("female_y"), fz = col("female_z");
  const int mx = col("male_x"), my = col("male_y"), mz = col("male_z");
  const int rob1 = col("robustness_1"), rob2 = col("robustness_2");

  std::ostringstream gp;
  gp << "# Figures of the TRADY mission '" << summary.name << "' (seed " << summary.seed << ", " << summary.semantics
     << " guards, outcome " << summary.outcome << "), written by `trady simulate`.\n"
     << "# Edit and re-run in this directory:  gnuplot plots.gp\n"
     << "# Data: trace.csv, one row per output or jump sample; the columns used here are\n"
     << "#   " << time << " time_s, " << desired1 << "-" << desired1 + kRotors - 1 << " desired1-8 [N], "
     << female_error << " female_z_error, " << male_error << " male_z_error [m],\n"
     << "#   " << fx << "/" << fy << "/" << fz << " female_x/y/z, " << mx << "/" << my << "/" << mz
     << " male_x/y/z [m], " << rob1 << " robustness_1, " << rob2 << " robustness_2.\n\n"
     << "set encoding utf8\n"
     << "formats = \"png svg\"\n"
     << "terminal(f) = f eq \"png\" ? \"set terminal pngcairo size 1200,700 noenhanced font 'Sans,10'\" \\\n"
     << "                        : \"set terminal svg size 1200,700 dynamic noenhanced background rgb 'white' "
        "font 'Sans,10'\"\n"
     << "common = \"set datafile separator ','; set datafile columnheaders; set datafile missing 'nan'; set grid; "
        "set autoscale xfix; "
        "set key outside right top\"\n"
     << "lambda_max = " << summary.max_thrust_n << "  # rotor limit [N]\n"
     << "clip(v) = v > " << kRobustnessClip << " ? " << kRobustnessClip << " : (v < " << -kRobustnessClip << " ? "
     << -kRobustnessClip << " : v)\n";

  // Rotor thrusts: one panel per switch, ±window around it (the whole run without switches).
  {
    std::ostringstream body;
    const std::size_t panels = std::max<std::size_t>(1, summary.switches.size());
    const std::size_t columns = std::min<std::size_t>(2, panels);
    const std::size_t rows = (panels + columns - 1) / columns;
    body << "set multiplot layout " << rows << "," << columns << " title "
         << gnuplot_string("desired rotor thrusts (before saturation) — " + summary.name) << "\n";
    for (std::size_t p = 0; p < panels; ++p) {
      if (summary.switches.empty()) {
        body << "set title \"whole run (no controller switch)\"\nset xrange [*:*]\nunset arrow\n";
      } else {
        const SwitchSummary& w = summary.switches[p];
        body << "set title "
             << gnuplot_string(switch_name(w) + " switch at " + fixed(w.time_s, 2) + " s: Σλ " +
                               fixed(w.total_before_n, 1) + " → " + fixed(w.total_new_applied_n, 1) + " N")
             << "\nset xrange [" << fixed(w.time_s - kSwitchWindow_s, 3) << ":" << fixed(w.time_s + kSwitchWindow_s, 3)
             << "]\nunset arrow\nset arrow from " << fixed(w.time_s, 4) << ", graph 0 to " << fixed(w.time_s, 4)
             << ", graph 1 nohead dt 2 lw 1.5 lc rgb 'gray30'\n";
      }
      body << "plot for [i=0:" << kRotors - 1 << "] 'trace.csv' using " << time << ":(column(" << desired1
           << "+i)) with lines lw 1.5 lc rgb word(rotor_colours, i+1) \\\n"
           << "       title (i < 4 ? sprintf(\"female %d\", i+1) : sprintf(\"male %d\", i-3)), \\\n"
           << "     lambda_max with lines dt 2 lw 2.5 lc rgb 'black' title \"λ_max\"\n";
    }
    body << "unset multiplot\n";
    figure(gp, "thrusts", "desired thrust of the 8 rotors around each controller switch",
           "set xlabel \"time [s]\"\nset ylabel \"thrust [N]\"\nset key inside top center horizontal maxrows 2 "
           "font ',8' opaque\n"
           "set yrange [0:*]\nset offsets graph 0, 0, 0.15, 0  # head room above λ_max for the key\n"
           "# female rotors in blues and greens, male rotors in reds and browns\n"
           "rotor_colours = \"#1f77b4 #17becf #2ca02c #9467bd #ff7f0e #d62728 #e377c2 #8c564b\"\n",
           body.str());
  }

  // Altitude error of each unit, with the switches marked.
  {
    std::ostringstream settings;
    settings << "set title " << gnuplot_string("altitude error (z − z_start) — " + summary.name)
             << "\nset xlabel \"time [s]\"\nset ylabel \"altitude error [m]\"\n";
    for (const SwitchSummary& w : summary.switches) {
      settings << "set arrow from " << fixed(w.time_s, 4) << ", graph 0 to " << fixed(w.time_s, 4)
               << ", graph 1 nohead dt 2 lc rgb 'gray30'\n"
               << "set label " << gnuplot_string(switch_name(w)) << " at " << fixed(w.time_s, 4)
               << ", graph 0.97 rotate by 90 right offset 1,0 font ',9'\n";
    }
    std::ostringstream body;
    body << "plot 'trace.csv' using " << time << ":" << female_error << " with lines lw 1.5 title \"female\", \\\n"
         << "     '' using " << time << ":" << male_error << " with lines lw 1.5 title \"male\"\n";
    figure(gp, "altitude", "altitude error of both units; dashed lines at the controller switches", settings.str(),
           body.str());
  }

  // Paths, seen from above and from the side, with equal axis scales.
  {
    const Range x = column_range(table, "female_x", "male_x");
    const auto path_figure = [&](const std::string& name, const std::string& view, const std::string& vertical, int fv,
                                 int mv, const Range& v) {
      std::ostringstream settings;
      settings << "set title " << gnuplot_string("paths, " + view + " — " + summary.name) << "\nset xlabel \"x [m]\"\n"
               << "set ylabel " << gnuplot_string(vertical + " [m]") << '\n'
               << equal_scale_ranges(x, v, 1000.0, 580.0);
      std::ostringstream body;
      body << "plot 'trace.csv' using " << fx << ":" << fv << " with lines lw 1.5 lc 1 title \"female\", \\\n"
           << "     '' using " << mx << ":" << mv << " with lines lw 1.5 lc 2 title \"male\", \\\n"
           << "     '' every ::0::0 using " << fx << ":" << fv << " with points pt 7 ps 1.5 lc 1 title \"start\", \\\n"
           << "     '' every ::0::0 using " << mx << ":" << mv << " with points pt 7 ps 1.5 lc 2 notitle\n";
      figure(gp, name, "CoG paths of both units (" + view + "), dots at the start", settings.str(), body.str());
    };
    path_figure("paths_top", "top view (x–y)", "y", fy, my, column_range(table, "female_y", "male_y"));
    path_figure("paths_side", "side view (x–z)", "z", fz, mz, column_range(table, "female_z", "male_z"));
  }

  // Robustness of #1 and #2 with the location sequence.
  {
    std::ostringstream settings;
    settings << "set title "
             << gnuplot_string("robustness of #1 (alignment) and #2 (docking), clipped to ±" +
                               fixed(kRobustnessClip, 0) + " — " + summary.name)
             << "\nset xlabel \"time [s]\"\nset ylabel \"robustness (> 0: condition holds)\"\n"
             << "set yrange [" << -kRobustnessClip - 0.1 << ":" << kRobustnessClip + 0.1 << "]\n"
             << "set key outside right bottom\n";
    // Each stay shaded in its location's colour; a name where there is room for it.
    const double span = summary.visits.empty() ? 1.0 : summary.visits.back().leave_s - summary.visits.front().enter_s;
    double last_label = -std::numeric_limits<double>::infinity();
    int object = 1;
    for (const LocationVisit& v : summary.visits) {
      settings << "set object " << object++ << " rect from " << fixed(v.enter_s, 4) << ", graph 0 to "
               << fixed(v.leave_s, 4) << ", graph 1 fc rgb '" << location_colour(v.location)
               << "' fs solid 1.0 noborder behind\n";
      if (v.enter_s - last_label >= 0.018 * span) {
        settings << "set label " << gnuplot_string(v.location) << " at " << fixed(v.enter_s, 4)
                 << ", graph 0.98 rotate by 90 right offset 1,0 font ',8' tc rgb 'gray20'\n";
        last_label = v.enter_s;
      }
    }
    std::ostringstream body;
    body << "plot 'trace.csv' using " << time << ":(clip(column(" << rob1 << "))) with lines lw 1.5 title \"#1\", \\\n"
         << "     '' using " << time << ":(clip(column(" << rob2 << "))) with lines lw 1.5 title \"#2\", \\\n"
         << "     0 with lines lc rgb 'black' notitle\n";
    figure(gp, "robustness", "robustness of the docking conditions over the location sequence (shaded)", settings.str(),
           body.str());
  }
  return gp.str();
}

std::optional<std::string> find_gnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::istringstream entries(path);
  for (std::string dir; std::getline(entries, dir, ':');) {
    if (dir.empty()) dir = ".";
    const fs::path candidate = fs::path(dir) / "gnuplot";
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return std::nullopt;
}

PlotOutcome render_mission_plots(const std::string& directory, const MissionTable& table,
                                 const MissionSummary& summary) {
  PlotOutcome outcome;
  const fs::path dir(directory);
  std::string script;
  try {
    script = mission_plot_script(table, summary);
  } catch (const std::exception& e) {
    outcome.warning = std::string("plots skipped: ") + e.what();
    return outcome;
  }
  const fs::path script_path = dir / "plots.gp";
  {
    std::ofstream file(script_path, std::ios::trunc);
    file << script;
    file.close();
    if (!file) {
      outcome.warning = "plots skipped: cannot write " + script_path.string();
      return outcome;
    }
  }
  outcome.files.push_back(script_path.string());

  const std::optional<std::string> gnuplot = find_gnuplot();
  if (!gnuplot) {
    outcome.warning =
        "gnuplot not found on PATH; plots skipped (install gnuplot and run `gnuplot plots.gp` in " + dir.string() + ")";
    return outcome;
  }
  const std::string command =
      "cd " + shell_quoted(dir.string()) + " && " + shell_quoted(*gnuplot) + " plots.gp > plots.log 2>&1";
  const int status = std::system(command.c_str());
  const bool ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok) {
    outcome.warning = "gnuplot failed on " + script_path.string() + "; see " + (dir / "plots.log").string();
    return outcome;
  }
  std::error_code ec;
  if (fs::file_size(dir / "plots.log", ec) == 0 && !ec) fs::remove(dir / "plots.log", ec);
  for (const char* name : {"thrusts", "altitude", "paths_top", "paths_side", "robustness"}) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path image = dir / (std::string(name) + ext);
      if (fs::exists(image, ec)) {
        outcome.files.push_back(image.string());
      } else if (outcome.warning.empty()) {
        outcome.warning = "gnuplot did not write " + image.string() + "; see " + (dir / "plots.log").string();
      }
    }
  }
  outcome.rendered = outcome.warning.empty();
  return outcome;
}

}  // namespace trady::cli
