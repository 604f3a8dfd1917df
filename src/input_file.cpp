#include "input_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mslv/core/errors.hpp"

namespace mslv {
namespace {

const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string mib(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

/// Closes a file descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_input_file(const std::string& path, std::size_t limit_bytes, const char* what) {
  // O_NONBLOCK: opening a FIFO with no writer must not hang; the fstat below rejects it anyway.
  Descriptor d{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (d.fd < 0) {
    const int err = errno;
    if (err == ENOENT) throw ConfigError(std::string(what) + " not found", path);
    throw ConfigError(std::string("cannot open ") + what + ": " + std::strerror(err), path);
  }
  struct stat st {};
  if (::fstat(d.fd, &st) != 0) throw ConfigError(std::string("cannot read ") + what + ": " + std::strerror(errno), path);
  if (!S_ISREG(st.st_mode))
    throw ConfigError(std::string("is ") + file_kind(st.st_mode) + ", not a " + what + " (only regular files are read)",
                      path);
  if (static_cast<unsigned long long>(st.st_size) > limit_bytes)
    throw ConfigError(std::string(what) + " is " + std::to_string(st.st_size) + " bytes; the limit is " +
                          std::to_string(limit_bytes) + " (" + mib(limit_bytes) + ")",
                      path);
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(d.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw ConfigError(std::string("cannot read ") + what + ": " + std::strerror(errno), path);
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > limit_bytes)  // grew while being read
      throw ConfigError(std::string(what) + " is larger than the limit of " + std::to_string(limit_bytes) + " bytes (" +
                            mib(limit_bytes) + ")",
                        path);
  }
  return text;
}

std::size_t invalid_utf8_offset(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;       // no overlong forms
      else if (c == 0xED) hi = 0x9F;  // no UTF-16 surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;       // no overlong forms
      else if (c == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
    } else {
      return i;  // a continuation byte, C0/C1 or F5..FF as a lead byte
    }
    if (i + len > n) return i;
    if (s[i + 1] < lo || s[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k)
      if (s[i + k] < 0x80 || s[i + k] > 0xBF) return i;
    i += len;
  }
  return std::string::npos;
}

std::string excerpt(const std::string& text, std::size_t max_chars) {
  std::string out;
  std::size_t shown = 0;
  for (const char ch : text) {
    if (shown == max_chars) return out + "...";
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F) {
      out += ch;
    } else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02X", c);
      out += b;
    }
    ++shown;
  }
  return out;
}

}  // namespace mslv
