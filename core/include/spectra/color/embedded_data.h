#pragma once
// Tables from core/data (CIE observer, illuminants, conductor indices, ...), compiled into the
// library by core/data/embed_data.cmake so that no data file is needed at run time.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace spectra {

// All embedded files by their path relative to core/data, e.g. "conductors/Au.csv".
const std::map<std::string, std::string_view>& embedded_files();

// A numeric CSV table: '#' lines are comments, the first other line is the header.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Column by name; throws std::runtime_error naming the table when missing.
  std::vector<double> column(const std::string& name) const;
};

// Parses the embedded file `name`; throws std::runtime_error when it is missing or malformed.
CsvTable embedded_table(const std::string& name);

}  // namespace spectra
