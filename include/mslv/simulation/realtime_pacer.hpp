#pragma once
/// Paces a stepped flight to the wall clock: frame k is due at start + k frame_s / speed (speed 1
/// = real time, 10 = ten times faster). A host loop calls begin_frame(k) (which sleeps until the
/// frame is due, or returns at once when late), does the frame's work (set_command, advance_to,
/// outputs), then end_frame(): a frame whose work ends after the next frame was due is an
/// overrun. docs/testbed.md, "Real-time pacing".

#include <chrono>
#include <functional>

namespace mslv {

struct PacerStats {
  long frames = 0;
  long overruns = 0;               ///< frames whose work ended after the next frame was due
  long late_starts = 0;            ///< frames begun after they were due (an earlier overrun's tail)
  double max_lateness_s = 0.0;     ///< the latest a frame's work ended past the next frame's due time
  double total_work_s = 0.0;       ///< wall time in the frames' work (from begin_frame's wake-up to end_frame)
  double max_work_s = 0.0;
  double mean_work_s() const { return frames > 0 ? total_work_s / static_cast<double>(frames) : 0.0; }
};

class RealtimePacer {
 public:
  /// A clock reading seconds, and a wait until a reading; the default is the steady clock and
  /// std::this_thread::sleep_until (a test substitutes its own).
  using Clock = std::function<double()>;
  using Sleep = std::function<void(double)>;

  /// Throws ConfigError for a frame or speed that is not a positive finite number, or for a
  /// clock without a sleep (or the reverse): the two must share one time scale.
  RealtimePacer(double frame_s, double speed = 1.0, Clock clock = {}, Sleep sleep_until = {});

  /// Waits until frame k (0-based; the clock starts at the first call) is due.
  void begin_frame(long k);
  /// Ends the frame begun last: counts its work time and an overrun.
  void end_frame();

  double frame_s() const { return frame_s_; }
  double speed() const { return speed_; }
  /// Wall time frame k is due at, from the first begin_frame [s].
  double due_s(long k) const { return static_cast<double>(k) * frame_s_ / speed_; }
  const PacerStats& stats() const { return stats_; }

 private:
  double frame_s_, speed_;
  Clock clock_;
  Sleep sleep_;
  bool started_ = false;
  double start_ = 0.0, work_start_ = 0.0;
  long frame_ = 0;
  PacerStats stats_;
};

}  // namespace mslv
