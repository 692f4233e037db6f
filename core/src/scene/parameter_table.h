#pragma once
// The `$name` parameters of a scene (private to core/src/scene): `-D` overrides, then the
// `<default>`s seen so far in document order. Substitution replaces `$` + the longest declared
// name that follows it (Mitsuba 3's rule, src/core/xml.cpp). Names live in a trie, so finding
// the match costs the length of the text walked, never the number of parameters: comparing every
// `$` with every name made a scene with tens of thousands of each take seconds to load.
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace spectra::scene {

class ParameterTable {
 public:
  using Entry = std::pair<const std::string, std::string>;

  // Adds `name` or replaces its value. A name must be non-empty and hold no '$' (the walk stops
  // at a '$', so that every character of a text is walked at most once per '$' before it).
  void set(const std::string& name, const std::string& value);
  // The entry whose name is the longest prefix of `text`, or nullptr.
  const Entry* longest_match(std::string_view text) const;
  bool contains(const std::string& name) const { return entries_.count(name) != 0; }

  // Trie nodes visited by longest_match so far: the work substitution did (tests bound it).
  std::size_t steps() const { return steps_; }

 private:
  struct Node {
    std::map<char, int> next;
    const Entry* entry = nullptr;
  };
  std::map<std::string, std::string> entries_;
  std::vector<Node> nodes_{1};
  mutable std::size_t steps_ = 0;
};

}  // namespace spectra::scene
