#pragma once
// CSV and JSON writers for traces, event logs and statistics.

#include <iosfwd>
#include <string>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/trace.hpp"

namespace trady {

/// time_s,location,kind,<state names of the widest location…> (cells past n(ℓ) empty).
void write_trace_csv(std::ostream& out, const HybridAutomaton& automaton, const SimulationResult& result);
/// The one events.csv schema of every run (simulated, emulated, flown): time_s [s], iteration (of
/// the jump at its instant), from, to, label, guard_robustness (min_k g_k at the pre-jump state,
/// `inf` for a trivial guard), actions (edge's then entry's, ';'-separated), pre_state and
/// post_state ("a;b;c"). Numbers shortest round-trip, cells quoted where needed (text_format.hpp).
void write_events_csv(std::ostream& out, const HybridAutomaton& automaton, const SimulationResult& result);
/// The header line of events.csv (no newline).
[[nodiscard]] std::string events_csv_header();
/// One jump as a row of events.csv (no newline): for writers that stream a run as it happens.
[[nodiscard]] std::string events_csv_row(const HybridAutomaton& automaton, const EventRecord& event);
/// Status, message, events, statistics, Zeno report and (optionally) the trace as one JSON object.
std::string result_to_json(const HybridAutomaton& automaton, const SimulationResult& result, bool include_trace);

/// The run's warnings as a JSON array of {kind, time_s, message, count} (the `warnings` key of
/// result.json; other reports embed the same array).
std::string warnings_to_json(const std::vector<RunWarning>& warnings);

/// Writes trace.csv, events.csv and result.json into `directory` (created if missing).
/// @throws std::runtime_error naming the file that could not be written.
void write_result_files(const std::string& directory, const HybridAutomaton& automaton, const SimulationResult& result);

}  // namespace trady
