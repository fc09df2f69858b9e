#pragma once
// One column of a CSV written by `rotornoise run` (rotor_<name>.csv,
// trim.csv, ...): '#' comment lines skipped, the first other line the header
// of "name [unit]" fields.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rotornoise::test {

/// The values of the column headed `name` (with its unit, e.g. "CT [-]");
/// a failure and no values when the file has no such column.
inline std::vector<double> csv_column(const std::filesystem::path& path, const std::string& name) {
  std::ifstream file(path);
  std::string line;
  std::vector<double> values;
  std::ptrdiff_t column = -1;
  bool header = true;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) {
      fields.push_back(field);
    }
    if (header) {
      header = false;
      for (std::size_t k = 0; k < fields.size(); ++k) {
        column = fields[k] == name ? static_cast<std::ptrdiff_t>(k) : column;
      }
      if (column < 0) {
        ADD_FAILURE() << path << " has no column " << name;
        return values;
      }
      continue;
    }
    values.push_back(std::stod(fields.at(static_cast<std::size_t>(column))));
  }
  return values;
}

}  // namespace rotornoise::test
