// libFuzzer: mission text -> load_mission_string (tables confined to data/, as for untrusted
// text) -> a capped run of whatever loaded. Only mslv::ConfigError may come out of the loader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "mslv/io/mission_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mslv::Mission m;
  try {
    m = mslv::load_mission_string(text, MSLV_SOURCE_DIR "/data", "fuzz.toml");
  } catch (const mslv::ConfigError&) {
    return 0;
  }
  mslv_fuzz::capped_run(m);
  return 0;
}
