#include "shapes/mesh_obj_numbers.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace spectra {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The next whitespace-separated token of `line` after `pos`, or an empty view at its end.
std::string_view next_token(std::string_view line, size_t& pos) {
  while (pos < line.size() && is_space(line[pos])) ++pos;
  const size_t start = pos;
  while (pos < line.size() && !is_space(line[pos])) ++pos;
  return line.substr(start, pos - start);
}

// from_chars takes no leading '+', which OBJ writers (and tinyobjloader) allow.
std::string_view without_plus(std::string_view token) {
  return token.size() > 1 && token[0] == '+' ? token.substr(1) : token;
}

template <typename T>
bool parse_whole(std::string_view token, T* value) {
  token = without_plus(token);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return ec == std::errc() && end == token.data() + token.size();
}

class LineChecker {
 public:
  LineChecker(const std::string& path, size_t line_number) : path_(path), line_(line_number) {}

  [[noreturn]] void fail(const std::string& reason) const {
    throw std::runtime_error("OBJ file \"" + path_ + "\": line " + std::to_string(line_) + ": " +
                             reason);
  }

  // `required` numbers, then up to `optional` more, each finite.
  void numbers(std::string_view line, size_t pos, const char* what, int required, int optional) const {
    for (int k = 0; k < required + optional; ++k) {
      const std::string_view token = next_token(line, pos);
      if (token.empty()) {
        if (k < required)
          fail(std::string(what) + " needs " + std::to_string(required) + " numbers, found " +
               std::to_string(k));
        return;
      }
      double value = 0;
      if (!parse_whole(token, &value))
        fail(std::string(what) + ": '" + std::string(token) + "' is not a number");
      if (!std::isfinite(value))
        fail(std::string(what) + ": '" + std::string(token) + "' is not finite");
    }
  }

  void face_indices(std::string_view line, size_t pos) const {
    for (std::string_view corner = next_token(line, pos); !corner.empty();
         corner = next_token(line, pos)) {
      size_t start = 0;
      while (start <= corner.size()) {
        size_t slash = corner.find('/', start);
        if (slash == std::string_view::npos) slash = corner.size();
        const std::string_view index = corner.substr(start, slash - start);
        if (!index.empty()) check_index(index);  // "1//3" leaves the texture coordinate out
        start = slash + 1;
      }
    }
  }

 private:
  void check_index(std::string_view token) const {
    constexpr int64_t kMax = std::numeric_limits<int32_t>::max();
    int64_t value = 0;
    std::string_view digits = without_plus(token);
    if (!digits.empty() && digits[0] == '-') digits.remove_prefix(1);
    const bool is_integer = !digits.empty() && digits.find_first_not_of("0123456789") == std::string_view::npos;
    if (!is_integer) fail("face index '" + std::string(token) + "' is not an integer");
    // An integer too long for int64 is out of range as well.
    if (!parse_whole(token, &value) || value == 0 || value > kMax || value < -kMax)
      fail("face index " + std::string(token) +
           " is out of range (indices count from 1, or back from -1, and lie within ±" +
           std::to_string(kMax) + ")");
  }

  const std::string& path_;
  size_t line_;
};

}  // namespace

void check_obj_numbers(const std::string& path, std::istream& in) {
  std::string text;
  for (size_t line_number = 1; std::getline(in, text); ++line_number) {
    const std::string_view line(text);
    size_t pos = 0;
    const std::string_view keyword = next_token(line, pos);
    if (keyword.size() > 2 || keyword.empty() || (keyword[0] != 'v' && keyword[0] != 'f')) continue;
    const LineChecker check(path, line_number);
    if (keyword == "v") check.numbers(line, pos, "vertex position", 3, 0);
    else if (keyword == "vn") check.numbers(line, pos, "normal", 3, 0);
    else if (keyword == "vt") check.numbers(line, pos, "texture coordinate", 1, 1);
    else if (keyword == "f") check.face_indices(line, pos);
  }
}

}  // namespace spectra
