// docs/plugins.md from the registries: what plugin_reference_test compares with the checked-in
// file, so that the reference cannot drift from the code.
#include <sstream>

#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// A table cell: '|' would end the cell early.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out.empty() ? "" : out;
}

template <typename Factory>
void write_category(std::ostringstream& out, const PluginRegistry<Factory>& registry, const std::string& title) {
  out << "## " << title << " (`<" << registry.category() << ">`)\n\n";
  for (const Plugin<Factory>& p : registry.plugins()) {
    out << "### `" << p.name << "`\n\n" << p.summary << "\n\n";
    if (!p.aliases.empty()) {
      out << "Also read under the names";
      for (size_t i = 0; i < p.aliases.size(); ++i) out << (i ? ", " : " ") << '`' << p.aliases[i] << '`';
      out << ".\n\n";
    }
    if (p.parameters.empty()) {
      out << "No parameters.\n\n";
      continue;
    }
    out << "| parameter | type | default | meaning |\n|---|---|---|---|\n";
    for (const ParameterDoc& d : p.parameters)
      out << "| " << cell(d.name) << " | " << cell(d.type) << " | " << cell(d.default_value) << " | " << cell(d.meaning)
          << " |\n";
    out << '\n';
  }
}

}  // namespace

std::string plugin_reference_markdown() {
  std::ostringstream out;
  out << "# Plugin reference\n\n"
         "Every plugin a scene may name, with its parameters. Generated from the plugin registries "
         "(core/include/spectra/scene/plugin_registry.h, lists in core/src/scene/registry/); `plugin_reference_test` fails "
         "when this file differs from them. Regenerate it with\n"
         "`SPECTRA_WRITE_PLUGIN_REFERENCE=1 build-h/tests/plugin_reference_test`.\n\n"
         "A parameter that no plugin reads is an error, never silently ignored. Spectral parameters "
         "(spectrum, rgb, float) also take a nested `<spectrum>` plugin; those marked texture also take a "
         "nested `<texture>`.\n\n";
  write_category(out, bsdf_plugins(), "BSDFs");
  write_category(out, emitter_plugins(), "Emitters");
  write_category(out, shape_plugins(), "Shapes");
  write_category(out, texture_plugins(), "Textures");
  write_category(out, spectrum_plugins(), "Spectra");
  write_category(out, sensor_plugins(), "Sensors");
  write_category(out, film_plugins(), "Films");
  write_category(out, rfilter_plugins(), "Reconstruction filters");
  write_category(out, sampler_plugins(), "Samplers");
  write_category(out, integrator_plugins(), "Integrators");
  std::string text = out.str();
  text.pop_back();  // one newline at the end of the file
  return text;
}

}  // namespace spectra
