#include "campaign_plots.hpp"

#include <sys/wait.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "mission_outputs.hpp"
#include "text_table.hpp"
#include "trady/automata/text_format.hpp"

namespace trady::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSuccessVsNoise = "success_vs_noise";
constexpr const char* kSuccessVsDownwash = "success_vs_downwash";
constexpr const char* kDockingTimes = "docking_times";
constexpr const char* kWorstCaseTrace = "worst_case_trace";

// The preamble of every script here: both formats at `size` ("width,height" in pixels), CSV input
// with headers. "nan" cells are read as NaN (not declared missing), so a line breaks there.
std::string preamble(const std::string& what, const std::string& script, const std::string& size) {
  return "# " + what + "\n# Edit and re-run in this directory:  gnuplot " + script +
         "\n"
         "set encoding utf8\n"
         "formats = \"png svg\"\n"
         "terminal(f) = f eq \"png\" ? \"set terminal pngcairo size " +
         size + " noenhanced font 'Sans,10'\" \\\n                        : \"set terminal svg size " + size +
         " dynamic noenhanced background rgb 'white' font 'Sans,10'\"\n"
         "common = \"set datafile separator ','; set datafile columnheaders; set grid\"\n";
}

// One figure in both formats: `body` runs once per format, after the terminal and output are set.
void figure(std::ostream& gp, const std::string& name, const std::string& settings, const std::string& body) {
  gp << "\n# --- " << name << "\nreset\n@common\n" << settings;
  gp << "do for [format in formats] {\n  eval terminal(format)\n  set output "
     << gnuplot_string(std::string(name) + ".") << ".format\n";
  std::istringstream lines(body);
  for (std::string line; std::getline(lines, line);) gp << "  " << line << '\n';
  gp << "  set output\n}\n";
}

// A bin width from 0.1, 0.2, 0.5, 1, 2, 5, … giving at most 30 bins over the span.
double histogram_bin_width(double span) {
  for (double scale = 0.1;; scale *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (span / (m * scale) <= 30.0) return m * scale;
    }
  }
}

const RatesByParameter* rates_of(const CampaignReport& r, CampaignParameter parameter) {
  for (const RatesByParameter& p : r.assembly_by_parameter) {
    if (p.parameter == parameter) return &p;
  }
  return nullptr;
}

// Writes `script` as directory/script_name and runs gnuplot on it there; the outcome lists the
// script and the images (name.png, name.svg for each of `images`) or says what went wrong.
PlotOutcome run_gnuplot(const fs::path& dir, const std::string& script_name, const std::string& script,
                        const std::vector<std::string>& images) {
  PlotOutcome outcome;
  const fs::path script_path = dir / script_name;
  try {
    write_file_atomically(script_path.string(), script);
  } catch (const std::exception& e) {
    outcome.warning = std::string("plots skipped: ") + e.what();
    return outcome;
  }
  outcome.files.push_back(script_path.string());
  const std::optional<std::string> gnuplot = find_gnuplot();
  if (!gnuplot) {
    outcome.warning = "gnuplot not found on PATH; plots skipped (install gnuplot and run `gnuplot " + script_name +
                      "` in " + dir.string() + ")";
    return outcome;
  }
  const std::string log = fs::path(script_name).stem().string() + ".log";
  const std::string command = "cd " + shell_quoted(dir.string()) + " && " + shell_quoted(*gnuplot) + " " +
                              shell_quoted(script_name) + " > " + shell_quoted(log) + " 2>&1";
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    outcome.warning = "gnuplot failed on " + script_path.string() + "; see " + (dir / log).string();
    return outcome;
  }
  std::error_code ec;
  if (fs::file_size(dir / log, ec) == 0 && !ec) fs::remove(dir / log, ec);
  for (const std::string& name : images) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path image = dir / (name + ext);
      if (fs::exists(image, ec)) {
        outcome.files.push_back(image.string());
      } else if (outcome.warning.empty()) {
        outcome.warning = "gnuplot did not write " + image.string() + "; see " + (dir / log).string();
      }
    }
  }
  outcome.rendered = outcome.warning.empty();
  return outcome;
}

