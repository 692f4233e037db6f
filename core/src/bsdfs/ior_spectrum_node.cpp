#include "bsdfs/ior_spectrum_node.h"

#include <stdexcept>
#include <vector>

#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

struct Context {
  const SceneNode& parent;
  const std::string& name;
  const SceneNode& child;

  [[noreturn]] void fail(const SourceLocation& loc, const std::string& msg) const {
    throw SceneError(loc, parent.describe() + ": parameter '" + name + "': " + msg);
  }
  double required(const std::string& key) const {
    if (!child.has(key))
      fail(child.loc, child.describe() + " needs the float parameter '" + key + "'");
    return child.get_float(key);
  }
  // A factory's std::invalid_argument names the coefficient ("parameter C2 = ..."): report it at
  // that coefficient's line, else at the spectrum's.
  template <typename Make>
  std::shared_ptr<const IorSpectrum> build(Make&& make, const std::vector<std::string>& keys) const {
    try {
      return make();
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      SourceLocation loc = child.loc;
      for (const std::string& k : keys)
        if (what.find("parameter " + k + " ") != std::string::npos)
          if (const Property* p = child.find(k)) loc = p->loc;
      fail(loc, what);
    }
  }
};

constexpr int kMaxSellmeierTerms = 8;  // make_sellmeier's limit

std::shared_ptr<const IorSpectrum> sellmeier(const Context& c) {
  std::vector<double> B, C;
  std::vector<std::string> keys;
  for (int i = 1; i <= kMaxSellmeierTerms; ++i) {
    const std::string b = "B" + std::to_string(i), k = "C" + std::to_string(i);
    if (i > 1 && !c.child.has(b) && !c.child.has(k)) continue;
    // Both halves of a term, or neither: a lone B or C is a typo, not a term.
    B.push_back(c.required(b));
    C.push_back(c.required(k));
    keys.push_back(b);
    keys.push_back(k);
  }
  return c.build([&] { return make_sellmeier(B, C); }, keys);
}

std::shared_ptr<const IorSpectrum> cauchy(const Context& c) {
  const double A = c.required("A"), B_nm2 = c.required("B");
  return c.build([&] { return make_cauchy(A, B_nm2); }, {"A", "B"});
}

std::shared_ptr<const IorSpectrum> irregular(const Context& c) {
  const std::vector<double> l = number_list_property(c.child, "wavelengths"),
                            v = number_list_property(c.child, "values");
  return c.build([&] { return make_tabulated_ior(l, v); }, {});
}

}  // namespace

std::shared_ptr<const IorSpectrum> ior_from_spectrum_node(const SceneNode& parent, const std::string& name,
                                                          const SceneNode& child) {
  const Context c{parent, name, child};
  if (child.category != "spectrum")
    c.fail(child.loc, "a nested " + child.category + " '" + child.type + "' is not an index of refraction");
  if (child.type == "sellmeier") return sellmeier(c);
  if (child.type == "cauchy") return cauchy(c);
  if (child.type == "irregular") return irregular(c);
  if (child.type == "uniform") {
    const double value = c.required("value");
    return c.build([&] { return make_constant(value); }, {});
  }
  c.fail(child.loc, "spectrum '" + child.type +
                        "' is not an index of refraction (supported: sellmeier, cauchy, irregular, uniform, "
                        "or a <spectrum value=\"nm:n, ...\"> table)");
}

std::shared_ptr<const IorSpectrum> ior_from_tabulated_property(const SceneNode& parent, const Property& p) {
  return parent.with_parameter(p.name, [&] { return make_tabulated_ior(p.wavelengths_nm, p.values); });
}

}  // namespace spectra
