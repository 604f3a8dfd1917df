#pragma once
// Reading the files a mission names (the mission itself, its tables) with the checks an input
// from an untrusted source needs, and quoting their content in messages safely.

#include <cstddef>
#include <string>

namespace mslv {

constexpr std::size_t kMaxMissionFileBytes = std::size_t{16} << 20;  ///< 16 MiB
constexpr std::size_t kMaxTableFileBytes = std::size_t{64} << 20;    ///< 64 MiB

/// The whole content of `path`, which must be a regular file (not a device, FIFO, socket or
/// folder) of at most `limit_bytes`. `what` ("mission file", "table file") names it in the
/// ConfigError, whose file is `path` as given. Never blocks on a FIFO, never reads past the limit.
std::string read_input_file(const std::string& path, std::size_t limit_bytes, const char* what);

/// Offset of the first byte that is not part of well-formed UTF-8 (no overlong forms, no
/// surrogates, nothing above U+10FFFF), or std::string::npos when all of `text` is.
std::size_t invalid_utf8_offset(const std::string& text);

/// `text` for an error message: at most `max_chars` characters (then "..."), bytes outside
/// printable ASCII written as \xNN, so a foreign file's content is never echoed at length or raw.
std::string excerpt(const std::string& text, std::size_t max_chars = 40);

}  // namespace mslv
