#pragma once
/// A Mission as bytes and back, bit for bit: what Python's pickle (processes, Dask workers) and
/// campaign fingerprints use. The format is private to one mslv version (a version tag is
/// checked); mission files (TOML) are the exchange format.

#include <string>

#include "mslv/simulation/mission.hpp"

namespace mslv {

/// Every field of `mission`, doubles as their 8 bytes.
std::string mission_to_bytes(const Mission& mission);
/// The mission mission_to_bytes wrote. Throws ConfigError for bytes it did not write (another
/// version, truncated or corrupted data).
Mission mission_from_bytes(const std::string& bytes);

}  // namespace mslv
