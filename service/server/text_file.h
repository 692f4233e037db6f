#pragma once
// Whole small files the service and the command line read as text: scenes, tokens, TLS keys and
// certificates, plans.
#include <stdexcept>
#include <string>

namespace spectra::service {

// A file that cannot be opened or read: bad input of whoever named it.
struct FileReadError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The bytes of `path`; FileReadError "cannot read the <what> '<path>'".
std::string read_whole_file(const std::string& path, const std::string& what);

// `s` without leading and trailing ASCII white space (a token file's newline).
std::string trim_space(const std::string& s);

}  // namespace spectra::service
