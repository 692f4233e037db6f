#pragma once
// Text helpers for the Mitsuba 3 XML loader (private to core/src/scene): strict number parsing,
// list tokenizing, byte-offset → line mapping, and the Mitsuba 0.x camelCase → snake_case upgrade.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace spectra::scene {

// Splits a list value such as "0.5, 0.2 0.1" at commas and whitespace; empty pieces are dropped
// (Mitsuba's string::tokenize does the same).
std::vector<std::string> tokenize_list(std::string_view text);

// Strict decimal parsing: the whole token (surrounding whitespace aside) must be one finite
// number within float range (the renderer's precision). On failure returns false and sets
// `reason` to a phrase such as "is not a number".
bool parse_finite_double(std::string_view token, double& out, std::string& reason);
// Integers must fit in ±2^53 so that they survive storage as a double (Property::number).
bool parse_integer(std::string_view token, int64_t& out, std::string& reason);

// Maps byte offsets of one file to 1-based line numbers.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text);
  int line_of(std::ptrdiff_t offset) const;

 private:
  std::vector<std::size_t> line_starts_;
};

// Mitsuba 3's in-memory upgrade of pre-2.0 scenes (src/core/xml.cpp, upgrade_tree): an
// underscore goes between a lower-case letter and the upper-case run after it, and the run is
// lower-cased: "maxDepth" → "max_depth", "toWorld" → "to_world", "intIOR" → "int_ior".
std::string camel_to_snake(const std::string& name);

// Scene version "major.minor.patch" (1 to 3 parts of digits). False when malformed.
bool parse_version(std::string_view text, int version[3]);

}  // namespace spectra::scene
