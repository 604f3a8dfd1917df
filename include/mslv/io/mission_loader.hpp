#pragma once
/// Mission files (TOML). Schema: docs/mission-format.md.

#include <string>

#include "mslv/simulation/mission.hpp"

namespace mslv {

/// How far a mission's file references are trusted.
struct LoadOptions {
  /// Table paths must resolve (after "..", links) inside the mission's folder: for missions from
  /// untrusted sources (a service taking missions from users; mslv-run --untrusted).
  bool confine_tables = false;
};

/// Loads and validates a mission file. Relative table paths resolve against the file's folder.
/// The mission and each table must be regular files, at most 16 MiB (missions) and 64 MiB
/// (tables); a mission must be UTF-8. Throws ConfigError naming the file, line, key path, bad
/// value and what is allowed.
Mission load_mission(const std::string& path, const LoadOptions& options = {});

/// Same, from TOML text; `base_dir` resolves relative table paths, `name` labels messages. Table
/// paths are confined to `base_dir` unless `options` say otherwise (text often comes from elsewhere).
Mission load_mission_string(const std::string& toml_text, const std::string& base_dir = ".",
                            const std::string& name = "<string>", const LoadOptions& options = LoadOptions{true});

/// Replaces the dispersions and correlations of `mission` with the [[dispersion]] and
/// [[correlation]] entries of TOML text (nothing else may be in it), checked as in a mission
/// file. On error the mission is unchanged. Python's dispersion dicts come this way.
void load_dispersions_string(Mission& mission, const std::string& toml_text, const std::string& name = "<dispersions>");

}  // namespace mslv
