#pragma once
// KONDO ICS 3.5 servos on one emulated half-duplex line (a pseudo-terminal), speaking the real byte
// protocol through trady::hal_protocols (the protocol's published description).
//
// With `echo` on, every byte the host sends is written back first, as the single wire of a real ICS
// line loops the host's transmission into its receiver. A position command for one of the
// emulator's ids sets that servo's target; the servo moves toward it at `speed_raw_per_s` and
// answers [id, (cur >> 7) & 0x7F, cur & 0x7F] with its current position. Position 0 frees the servo
// (it stays where it is). A speed write is acknowledged (it does not change the emulated speed).
// Commands for other ids are ignored, as another servo on the bus would answer them.

#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "trady/hal/emulators/pty_emulator.hpp"

namespace trady::hal {

struct IcsServoEmulatorConfig {
  std::vector<int> ids{0, 1};        ///< ICS ids served on this line (0–31, distinct)
  int initial_position_raw = 7500;   ///< where every servo starts [raw]
  double speed_raw_per_s = 12000.0;  ///< slew rate [raw/s] (about 0.14 s per 60° on a KRS servo), > 0
  bool echo = true;                  ///< loop the host's bytes back (half duplex)
  /// Called on the emulator's thread for every position command a servo acts on (not while mute or stuck):
  /// the id and the commanded target [raw] (0 = free). Used by the simulated plant in
  /// hardware-in-the-loop runs.
  std::function<void(int id, int target_raw)> on_command;
};

class IcsServoEmulator final : public PtyEmulator {
 public:
  /// @throws std::invalid_argument for no ids, an id outside 0–31, a repeated id or a speed that is
  /// not positive.
  explicit IcsServoEmulator(IcsServoEmulatorConfig config);
  ~IcsServoEmulator() override { stop(); }

  /// The servo's current position [raw] (moving toward its target); −1 for an id not served.
  [[nodiscard]] int position(int id) const noexcept;
  /// The last target commanded [raw]; −1 for an id not served.
  [[nodiscard]] int target(int id) const noexcept;
  /// Frames rejected since start() (a stray data byte, a command byte inside a frame, a command
  /// this emulator does not decode).
  [[nodiscard]] long rejected_frames() const noexcept { return rejected_.load(); }

 private:
  struct Servo {
    double position_raw = 0.0;
    int target_raw = 0;
    bool free = false;
    double updated_s = 0.0;
  };

  bool on_start() noexcept override;
  void on_bytes(std::span<const std::uint8_t> bytes) override;
  void handle_frame(std::span<const std::uint8_t> frame);
  /// Advances the servo's motion to now (the caller holds mutex_).
  void advance(Servo& servo, double now_s) const noexcept;
  [[nodiscard]] double now_s() const noexcept;

  IcsServoEmulatorConfig config_;
  std::atomic<long> rejected_{0};
  mutable std::mutex mutex_;
  mutable std::map<int, Servo> servos_;  // guarded by mutex_ (motion advances on every read)
  std::vector<std::uint8_t> pending_;    // received bytes not yet framed (thread only)
};

}  // namespace trady::hal
