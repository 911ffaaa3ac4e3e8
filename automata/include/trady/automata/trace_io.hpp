#pragma once
// CSV and JSON writers for traces, event logs and statistics.

#include <iosfwd>
#include <string>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/trace.hpp"

namespace trady {

/// time_s,location,kind,<state names of the widest location…> (cells past n(ℓ) empty).
void write_trace_csv(std::ostream& out, const HybridAutomaton& automaton, const SimulationResult& result);
/// time_s,iteration,from,to,label,guard_robustness,pre_state,post_state (states as "a;b;c").
void write_events_csv(std::ostream& out, const HybridAutomaton& automaton, const SimulationResult& result);
/// Status, message, events, statistics, Zeno report and (optionally) the trace as one JSON object.
std::string result_to_json(const HybridAutomaton& automaton, const SimulationResult& result, bool include_trace);

/// The run's warnings as a JSON array of {kind, time_s, message, count} (the `warnings` key of
/// result.json; other reports embed the same array).
std::string warnings_to_json(const std::vector<RunWarning>& warnings);

/// Writes trace.csv, events.csv and result.json into `directory` (created if missing).
/// @throws std::runtime_error naming the file that could not be written.
void write_result_files(const std::string& directory, const HybridAutomaton& automaton, const SimulationResult& result);

}  // namespace trady
