#pragma once
// Shared by the interface contract suites (tests/contract/README.md): the registry a program
// sees (built-in analyses, the build's plugins and every folder of WHIRL_PLUGIN_PATH), and the
// contract cases, read from tests/contract/contract_cases.toml and from every file listed in
// WHIRL_CONTRACT_CASES (colon-separated), so that a third-party plugin ships its own cases.
//
// A cases file holds one array of tables per interface: [[element]], [[search]],
// [[damped_search]], [[integrator]], [[analysis]] (the bearing suite reads [[case]] from the
// same files). Each entry names a `key`, optional `params` (plugin parameters, in the entry's
// `units`, default si) and the claims its suite reads. A registered key without an entry is
// checked with its default parameters; an entry whose key is not registered fails.
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "whirl/plugin/Registry.hpp"

namespace whirl::contract {

/// The registry of `whirl run`: built-in analyses, then every plugin of pluginSearchPath({})
/// (WHIRL_PLUGIN_PATH, then the build's plugin folder next to the test executable).
Registry& registry();

struct Case {
  std::string kind;   ///< the array it came from: element, search, ...
  std::string key;    ///< registry key
  std::string label;  ///< test-name safe, unique: key_0, key_1, ...
  std::string file;   ///< the cases file ("" for a key checked with its defaults)
  bool registered = true;
  RawParams params;   ///< plugin parameters (text, as a model file gives them)
  Units units;        ///< unit system of `params`
  toml::table entry;  ///< the whole entry (claims)

  double real(const char* name, double fallback) const { return entry[name].value_or(fallback); }
  bool flag(const char* name, bool fallback) const { return entry[name].value_or(fallback); }
  std::string text(const char* name, const std::string& fallback) const {
    return entry[name].value_or(fallback);
  }
  std::vector<std::string> texts(const char* name) const;
  /// A path of the entry, resolved against the folder of its file.
  std::string path(const char* name) const;
};

/// The cases of one array over `keys` (the registered keys of its interface): every entry of
/// the case files, plus a default case for every key without one.
std::vector<Case> cases(const std::string& kind, const std::vector<std::string>& keys);

template <class I> std::vector<Case> casesFor(const std::string& kind) {
  return cases(kind, registry().keys<I>());
}

/// The implementation of a case, made through the registry as a program makes it.
template <class I> std::unique_ptr<I> make(const Case& c) {
  return registry().make<I>(c.key, c.params, c.units, "contract case " + c.label);
}

/// Everything written to the standard output and error streams (C++ and C) while `f` runs.
std::string captureOutput(const std::function<void()>& f);

/// gtest prints a parameter through PrintTo: the case's label, not its bytes.
inline void PrintTo(const Case& c, std::ostream* os) { *os << c.label; }

}  // namespace whirl::contract
