// RealtimePacer against a scripted clock: due times, waits, overruns and late starts counted
// exactly; and once against the real clock, that it never starts a frame early.
#include <chrono>
#include <vector>

#include "catch_compat.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/simulation/realtime_pacer.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;

TEST_CASE("realtime pacer: waits, overruns and late starts on a scripted clock", "[pacer]") {
  double now = 100.0;  // the clock starts anywhere
  std::vector<double> waits;
  RealtimePacer p(0.01, 2.0, [&] { return now; }, [&](double t) { waits.push_back(t); now = t; });
  CHECK(p.due_s(3) == 0.015);  // 10 ms frames at twice real time: 5 ms apart
  p.begin_frame(0);            // due at once
  CHECK(waits.empty());
  now += 0.001;                // 1 ms of work
  p.end_frame();
  p.begin_frame(1);            // due at 100.005: waits for it
  REQUIRE(waits.size() == 1);
  CHECK_THAT(waits[0], WithinAbs(100.005, 1e-12));
  now += 0.007;                // 7 ms of work: ends 2 ms after frame 2 was due
  p.end_frame();
  p.begin_frame(2);            // begun late: no wait
  CHECK(waits.size() == 1);
  now += 0.001;
  p.end_frame();               // ends at 100.013, frame 3 due at 100.015: in time
  p.begin_frame(3);
  CHECK(waits.size() == 2);
  now += 0.0005;
  p.end_frame();
  const PacerStats& s = p.stats();
  CHECK(s.frames == 4);
  CHECK(s.overruns == 1);
  CHECK(s.late_starts == 1);
  CHECK_THAT(s.max_lateness_s, WithinAbs(0.002, 1e-12));
  CHECK_THAT(s.max_work_s, WithinAbs(0.007, 1e-12));
  // Frame 2 began late at 100.012 and worked 1 ms.
  CHECK_THAT(s.total_work_s, WithinAbs(0.001 + 0.007 + 0.001 + 0.0005, 1e-12));
  CHECK_THROWS_AS(RealtimePacer(0.0), ConfigError);
  CHECK_THROWS_AS(RealtimePacer(0.01, -1.0), ConfigError);
  CHECK_THROWS_AS(RealtimePacer(0.01, 1.0, [] { return 0.0; }), ConfigError);  // a clock, no sleep
}

TEST_CASE("realtime pacer: on the steady clock no frame starts before it is due", "[pacer]") {
  RealtimePacer p(0.002);  // 2 ms frames, real time
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < 10; ++k) {
    p.begin_frame(k);
    const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(since >= p.due_s(k) - 1e-4);  // the start may have been read a little after t0
    p.end_frame();
  }
  CHECK(p.stats().frames == 10);
  RealtimePacer first(0.002);
  first.begin_frame(0);
  first.end_frame();
  CHECK(first.stats().late_starts == 0);  // the first frame is due when it begins
}
