#pragma once
// Figures of one mission run, drawn by gnuplot from the run's trace.csv.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "trady/robot/mission_report.hpp"

namespace trady::cli {

/// The gnuplot script that draws thrusts, altitude, paths_top, paths_side and robustness (each as
/// PNG, 1200×700, and SVG) from `trace.csv` in the script's working directory. `table` supplies the
/// column names (the script addresses columns by index and names them in comments and titles).
/// @throws std::out_of_range when the table lacks a column the plots need.
std::string mission_plot_script(const MissionTable& table, const MissionSummary& summary);

/// Where gnuplot is on PATH, or nothing.
std::optional<std::string> find_gnuplot();

struct PlotOutcome {
  bool rendered = false;
  std::vector<std::string> files;  ///< plots.gp and the images written
  std::string warning;             ///< why plots were skipped or failed (empty when rendered)
};

/// Writes `directory/plots.gp` and runs gnuplot on it in `directory` (gnuplot's messages go to
/// `directory/plots.log`). Never throws for a missing or failing gnuplot: the outcome says what
/// happened, and the caller prints the warning.
PlotOutcome render_mission_plots(const std::string& directory, const MissionTable& table,
                                 const MissionSummary& summary);

}  // namespace trady::cli
