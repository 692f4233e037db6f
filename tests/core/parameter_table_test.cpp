// `$name` lookup (core/src/scene/parameter_table.h): Mitsuba's longest-match rule, and a cost
// linear in the text, whatever the number of parameters (many `$` uses once cost seconds).
#include "scene/parameter_table.h"

#include <gtest/gtest.h>

#include <string>

#include "spectra/scene/scene_description.h"

namespace spectra::scene {
namespace {

TEST(ParameterTable, LongestDeclaredNameWins) {
  ParameterTable t;
  t.set("a", "1");
  t.set("ab", "2");
  t.set("abc", "3");
  ASSERT_NE(t.longest_match("abx"), nullptr);
  EXPECT_EQ(t.longest_match("abx")->second, "2");
  EXPECT_EQ(t.longest_match("abcd")->second, "3");
  EXPECT_EQ(t.longest_match("a")->second, "1");
  EXPECT_EQ(t.longest_match("b"), nullptr);
  EXPECT_EQ(t.longest_match(""), nullptr);
  t.set("ab", "4");  // a later value replaces the earlier one
  EXPECT_EQ(t.longest_match("ab$c")->second, "4");
}

TEST(ParameterTable, LookupCostDoesNotGrowWithTheNumberOfParameters) {
  // 20,000 parameters and 20,000 uses: comparing every name at every '$' is 4e8 steps.
  ParameterTable t;
  const int n = 20000;
  for (int k = 0; k < n; ++k) t.set("p" + std::to_string(k), std::to_string(k));
  std::size_t text_chars = 0;
  for (int k = 0; k < n; ++k) {
    const std::string use = "p" + std::to_string((k * 7919) % n) + ",";
    text_chars += use.size();
    ASSERT_NE(t.longest_match(use), nullptr);
    EXPECT_EQ(t.longest_match(use)->second, std::to_string((k * 7919) % n));
  }
  // Each lookup walks at most the characters of its use (twice: two lookups per use).
  EXPECT_LE(t.steps(), 2 * text_chars) << "steps for " << n << " uses of " << n << " parameters";
}

TEST(ParameterTable, SubstitutionThroughTheLoaderUsesTheLongestName) {
  const SceneDescription d = parse_scene_description(
      "<scene version=\"3.0.0\"><default name=\"r\" value=\"1\"/>"
      "<default name=\"rad\" value=\"2\"/><shape type=\"sphere\">"
      "<float name=\"radius\" value=\"$rad$r\"/></shape></scene>",
      SPECTRA_TEST_DATA_DIR "/scenes/virtual.xml");
  EXPECT_EQ(d.root->children_of("shape").at(0)->get_float("radius"), 21.0);
  try {
    // Only a substituted name can hold a '$': `-D x=a$b` with <default name="$x">.
    parse_scene_description("<scene version=\"3.0.0\"><default name=\"$x\" value=\"1\"/></scene>",
                            SPECTRA_TEST_DATA_DIR "/scenes/virtual.xml", {{"x", "a$b"}});
    ADD_FAILURE() << "a name with '$' was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("virtual.xml:1: default 'a$b': a parameter name cannot hold '$'"),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spectra::scene
