#include "mslv/io/csv_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "input_file.hpp"
#include "mslv/core/errors.hpp"

namespace mslv {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// Names for a message: each as a short escaped excerpt, at most 12 of them (a foreign file's
/// first line is never echoed whole).
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i == 12) return s + ", ... (" + std::to_string(v.size()) + " in all)";
    s += (s.empty() ? "" : ", ") + excerpt(v[i], 32);
  }
  return s;
}

}  // namespace

const std::vector<double>& CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return columns[i];
  throw ConfigError("no column '" + name + "' (columns: " + join(names) + ")", path);
}

CsvTable read_csv_table(const std::string& path, const std::vector<std::string>& required,
                        const std::vector<std::string>& optional) {
  const std::string text = read_input_file(path, kMaxTableFileBytes, "table file");
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw ConfigError("not a text table (a NUL byte)", path, "",
                      1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n')));
  std::istringstream in(text);
  CsvTable t;
  t.path = path;
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // UTF-8 byte-order mark
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const auto cells = split(s);
    if (!header) {
      header = true;
      t.names = cells;
      for (std::size_t i = 0; i < t.names.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          if (t.names[i] == t.names[j])
            throw ConfigError("header names column '" + excerpt(t.names[i], 32) + "' twice", path, "", lineno);
      for (const auto& r : required)
        if (std::find(t.names.begin(), t.names.end(), r) == t.names.end())
          throw ConfigError("header lacks column '" + r + "' (needs " + join(required) +
                                (optional.empty() ? "" : "; optional " + join(optional)) + "; found " + join(t.names) + ")",
                            path, "", lineno);
      for (const auto& n : t.names)
        if (std::find(required.begin(), required.end(), n) == required.end() &&
            std::find(optional.begin(), optional.end(), n) == optional.end())
          throw ConfigError("unexpected column '" + excerpt(n, 32) + "' (allowed: " + join(required) +
                                (optional.empty() ? "" : ", " + join(optional)) + ")", path, "", lineno);
      t.columns.assign(t.names.size(), {});
      continue;
    }
    if (cells.size() != t.names.size())
      throw ConfigError("row has " + std::to_string(cells.size()) + " cells, the header has " +
                            std::to_string(t.names.size()), path, "", lineno);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (cells[i].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw ConfigError("column '" + excerpt(t.names[i], 32) + "': '" + excerpt(cells[i], 32) + "' is not a finite number",
                          path, "", lineno);
      t.columns[i].push_back(v);
    }
    t.lines.push_back(lineno);
  }
  if (!header) throw ConfigError("empty table (no header row)", path);
  if (t.rows() == 0) throw ConfigError("table has a header but no data rows", path);
  return t;
}

}  // namespace mslv
