#pragma once
/// Typed exceptions. Expected endings of a flight are a Status, never an exception.

#include <stdexcept>
#include <string>

namespace mslv {

/// Base class of every error mslv throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Invalid configuration: a mission file, a table or a value set in code.
/// `what()` is the full message (file:line: key: problem); the parts are kept for callers.
class ConfigError : public Error {
 public:
  ConfigError(std::string message, std::string file = {}, std::string key = {}, int line = 0)
      : Error(compose(message, file, key, line)),
        file_(std::move(file)), key_(std::move(key)), line_(line), detail_(std::move(message)) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }
  const std::string& detail() const { return detail_; }

 private:
  static std::string compose(const std::string& msg, const std::string& file,
                             const std::string& key, int line) {
    std::string out;
    if (!file.empty()) out += file;
    if (line > 0) out += (out.empty() ? "line " : ":") + std::to_string(line);
    if (!out.empty()) out += ": ";
    if (!key.empty()) out += key + ": ";
    return out + msg;
  }
  std::string file_, key_;
  int line_;
  std::string detail_;
};

/// The numerical integration failed (an integrator failure in either engine, non-finite state, user callback threw).
class IntegrationError : public Error {
 public:
  IntegrationError(const std::string& message, double t_s)
      : Error(message + " (at t = " + std::to_string(t_s) + " s)"), t_s_(t_s) {}
  double time_s() const { return t_s_; }

 private:
  double t_s_;
};

}  // namespace mslv
