// Wall-clock pacing of a stepped flight (simulation/realtime_pacer.hpp).
#include "mslv/simulation/realtime_pacer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include "mslv/core/errors.hpp"

namespace mslv {

RealtimePacer::RealtimePacer(double frame_s, double speed, Clock clock, Sleep sleep_until)
    : frame_s_(frame_s), speed_(speed), clock_(std::move(clock)), sleep_(std::move(sleep_until)) {
  if (!(std::isfinite(frame_s) && frame_s > 0.0))
    throw ConfigError("the frame must be a positive number of seconds, got " + std::to_string(frame_s), "", "frame_s");
  if (!(std::isfinite(speed) && speed > 0.0))
    throw ConfigError("the speed must be a positive multiple of real time, got " + std::to_string(speed), "", "speed");
  if (static_cast<bool>(clock_) != static_cast<bool>(sleep_))
    throw ConfigError("give both a clock and a sleep, or neither (the default sleep reads the steady clock)", "",
                      "clock");
  if (!clock_) {
    clock_ = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    };
  }
  if (!sleep_) {
    sleep_ = [](double t) {
      const std::chrono::duration<double> d(t);
      std::this_thread::sleep_until(
          std::chrono::steady_clock::time_point(std::chrono::duration_cast<std::chrono::steady_clock::duration>(d)));
    };
  }
}

void RealtimePacer::begin_frame(long k) {
  const double now = clock_();
  if (!started_) {
    started_ = true;
    start_ = now - due_s(k);  // the first frame is due now
  }
  frame_ = k;
  const double due = start_ + due_s(k);
  if (now < due) {
    sleep_(due);
    work_start_ = clock_();  // the wake-up's own latency is not the frame's work
  } else {
    if (now > due) ++stats_.late_starts;
    work_start_ = now;
  }
}

void RealtimePacer::end_frame() {
  const double now = clock_();
  const double work = std::max(0.0, now - work_start_);
  ++stats_.frames;
  stats_.total_work_s += work;
  stats_.max_work_s = std::max(stats_.max_work_s, work);
  const double next_due = start_ + due_s(frame_ + 1);
  if (now > next_due) {
    ++stats_.overruns;
    stats_.max_lateness_s = std::max(stats_.max_lateness_s, now - next_due);
  }
}

}  // namespace mslv
