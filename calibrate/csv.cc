#include "calibrate/csv.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/input_file.h"

namespace granlab::calibrate {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

std::string range_text(const CsvColumn& c) {
  std::ostringstream out;
  out.precision(6);
  if (c.min && c.max) {
    out << (c.min_open ? "(" : "[") << *c.min << ", " << *c.max << (c.max_open ? ")" : "]");
  } else if (c.min) {
    out << (c.min_open ? "> " : ">= ") << *c.min;
  } else if (c.max) {
    out << (c.max_open ? "< " : "<= ") << *c.max;
  } else {
    out << "any finite number";
  }
  return out.str();
}

bool in_range(const CsvColumn& c, double v) {
  if (c.min && (c.min_open ? !(v > *c.min) : !(v >= *c.min))) return false;
  if (c.max && (c.max_open ? !(v < *c.max) : !(v <= *c.max))) return false;
  return true;
}

// A row equal to an earlier one in every column read is the same measurement pasted twice:
// counted as a second one it would shrink the standard errors by about 1/sqrt(2).
void refuse_repeated_rows(const CsvTable& t) {
  std::vector<std::size_t> order(t.rows());
  for (std::size_t r = 0; r < order.size(); ++r) order[r] = r;
  auto row = [&](std::size_t r) {
    std::vector<std::optional<double>> v;
    for (const auto& column : t.values) v.push_back(column[r]);
    return v;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return row(a) < row(b); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (row(order[k]) == row(order[k - 1]))
      throw InputError(t.path + ":" + std::to_string(t.line[order[k]]) + ": the row repeats line " +
                       std::to_string(t.line[order[k - 1]]) +
                       " in every column read; a repeated row would count as a second measurement and "
                       "shrink the standard errors: remove it");
}

// One cell: a finite decimal number, whole where the column asks, in the column's range.
double parse_cell(const std::string& cell, const CsvColumn& column, const std::string& where) {
  // strtod also reads hexadecimal (0x10 as 16), which no measurement is written in.
  if (cell.find_first_of("xX") != std::string::npos) throw InputError(where + ": '" + cell + "' is not a decimal number");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError(where + ": '" + cell + "' is not a finite number");
  if (column.integer && !(v == std::floor(v) && std::abs(v) < 9.007199254740992e15))
    throw InputError(where + ": '" + cell + "' is not a whole number");
  if (!in_range(column, v))
    throw InputError(where + ": " + cell + " is out of range; allowed: " + range_text(column));
  return v;
}

}  // namespace

CsvTable read_csv(const std::string& path, const std::vector<CsvColumn>& columns) {
  std::ifstream in = input::open_input(path, "calibration CSV");

  CsvTable table;
  table.path = path;
  table.values.assign(columns.size(), {});
  table.present.assign(columns.size(), false);

  std::vector<int> index(columns.size(), -1);  // header position of each requested column
  std::size_t header_cells = 0;
  bool have_header = false;
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    for (unsigned char ch : line)
      if (ch < 0x20 && ch != '\t')
        throw InputError(path + ":" + std::to_string(line_no) + ": not a text file (control byte " +
                         std::to_string(int(ch)) + "); a CSV of numbers is needed");
    const std::vector<std::string> cells = split(line);

    if (!have_header) {
      have_header = true;
      header_cells = cells.size();
      for (std::size_t h = 0; h < cells.size(); ++h) {
        bool known = false;
        for (std::size_t c = 0; c < columns.size(); ++c) {
          if (cells[h] != columns[c].name) continue;
          if (index[c] >= 0)
            throw InputError(path + ":" + std::to_string(line_no) + ": column '" + cells[h] +
                             "' appears twice in the header");
          index[c] = static_cast<int>(h);
          known = true;
        }
        if (!known) table.ignored_columns.push_back(cells[h]);
      }
      std::string allowed;
      for (const auto& c : columns) allowed += (allowed.empty() ? "" : ",") + c.name;
      for (std::size_t c = 0; c < columns.size(); ++c) {
        table.present[c] = index[c] >= 0;
        if (columns[c].required && index[c] < 0)
          throw InputError(path + ":" + std::to_string(line_no) + ": the header lacks the column '" +
                           columns[c].name + "' (header: '" + line + "'; columns read: " + allowed +
                           ")");
      }
      continue;
    }

    if (cells.size() != header_cells)
      throw InputError(path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                       " cells, but the header has " + std::to_string(header_cells));
    table.line.push_back(line_no);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (index[c] < 0) continue;
      const std::string& cell = cells[static_cast<std::size_t>(index[c])];
      const std::string where = path + ":" + std::to_string(line_no) + ": column '" +
                                columns[c].name + "'";
      if (cell.empty()) {
        if (columns[c].required) throw InputError(where + " is empty; a number is required");
        table.values[c].push_back(std::nullopt);
        continue;
      }
      table.values[c].push_back(parse_cell(cell, columns[c], where));
    }
  }
  if (!have_header) throw InputError(path + ": the file is empty; a header row is required");
  if (table.line.empty()) throw InputError(path + ": the header is not followed by any data row");
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (index[c] < 0) table.values[c].assign(table.line.size(), std::nullopt);
  refuse_repeated_rows(table);
  return table;
}

}  // namespace granlab::calibrate
