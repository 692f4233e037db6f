#include "server/text_file.h"

#include <fstream>
#include <sstream>

namespace spectra::service {

std::string read_whole_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileReadError("cannot read the " + what + " '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw FileReadError("cannot read the " + what + " '" + path + "'");
  return ss.str();
}

std::string trim_space(const std::string& s) {
  const char* ws = " \t\r\n\f\v";
  const size_t first = s.find_first_not_of(ws);
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(ws) - first + 1);
}

}  // namespace spectra::service
