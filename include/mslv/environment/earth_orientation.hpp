#pragma once
/// The launch epoch and what it orients (docs/theory.md 1.5): UTC calendar dates as Julian dates,
/// Greenwich mean sidereal time (IAU 1982, UT1 taken equal to UTC), and the local mean solar
/// time of an orbit's ascending node.

#include <cmath>
#include <optional>
#include <string>

#include "mslv/core/constants.hpp"

namespace mslv {

constexpr double kJ2000_jd = 2451545.0;  ///< 2000-01-01T12:00:00 TT (here: UTC) as a Julian date

/// Julian date of a Gregorian calendar date and time of day (valid from 1901 to 2099: the
/// Fliegel-Van Flandern day count, no Julian-calendar dates).
inline double julian_date(int year, int month, int day, int hour, int minute, double second) {
  const int a = (14 - month) / 12;
  const int y = year + 4800 - a, m = month + 12 * a - 3;
  const long jdn = day + (153 * m + 2) / 5 + 365L * y + y / 4 - y / 100 + y / 400 - 32045;
  return static_cast<double>(jdn) - 0.5 + (hour + (minute + second / 60.0) / 60.0) / 24.0;
}

/// Parses an ISO 8601 date and time, "YYYY-MM-DDTHH:MM[:SS[.fff]]" with a time zone "Z" or
/// "+HH:MM" / "-HH:MM" (a space may replace the "T"), as a Julian date in UTC. Years 1901 to
/// 2099. On failure returns nothing and says why in `why`.
inline std::optional<double> parse_utc_julian_date(const std::string& text, std::string& why) {
  auto digits = [&](std::size_t at, std::size_t n, int& out) {
    if (at + n > text.size()) return false;
    out = 0;
    for (std::size_t i = at; i < at + n; ++i) {
      if (text[i] < '0' || text[i] > '9') return false;
      out = out * 10 + (text[i] - '0');
    }
    return true;
  };
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, whole = 0;
  double second = 0.0;
  const bool date_ok = digits(0, 4, year) && text.size() > 4 && text[4] == '-' && digits(5, 2, month) &&
                       text.size() > 7 && text[7] == '-' && digits(8, 2, day);
  const bool time_ok = date_ok && text.size() > 10 && (text[10] == 'T' || text[10] == 't' || text[10] == ' ') &&
                       digits(11, 2, hour) && text.size() > 13 && text[13] == ':' && digits(14, 2, minute);
  if (!time_ok) {
    why = "expected an ISO 8601 date and time such as \"2026-12-17T09:30:00Z\"";
    return std::nullopt;
  }
  std::size_t at = 16;
  if (at < text.size() && text[at] == ':') {
    if (!digits(at + 1, 2, whole)) {
      why = "the seconds need two digits (\"09:30:05\")";
      return std::nullopt;
    }
    second = whole;
    at += 3;
    if (at < text.size() && text[at] == '.') {
      double scale = 0.1;
      ++at;
      const std::size_t first = at;
      for (; at < text.size() && text[at] >= '0' && text[at] <= '9'; ++at, scale *= 0.1) second += (text[at] - '0') * scale;
      if (at == first) {
        why = "a decimal point in the seconds needs digits after it";
        return std::nullopt;
      }
    }
  }
  double offset_min = 0.0;
  if (at < text.size() && (text[at] == 'Z' || text[at] == 'z')) {
    ++at;
  } else if (at < text.size() && (text[at] == '+' || text[at] == '-')) {
    int oh = 0, om = 0;
    if (!digits(at + 1, 2, oh) || at + 3 >= text.size() || text[at + 3] != ':' || !digits(at + 4, 2, om) || oh > 23 ||
        om > 59) {
      why = "a time-zone offset is \"+HH:MM\" or \"-HH:MM\"";
      return std::nullopt;
    }
    offset_min = (text[at] == '+' ? 1.0 : -1.0) * (60.0 * oh + om);
    at += 6;
  } else {
    why = "give the time zone: \"Z\" for UTC, or an offset such as \"+01:00\"";
    return std::nullopt;
  }
  if (at != text.size()) {
    why = "unexpected text after the time zone: \"" + text.substr(at) + "\"";
    return std::nullopt;
  }
  static constexpr int kDays[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  if (year < 1901 || year > 2099 || month < 1 || month > 12 || day < 1 || day > kDays[month - 1] ||
      (month == 2 && day == 29 && !leap) || hour > 23 || minute > 59 || second >= 61.0) {
    why = "no such date and time between 1901 and 2099";
    return std::nullopt;
  }
  return julian_date(year, month, day, hour, minute, second) - offset_min / 1440.0;
}

/// Greenwich mean sidereal time [rad, 0 to 2 pi] at Julian date `jd_ut1` (IAU 1982,
/// Aoki et al.; Vallado eq. 3-47). With UTC for UT1 the error is |UT1 - UTC| < 0.9 s, 0.004 deg.
inline double greenwich_mean_sidereal_time_rad(double jd_ut1) {
  const double t = (jd_ut1 - kJ2000_jd) / 36525.0;
  const double seconds = 67310.54841 + (876600.0 * 3600.0 + 8640184.812866) * t + 0.093104 * t * t - 6.2e-6 * t * t * t;
  double gmst = std::fmod(seconds, 86400.0) / 86400.0 * 2.0 * kPi;
  if (gmst < 0.0) gmst += 2.0 * kPi;
  return gmst;
}

/// Local mean solar time of the ascending node [h, 0 to 24] at Julian date `jd_ut1` of an orbit
/// whose node has right ascension `raan_rad` (mean equinox of date): universal time plus the
/// node's longitude east of Greenwich over 15 deg/h, i.e. 12 h + (RAAN - RA of the mean Sun) / 15,
/// the time sun-synchronous orbits are specified by. Mean solar time needs no Sun ephemeris
/// (UT1 is defined through GMST); the true Sun's local time differs by the equation of time
/// (up to 16 min).
inline double local_time_of_ascending_node_h(double raan_rad, double jd_ut1) {
  const double ut_h = 24.0 * (jd_ut1 + 0.5 - std::floor(jd_ut1 + 0.5));
  double h = ut_h + (raan_rad - greenwich_mean_sidereal_time_rad(jd_ut1)) * kRadToDeg / 15.0;
  h = std::fmod(h, 24.0);
  return h < 0.0 ? h + 24.0 : h;
}

}  // namespace mslv
