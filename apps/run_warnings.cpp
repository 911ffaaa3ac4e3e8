#include "run_warnings.hpp"

namespace trady::cli {

void print_warnings(std::ostream& err, const std::vector<RunWarning>& warnings) {
  for (const RunWarning& w : warnings) {
    err << "warning: " << w.message;
    if (w.count > 1) err << " (" << w.count << " times in this run)";
    err << '\n';
  }
}

}  // namespace trady::cli
