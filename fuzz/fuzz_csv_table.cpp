// libFuzzer: table text -> parse_csv_table with the column sets the loader asks for. Only
// mslv::ConfigError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "mslv/core/errors.hpp"
#include "mslv/io/csv_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  // The first byte picks the loader's use: drag, drag(alpha), thrust curve, atmosphere, attitude.
  static const std::vector<std::string> required[] = {
      {"mach", "cd"}, {"mach", "cd"}, {"time_s", "thrust_vac_N"}, {"alt_m", "density_kg_m3", "pressure_Pa", "temperature_K"},
      {"time_s", "pitch_deg"}};
  static const std::vector<std::string> optional[] = {{}, {"alpha_deg"}, {}, {}, {"yaw_deg"}};
  const std::size_t use = data[0] % 5;
  try {
    const mslv::CsvTable t = mslv::parse_csv_table(text, "fuzz.csv", required[use], optional[use]);
    for (const auto& name : t.names) (void)t.column(name);
  } catch (const mslv::ConfigError&) {
  }
  return 0;
}
