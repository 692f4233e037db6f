#include "spectra/color/embedded_data.h"

#include <sstream>
#include <stdexcept>

namespace spectra {

std::vector<double> CsvTable::column(const std::string& name) const {
  for (size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] != name) continue;
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& row : rows) out.push_back(row[c]);
    return out;
  }
  throw std::runtime_error("table has no column '" + name + "'");
}

static std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(field);
  return fields;
}

CsvTable embedded_table(const std::string& name) {
  const auto& files = embedded_files();
  auto it = files.find(name);
  if (it == files.end()) throw std::runtime_error("no embedded data file '" + name + "'");
  CsvTable table;
  std::istringstream in{std::string(it->second)};
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    auto fields = split_commas(line);
    if (table.columns.empty()) {
      table.columns = fields;
      continue;
    }
    if (fields.size() != table.columns.size())
      throw std::runtime_error(name + ":" + std::to_string(line_no) + ": expected " +
                               std::to_string(table.columns.size()) + " fields");
    std::vector<double> row;
    for (const auto& f : fields) row.push_back(std::stod(f));
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace spectra
