// libFuzzer: values set by key path on the shipped missions (what Python attribute edits and
// design parameters do), then validate() and a capped run of what validates. Input: one byte
// choosing the mission, then records of (2 bytes: parameter index, 8 bytes: a double).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_support.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/mission_parameters.hpp"

namespace {
const std::vector<mslv::Mission>& missions() {
  static const std::vector<mslv::Mission> all = [] {
    std::vector<mslv::Mission> v;
    for (const char* name : {"mslv_default", "vega", "curtis_n7"})
      v.push_back(mslv::load_mission(std::string(MSLV_SOURCE_DIR "/data/missions/") + name + ".toml"));
    return v;
  }();
  return all;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  mslv::Mission m = missions()[data[0] % missions().size()];
  const auto params = mslv::mission_parameters(m);
  if (params.empty()) return 0;
  for (std::size_t at = 1; at + 10 <= size; at += 10) {
    std::uint16_t which = 0;
    double value = 0.0;
    std::memcpy(&which, data + at, sizeof which);
    std::memcpy(&value, data + at + 2, sizeof value);
    try {
      mslv::set_parameter(m, params[which % params.size()].path, value);
    } catch (const mslv::ConfigError&) {
    }
  }
  try {
    mslv::validate(m);
  } catch (const mslv::ConfigError&) {
    return 0;
  }
  mslv_fuzz::capped_run(m);
  return 0;
}
