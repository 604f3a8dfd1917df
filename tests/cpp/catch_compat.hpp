#pragma once
// Catch2 v2 (Debian 12) and v3 in one include.
#if __has_include(<catch2/catch_all.hpp>)
#include <catch2/catch_all.hpp>
namespace mslv_test {
inline auto contains(const std::string& s) { return Catch::Matchers::ContainsSubstring(s); }
}  // namespace mslv_test
#else
#include <catch2/catch.hpp>
namespace mslv_test {
inline auto contains(const std::string& s) { return Catch::Matchers::Contains(s); }
}  // namespace mslv_test
#endif