// Settings shared by the two success plots: the y axis, the overall rate and the paper's 13/15.
std::string success_axes(const CampaignReport& r, const std::string& xlabel, const UniformRange& range) {
  const double pad = std::max(0.05, 0.04 * (range.hi - range.lo));
  std::ostringstream s;
  s << "set xlabel " << gnuplot_string(xlabel) << "\nset ylabel \"assembly success (probe captured)\"\n"
    << "set xrange [" << format_number(range.lo - pad) << ":" << format_number(range.hi + pad) << "]\n"
    << "set yrange [0:1.08]\nset ytics 0.1\nset key outside right top\n"
    << "overall = " << format_number(r.assembly.rate())
    << "\npaper = " << format_number(static_cast<double>(kPaperAssemblySuccesses) / kPaperTrials) << "\n";
  return s.str();
}

std::string campaign_title(const CampaignReport& r, const std::string& what) {
  return what + " — " + std::to_string(r.runs) + " runs of '" + r.scenario + "', seed " + std::to_string(r.seed) +
         "; bars: bin extent and Wilson 95 %";
}

std::string shade_windows(const SpecificationTrace& t) {
  std::ostringstream s;
  int object = 1;
  for (const auto& [lo, hi] : t.windows_s) {
    s << "set object " << object++ << " rect from " << format_number(lo) << ", graph 0 to " << format_number(hi)
      << ", graph 1 fc rgb '#e6f0fa' fs solid 1.0 noborder behind\n";
  }
  for (double ts : t.switch_times_s) {
    s << "set arrow from " << format_number(ts) << ", graph 0 to " << format_number(ts)
      << ", graph 1 nohead dt 2 lw 1.5 lc rgb 'gray30'\n";
  }
  return s.str();
}

}  // namespace

std::vector<std::string> write_campaign_tables(const std::string& directory, const CampaignReport& report) {
  const fs::path dir(directory);
  std::vector<std::string> written;
  const std::pair<CampaignParameter, const char*> tables[] = {
      {CampaignParameter::kGustSigmaScale, kSuccessByGustCsv},
      {CampaignParameter::kNoiseScale, kSuccessByNoiseCsv},
      {CampaignParameter::kInteractionGainScale, kSuccessByDownwashCsv}};
  for (const auto& [parameter, file] : tables) {
    if (const RatesByParameter* rates = rates_of(report, parameter)) {
      write_file_atomically((dir / file).string(), rates_by_parameter_csv(*rates));
      written.push_back((dir / file).string());
    }
  }
  std::string times = "docking_time_s\n";
  for (double t : report.docking_times_s) times += format_number(t) + '\n';
  write_file_atomically((dir / kDockingTimesCsv).string(), times);
  written.push_back((dir / kDockingTimesCsv).string());
  return written;
}

