// A small CSV table reader for the calibration inputs (docs/cli.md: "Input files are CSV with a
// header row"). Columns are found by name, in any order; a required column that is missing,
// an empty or non-numeric cell, or a value out of range is an InputError that names the file,
// the line, the column and the value. Lines that are empty or start with '#' are comments.
// Columns the caller does not ask for are kept in `ignored_columns` so a command can say so.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace granlab::calibrate {

struct CsvColumn {
  std::string name;
  bool required = true;
  // Allowed range, both inclusive unless `*_open` is set; a violation names the range.
  std::optional<double> min;
  bool min_open = false;
  std::optional<double> max;
  bool max_open = false;
  bool integer = false;  // the value must be a whole number (seeds)
};

struct CsvTable {
  std::string path;
  std::vector<std::string> ignored_columns;
  std::vector<int> line;  // the file's line number (1-based) of each row
  // values[c][r]: column c as requested, row r; an absent optional column or an empty cell in
  // an optional column is std::nullopt.
  std::vector<std::vector<std::optional<double>>> values;
  std::vector<bool> present;  // whether column c is in the header
  std::size_t rows() const { return line.size(); }
};

// Reads `path` and returns the requested columns. Throws InputError on any problem, and when
// the file has no data rows.
CsvTable read_csv(const std::string& path, const std::vector<CsvColumn>& columns);

}  // namespace granlab::calibrate
