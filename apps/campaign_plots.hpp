#pragma once
// Figures of a Monte Carlo campaign (`trady verify --runs N --out DIR`) and of a falsification's
// worst case (`trady falsify --out DIR`), drawn by gnuplot from CSV tables written beside them.
// Each figure comes as PNG (900×500) and SVG; the script stays in DIR to be edited and re-run.
// A missing or failing gnuplot is never an error: the outcome carries a warning for the caller.

#include <string>
#include <vector>

#include "gnuplot_text.hpp"
#include "mission_plots.hpp"
#include "trady/verification/campaign_report.hpp"
#include "trady/verification/falsification.hpp"

namespace trady::cli {

/// The data tables of a campaign's figures (written whether or not the figures are drawn).
inline constexpr const char* kSuccessByGustCsv = "success_by_gust.csv";
inline constexpr const char* kSuccessByNoiseCsv = "success_by_noise.csv";
inline constexpr const char* kSuccessByDownwashCsv = "success_by_downwash.csv";
inline constexpr const char* kDockingTimesCsv = "docking_times.csv";
inline constexpr const char* kCampaignPlotScript = "campaign_plots.gp";

/// Writes the four tables into `directory`: assembly success per bin of the gust σ scale, the
/// sensor-noise scale and the downwash gain scale (rates_by_parameter_csv), and one docking time per
/// captured run. Returns the paths written.
/// @throws std::runtime_error naming the path when a table cannot be written.
std::vector<std::string> write_campaign_tables(const std::string& directory, const CampaignReport& report);

/// The gnuplot script drawing, from those tables, success_vs_noise (gust and sensor noise),
/// success_vs_downwash (each bin's rate with its Wilson 95 % interval as error bars, the bin's
/// extent as x bars) and docking_times (a histogram with the paper's 3–15 s marked).
std::string campaign_plot_script(const CampaignReport& report);

/// Writes campaign_plots.gp and runs gnuplot in `directory` (after write_campaign_tables()).
PlotOutcome render_campaign_plots(const std::string& directory, const CampaignReport& report);

/// The images render_campaign_plots() draws (PNG), with captions, for report.md: the docking-time
/// histogram only when a run was captured.
std::vector<ReportFigure> campaign_figures(const CampaignReport& report);

/// The data table of a worst case: time_s,location,signal,checked,female_z_error_m,male_z_error_m.
inline constexpr const char* kWorstCaseTraceCsv = "worst_case_trace.csv";
inline constexpr const char* kWorstCasePlotScript = "worst_case.gp";

/// The table above, one row per sample of the trace (signal "nan" where the specification has none).
std::string worst_case_trace_csv(const SpecificationTrace& trace);

/// Writes worst_case.gp and runs gnuplot in `directory` (worst_case_trace.csv must be there):
/// worst_case_trace.{png,svg}, two panels over time — the specification's signal with its limit,
/// the samples it checks and the switch times; each unit's altitude error with the switch times.
PlotOutcome render_worst_case_plot(const std::string& directory, const SpecificationTrace& trace,
                                   const std::string& title);

}  // namespace trady::cli