std::string campaign_plot_script(const CampaignReport& r) {
  std::ostringstream gp;
  gp << preamble(
      "Figures of the Monte Carlo campaign of '" + gnuplot_comment(r.scenario) + "' (" + std::to_string(r.runs) +
          " runs, seed " + std::to_string(r.seed) + "), written by `trady verify`.\n# Data: " + kSuccessByGustCsv +
          ", " + kSuccessByNoiseCsv + ", " + kSuccessByDownwashCsv + " (columns " +
          "bin_lo, bin_hi, bin_centre, runs, captured, rate, wilson_lower, wilson_upper, …), " + kDockingTimesCsv,
      kCampaignPlotScript, "900,500");
  // Columns of the success tables: 1 bin_lo, 2 bin_hi, 3 bin_centre, 4 runs, 5 captured, 6 rate,
  // 7 wilson_lower, 8 wilson_upper.
  const std::string reference_lines =
      "overall with lines dt 3 lw 1.5 lc rgb 'gray40' title sprintf(\"all runs (%.3f)\", overall), \\\n"
      "     paper with lines dt 2 lw 1.5 lc rgb 'black' title \"paper 13/15\"";
  if (const RatesByParameter* gust = rates_of(r, CampaignParameter::kGustSigmaScale)) {
    const RatesByParameter* noise = rates_of(r, CampaignParameter::kNoiseScale);
    UniformRange range = gust->range;
    if (noise != nullptr) range = {std::min(range.lo, noise->range.lo), std::max(range.hi, noise->range.hi)};
    std::ostringstream body;
    // The two series are drawn 1 % of the range apart so that their bars do not hide each other.
    const std::string shift = format_number(0.01 * (range.hi - range.lo));
    body << "plot '" << kSuccessByGustCsv << "' using ($3-" << shift
         << "):6:1:2:7:8 with xyerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#1f77b4' title \"gust σ scale\", \\\n";
    if (noise != nullptr) {
      body << "     '" << kSuccessByNoiseCsv << "' using ($3+" << shift
           << "):6:1:2:7:8 with xyerrorbars pt 5 ps 1.1 lw 1.5 lc rgb '#ff7f0e' title \"sensor-noise scale\", \\\n";
    }
    body << "     " << reference_lines << "\n";
    figure(gp, kSuccessVsNoise,
           "set title " + gnuplot_string(campaign_title(r, "success vs gust and noise level")) + "\n" +
               success_axes(r, "drawn scale (× the scenario's gust σ / sensor noise)", range),
           body.str());
  }
  if (const RatesByParameter* downwash = rates_of(r, CampaignParameter::kInteractionGainScale)) {
    std::ostringstream body;
    body << "plot '" << kSuccessByDownwashCsv
         << "' using 3:6:1:2:7:8 with xyerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#2ca02c' title \"downwash gain scale\", "
            "\\\n"
         << "     '' using 3:(column(8) + 0.03):(sprintf(\"%d/%d\", column(5), column(4))) with labels font ',9' "
            "notitle, \\\n"
         << "     " << reference_lines << "\n";
    figure(gp, kSuccessVsDownwash,
           "set title " + gnuplot_string(campaign_title(r, "success vs downwash strength")) + "\n" +
               success_axes(r, "drawn downwash gain scale (× the scenario's gain_n)", downwash->range),
           body.str());
  }
  if (r.docking_time_s.count > 0) {
    const double lo = std::min(r.docking_time_s.min, kPaperDockingMin_s);
    const double hi = std::max(r.docking_time_s.max, kPaperDockingMax_s);
    const double width = histogram_bin_width(hi - lo);
    std::map<long, long> bins;  // as gnuplot's bin() below
    for (double t : r.docking_times_s) ++bins[static_cast<long>(std::floor(t / width))];
    long tallest = 0;
    for (const auto& [bin, count] : bins) tallest = std::max(tallest, count);
    std::ostringstream settings;
    settings << "binwidth = " << format_number(width) << "\nbin(x) = binwidth * floor(x / binwidth) + binwidth / 2.0\n"
             << "set style fill solid 0.6 border -1\nset boxwidth binwidth * 0.95\nunset grid\nset grid ytics\n"
             << "set xrange [" << format_number(width * std::floor(lo / width) - width) << ":"
             << format_number(width * std::ceil(hi / width) + width) << "]\nset yrange [0:*]\n"
             << "set offsets 0, 0, graph 0.08, 0\n"
             << (tallest <= 10 ? "set ytics 1\n" : "")
             << "set xlabel \"docking time, assemble command → capture [s]\"\n"
             << "set ylabel \"runs\"\nset title "
             << gnuplot_string(std::to_string(r.docking_time_s.count) + " captured runs of " + std::to_string(r.runs) +
                               "; dashed lines: the paper's 3–15 s")
             << "\nset arrow 1 from " << format_number(kPaperDockingMin_s) << ", graph 0 to "
             << format_number(kPaperDockingMin_s) << ", graph 1 nohead dt 2 lw 2 lc rgb 'gray30'\nset arrow 2 from "
             << format_number(kPaperDockingMax_s) << ", graph 0 to " << format_number(kPaperDockingMax_s)
             << ", graph 1 nohead dt 2 lw 2 lc rgb 'gray30'\n";
    figure(gp, kDockingTimes, settings.str(),
           std::string("plot '") + kDockingTimesCsv +
               "' using (bin($1)):(1.0) smooth freq with boxes lc rgb '#4a7ebb' notitle\n");
  }
  return gp.str();
}

std::vector<ReportFigure> campaign_figures(const CampaignReport& report) {
  std::vector<ReportFigure> figures;
  if (rates_of(report, CampaignParameter::kGustSigmaScale) != nullptr) {
    figures.push_back({std::string(kSuccessVsNoise) + ".png",
                       "Assembly success by drawn gust σ scale and sensor-noise scale (Wilson 95 % intervals)"});
  }
  if (rates_of(report, CampaignParameter::kInteractionGainScale) != nullptr) {
    figures.push_back({std::string(kSuccessVsDownwash) + ".png",
                       "Assembly success by drawn downwash gain scale (Wilson 95 % intervals)"});
  }
  if (report.docking_time_s.count > 0) {
    figures.push_back({std::string(kDockingTimes) + ".png", "Docking times of the captured runs"});
  }
  return figures;
}

