#include "mslv/io/csv_table.hpp"

#include <algorithm>
#include <cctype>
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

/// Whether a header cell reads as a column name: a short identifier. Anything else (the first
/// line of a file that is not a table) is never echoed, only counted.
bool identifier(const std::string& s) {
  if (s.empty() || s.size() > 32 || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// Names for a message: the identifiers among them (at most 12), the others counted.
std::string join(const std::vector<std::string>& v) {
  std::string s;
  std::size_t shown = 0, hidden = 0;
  for (const auto& name : v) {
    if (!identifier(name) || shown == 12) {
      ++hidden;
      continue;
    }
    s += (s.empty() ? "" : ", ") + name;
    ++shown;
  }
  if (hidden > 0)
    s += (s.empty() ? "" : ", and ") + std::to_string(hidden) + (hidden == 1 ? " cell" : " cells") + " not shown";
  return s;
}

/// A header cell for a message: itself when it reads as a name, else its position.
std::string column_label(const std::vector<std::string>& names, std::size_t i) {
  return identifier(names[i]) ? "'" + names[i] + "'" : "number " + std::to_string(i + 1);
}

}  // namespace

const std::vector<double>& CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return columns[i];
  throw ConfigError("no column '" + name + "' (columns: " + join(names) + ")", path);
}

CsvTable read_csv_table(const std::string& path, const std::vector<std::string>& required,
                        const std::vector<std::string>& optional) {
  return parse_csv_table(read_input_file(path, kMaxTableFileBytes, "table file"), path, required, optional);
}

CsvTable parse_csv_table(const std::string& text, const std::string& path, const std::vector<std::string>& required,
                         const std::vector<std::string>& optional) {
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
            throw ConfigError("header names column " + column_label(t.names, i) + " twice", path, "", lineno);
      for (const auto& r : required)
        if (std::find(t.names.begin(), t.names.end(), r) == t.names.end())
          throw ConfigError("header lacks column '" + r + "' (needs " + join(required) +
                                (optional.empty() ? "" : "; optional " + join(optional)) + "; found " + join(t.names) + ")",
                            path, "", lineno);
      for (std::size_t i = 0; i < t.names.size(); ++i)
        if (std::find(required.begin(), required.end(), t.names[i]) == required.end() &&
            std::find(optional.begin(), optional.end(), t.names[i]) == optional.end())
          throw ConfigError("unexpected column " + column_label(t.names, i) + " (allowed: " + join(required) +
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
        throw ConfigError("column " + column_label(t.names, i) + ": '" + excerpt(cells[i], 32) + "' is not a finite number",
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
