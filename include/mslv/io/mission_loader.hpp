#pragma once
/// Mission files (TOML). Schema: docs/mission-format.md.

#include <string>

#include "mslv/simulation/mission.hpp"

namespace mslv {

/// Loads and validates a mission file. Relative table paths resolve against the file's folder.
/// Throws ConfigError naming the file, line, key path, bad value and what is allowed.
Mission load_mission(const std::string& path);

/// Same, from TOML text; `base_dir` resolves relative table paths, `name` labels messages.
Mission load_mission_string(const std::string& toml_text, const std::string& base_dir = ".",
                            const std::string& name = "<string>");

}  // namespace mslv
