// Testbed-style use of the installed library: load a mission, step it in our own loop.
#include <cstdio>

#include <mslv/io/mission_loader.hpp>
#include <mslv/simulation/simulation.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MISSION.toml\n");
    return 2;
  }
  mslv::Simulation sim(mslv::load_mission(argv[1]));
  while (sim.advance_to(sim.time_s() + 10.0) == mslv::Status::kRunning) {
  }
  const mslv::Summary s = sim.summary();
  std::printf("%s: %s after %.1f s, perigee %.1f km\n", mslv::status_name(s.status), s.message.c_str(),
              s.t_final_s, s.perigee_alt_m / 1000.0);
  return s.status == mslv::Status::kOrbit ? 0 : 1;
}
