#include "calibrate/csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/errors.h"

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

}  // namespace

CsvTable read_csv(const std::string& path, const std::vector<CsvColumn>& columns) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the file for reading");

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
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw InputError(where + ": '" + cell + "' is not a finite number");
      if (columns[c].integer && !(v == std::floor(v) && std::abs(v) < 9.007199254740992e15))
        throw InputError(where + ": '" + cell + "' is not a whole number");
      if (!in_range(columns[c], v))
        throw InputError(where + ": " + cell + " is out of range; allowed: " +
                         range_text(columns[c]));
      table.values[c].push_back(v);
    }
  }
  if (!have_header) throw InputError(path + ": the file is empty; a header row is required");
  if (table.line.empty()) throw InputError(path + ": the header is not followed by any data row");
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (index[c] < 0) table.values[c].assign(table.line.size(), std::nullopt);
  return table;
}

}  // namespace granlab::calibrate
