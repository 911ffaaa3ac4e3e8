#pragma once
// How the tool shows the warnings of a run (SimulationResult::warnings): one line each, on stderr.

#include <ostream>
#include <vector>

#include "trady/automata/trace.hpp"

namespace trady::cli {

/// "warning: <message>" per warning, with "(N times in this run)" when it recurred.
void print_warnings(std::ostream& err, const std::vector<RunWarning>& warnings);

}  // namespace trady::cli
