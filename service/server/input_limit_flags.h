#pragma once
// The `spectra serve` flags that set a request's spectra::InputLimits (input_limits.h), in one
// table read by the flag parser, the usage text and the error mapping: the core names a limit by
// its field ("more than max_mesh_bytes = 536870912"), the client knows it by its flag.
#include <cstdint>
#include <string>
#include <vector>

#include "spectra/scene/input_limits.h"

namespace spectra::service {

struct InputLimitFlag {
  const char* flag;   // "--max-mesh-bytes"
  const char* field;  // "max_mesh_bytes": how the core's refusals name it
  int64_t min, max;   // the values the flag accepts
  void (*set)(InputLimits&, int64_t);
};

const std::vector<InputLimitFlag>& input_limit_flags();
// The entry for a flag, or nullptr.
const InputLimitFlag* find_input_limit_flag(const std::string& flag);
// Replaces each "field = " of a core refusal by "flag = " and returns true when there was one:
// the refusal is then the server's limit (RESOURCE_EXHAUSTED), not bad input.
bool name_input_limit_flags(std::string& message);

}  // namespace spectra::service
