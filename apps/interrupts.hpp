#pragma once
// SIGINT / SIGTERM as a request to stop between runs: a campaign then reports the runs that
// finished instead of dying with nothing written.

namespace trady::cli {

/// Installs the handlers for its lifetime (restoring the old ones after); the handler only sets
/// an atomic flag. Not nested.
class InterruptRequests {
 public:
  InterruptRequests();
  ~InterruptRequests();
  InterruptRequests(const InterruptRequests&) = delete;
  InterruptRequests& operator=(const InterruptRequests&) = delete;
  /// Whether a signal arrived since construction.
  [[nodiscard]] static bool requested() noexcept;
};

}  // namespace trady::cli