PlotOutcome render_campaign_plots(const std::string& directory, const CampaignReport& report) {
  std::vector<std::string> images;
  for (const ReportFigure& f : campaign_figures(report)) images.push_back(fs::path(f.file).stem().string());
  return run_gnuplot(fs::path(directory), kCampaignPlotScript, campaign_plot_script(report), images);
}

std::string worst_case_trace_csv(const SpecificationTrace& t) {
  std::ostringstream o;
  o << "time_s,location,signal,checked,female_z_error_m,male_z_error_m\n";
  for (std::size_t i = 0; i < t.time_s.size(); ++i) {
    o << format_number(t.time_s[i]) << ',' << (i < t.locations.size() ? t.locations[i] : std::string()) << ','
      << (std::isfinite(t.signal[i]) ? format_number(t.signal[i]) : std::string("nan")) << ',' << (t.checked[i] ? 1 : 0)
      << ',' << format_number(t.female_z_error_m[i]) << ',' << format_number(t.male_z_error_m[i]) << '\n';
  }
  return o.str();
}

PlotOutcome render_worst_case_plot(const std::string& directory, const SpecificationTrace& t,
                                   const std::string& title) {
  const bool altitude = t.spec == FalsificationSpec::kAltitudeAfterSwitch;
  std::ostringstream gp;
  gp << preamble("The worst case of a falsification, replayed, written by `trady falsify`.\n# Data: " +
                     std::string(kWorstCaseTraceCsv) +
                     " (1 time_s, 2 location, 3 signal, 4 checked, 5 female_z_error_m, 6 male_z_error_m)",
                 kWorstCasePlotScript, "1000,800");
  std::ostringstream settings;
  settings << "limit = " << format_number(t.limit) << "\nchecked(v, c) = c > 0 ? v : NaN\n";
  std::ostringstream body;
  body << "set multiplot layout 2,1 title " << gnuplot_string(title) << "\n"
       << shade_windows(t) << "set key outside right top\n"
       << "set xlabel \"time [s]\"\nset rmargin at screen 0.74\n";
  if (!t.time_s.empty())
    body << "set xrange [" << format_number(t.time_s.front()) << ":" << format_number(t.time_s.back()) << "]\n";
  if (altitude) {
    body << "set ylabel \"mean altitude error [m]\"\n"
         << (t.windows_s.empty()
                 ? "set title \"the specification's signal — no controller switch: the pair never docked (robustness "
                   "= −limit)\"\n"
                 : "set title \"the specification's signal (shaded: the 5 s after each switch, where |error| ≤ limit "
                   "must hold)\"\n")
         << "plot '" << kWorstCaseTraceCsv
         << "' using 1:($3) with lines lw 1 lc rgb 'gray50' title \"mean altitude error\", \\\n"
         << "     '' using 1:(checked($3, $4)) with lines lw 2.5 lc rgb '#d62728' title \"checked\", \\\n"
         << "     limit with lines dt 2 lw 2 lc rgb 'black' title sprintf(\"±limit (%.3f m)\", limit), \\\n"
         << "     -limit with lines dt 2 lw 2 lc rgb 'black' notitle\n";
  } else {
    body << "set ylabel \"lateral error ρ [m]\"\nset yrange [0:" << format_number(1.3 * t.limit) << "<*]\n"
         << "set title \"the specification's signal: the probe's lateral error in approach and docking\"\n"
         << "plot '" << kWorstCaseTraceCsv
         << "' using 1:($3) with lines lw 1 lc rgb 'gray50' title \"ρ (approach, docking)\", \\\n"
         << "     '' using 1:(checked($3, $4)) with points pt 7 ps 0.5 lc rgb '#d62728' title \"at the drogue's "
            "mouth\", "
            "\\\n"
         << "     limit with lines dt 2 lw 2 lc rgb 'black' title sprintf(\"capture radius (%.3f m)\", limit)\n";
  }
  body << "set yrange [*:*]\nset ylabel \"altitude error [m]\"\n"
       << "set title \"each unit's altitude error z − z_start (dashed: the controller switches)\"\n"
       << "plot '" << kWorstCaseTraceCsv << "' using 1:5 with lines lw 1.5 title \"female\", \\\n"
       << "     '' using 1:6 with lines lw 1.5 title \"male\"\n"
       << "unset multiplot\n";
  figure(gp, kWorstCaseTrace, settings.str(), body.str());
  return run_gnuplot(fs::path(directory), kWorstCasePlotScript, gp.str(), {kWorstCaseTrace});
}

}  // namespace trady::cli
