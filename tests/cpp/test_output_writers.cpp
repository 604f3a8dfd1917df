// A written trajectory CSV read back: every cell is the column's double, to the bit (the writer
// formats each row in place with std::to_chars' shortest round-trip form).
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include "catch_compat.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/io/output_writers.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;

TEST_CASE("a written trajectory CSV reads back to the same doubles, bit for bit", "[io]") {
  Simulation sim(load_mission(mslv_test::source_path("data/missions/mslv_default.toml")));
  sim.run();
  const Trajectory& tr = sim.trajectory();
  std::ostringstream out;
  write_trajectory_csv(out, tr);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);  // the header
  std::size_t row = 0;
  long cells = 0, integers = 0, differing = 0;
  while (std::getline(in, line)) {
    std::size_t c = 0, start = 0;
    while (start <= line.size()) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      REQUIRE(c < tr.columns().size());
      REQUIRE(row < tr.rows());
      double v = 0.0;
      const auto res = std::from_chars(line.data() + start, line.data() + comma, v);
      const double expected = tr.columns()[c][row];
      const bool same = std::isnan(expected) ? std::isnan(v) : std::memcmp(&v, &expected, sizeof v) == 0;
      if (res.ec != std::errc() || res.ptr != line.data() + comma || !same) ++differing;
      if (expected == std::trunc(expected)) ++integers;
      ++cells;
      ++c;
      start = comma + 1;
    }
    REQUIRE(c == tr.columns().size());
    ++row;
  }
  CHECK(row == tr.rows());
  CHECK(differing == 0);
  INFO(integers << " of " << cells << " cells are integers");
  CHECK(integers > cells / 10);  // integers (phases, zeros) and fractions both
  CHECK(integers < cells - cells / 10);
}
