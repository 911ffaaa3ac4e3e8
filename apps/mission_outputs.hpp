#pragma once
// The result files of one mission run: events.csv, trace.csv, summary.json and scenario.yaml.

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trady/automata/atomic_file.hpp"

#include "trady/robot/mission.hpp"
#include "trady/robot/mission_report.hpp"

namespace trady::cli {

/// The file names write_mission_outputs() produces, in the order written.
inline constexpr const char* kEventsFile = "events.csv";
inline constexpr const char* kTraceFile = "trace.csv";
inline constexpr const char* kSummaryFile = "summary.json";
inline constexpr const char* kScenarioFile = "scenario.yaml";

/// time_s,from,to,label,guard_robustness,actions (actions joined by ';').
void write_mission_events_csv(std::ostream& out, const MissionRun& run);
/// time_s,location,<MissionTable columns…>, numbers as %.9g.
void write_mission_trace_csv(std::ostream& out, const MissionTable& table);
/// Everything in the summary, the scenario's name, seed and semantics, and the scenario as YAML.
nlohmann::json mission_summary_json(const MissionRun& run, const MissionSummary& summary);

/// Creates `directory` if missing and checks that a file can be created in it, so that a bad --out
/// fails before a long simulation rather than after it.
/// @throws std::runtime_error naming the path and the reason.
void prepare_output_directory(const std::string& directory);

/// Writes the four files into `directory` (created if missing). Each file is written to
/// `directory/.name.tmp` first; only when all four are complete are they renamed into place, so a
/// failed write leaves no half-written result (and no temporary file) behind. Outputs are written
/// whatever the run's outcome: an aborted or failed run is the one worth looking at.
/// @returns the paths written.
/// @throws std::runtime_error naming the path and the reason when something cannot be written.
std::vector<std::string> write_mission_outputs(const std::string& directory, const MissionRun& run,
                                               const MissionSummary& summary, const MissionTable& table);

}  // namespace trady::cli
