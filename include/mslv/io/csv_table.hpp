#pragma once
/// Reading numeric CSV tables (thrust curves, aerodynamic and atmosphere tables).

#include <string>
#include <vector>

namespace mslv {

/// A numeric table with a header row. Lines starting with '#' and blank lines are skipped.
struct CsvTable {
  std::string path;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::vector<int> lines;  ///< file line of each row (for messages)
  std::size_t rows() const { return lines.size(); }
  /// Column by name; throws ConfigError naming the file and the columns present.
  const std::vector<double>& column(const std::string& name) const;
};

/// Reads `path` (a regular file of at most 64 MiB); requires exactly the columns in `required`
/// (in any order) plus any in `optional`. Throws ConfigError naming the file, the line and the
/// bad cell (quoted short and escaped; header cells that are not names are never echoed).
CsvTable read_csv_table(const std::string& path, const std::vector<std::string>& required,
                        const std::vector<std::string>& optional = {});

/// The same from the file's content `text`; `path` names it in messages.
CsvTable parse_csv_table(const std::string& text, const std::string& path, const std::vector<std::string>& required,
                         const std::vector<std::string>& optional = {});

}  // namespace mslv
