// docs/plugins.md is what the plugin registries say (plugin_registry.h): the reference cannot
// drift from the code. With SPECTRA_WRITE_PLUGIN_REFERENCE=1 the suite rewrites the file instead.
// Also checks the registries themselves: names are unique within a category, every plugin has a
// summary, and the "supported: ..." of an unknown-plugin error names every registered plugin.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "render_helpers.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/render/scene_builder.h"

using namespace spectra;

namespace {

const char* const kReference = SPECTRA_SOURCE_DIR "/docs/plugins.md";

template <typename Factory>
void expect_well_formed(const PluginRegistry<Factory>& registry) {
  SCOPED_TRACE(registry.category());
  std::set<std::string> names;
  for (const Plugin<Factory>& p : registry.plugins()) {
    EXPECT_TRUE(names.insert(p.name).second) << "two plugins named " << p.name;
    for (const std::string& a : p.aliases) EXPECT_TRUE(names.insert(a).second) << "alias " << a << " taken";
    EXPECT_FALSE(p.summary.empty()) << p.name;
    EXPECT_TRUE(p.build) << p.name;
    std::set<std::string> parameters;
    for (const ParameterDoc& d : p.parameters) {
      if (d.name.front() != '(') EXPECT_TRUE(parameters.insert(d.name).second) << p.name << "." << d.name;
      EXPECT_FALSE(d.type.empty() || d.meaning.empty()) << p.name << "." << d.name;
    }
  }
  for (const std::string& name : names) {
    EXPECT_EQ(registry.find(name) != nullptr, true) << name;
    EXPECT_NE(supported_plugins(registry.category()).find(name), std::string::npos) << name;
  }
}

}  // namespace

TEST(PluginReference, DocsPluginsMdIsGeneratedFromTheRegistries) {
  const std::string generated = plugin_reference_markdown() + "\n";
  if (std::getenv("SPECTRA_WRITE_PLUGIN_REFERENCE")) {
    std::ofstream(kReference) << generated;
    GTEST_SKIP() << "wrote " << kReference;
  }
  std::ifstream in(kReference);
  ASSERT_TRUE(in) << kReference << " is missing";
  std::stringstream checked_in;
  checked_in << in.rdbuf();
  EXPECT_TRUE(checked_in.str() == generated)
      << kReference << " differs from the registries; regenerate it with SPECTRA_WRITE_PLUGIN_REFERENCE=1";
}

TEST(PluginReference, RegistriesAreWellFormed) {
  expect_well_formed(bsdf_plugins());
  expect_well_formed(emitter_plugins());
  expect_well_formed(shape_plugins());
  expect_well_formed(texture_plugins());
  expect_well_formed(spectrum_plugins());
  expect_well_formed(sensor_plugins());
  expect_well_formed(film_plugins());
  expect_well_formed(rfilter_plugins());
  expect_well_formed(sampler_plugins());
  expect_well_formed(integrator_plugins());
}

// The film names Mitsuba scenes use all load, and the help text lists each of them (the
// help once listed hdrfilm alone while the builder also took specfilm and spectralfilm).
TEST(PluginReference, EveryFilmNameTheHelpListsLoads) {
  for (const char* film : {"hdrfilm", "specfilm", "spectralfilm"}) {
    EXPECT_NE(supported_plugins("film").find(film), std::string::npos) << film;
    const std::string xml = std::string("<scene version=\"3.0.0\"><sensor type=\"perspective\"><film type=\"") + film +
                            "\"><integer name=\"width\" value=\"4\"/><integer name=\"height\" value=\"4\"/></film></sensor></scene>";
    EXPECT_EQ(test::build_error(xml), "(no error)") << film;
  }
  EXPECT_NE(test::build_error("<scene version=\"3.0.0\"><sensor type=\"perspective\"><film type=\"ldrfilm\"/></sensor></scene>")
                .find("unknown film plugin 'ldrfilm' (supported: hdrfilm (also specfilm, spectralfilm))"),
            std::string::npos);
}
