#include "whirl/study/compare/Variation.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "whirl/core/Error.hpp"
#include "whirl/study/Sections.hpp"

namespace whirl::compare {

namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text + ",") {
    if (c == ',') {
      const auto a = cur.find_first_not_of(" \t"), b = cur.find_last_not_of(" \t");
      out.push_back(a == std::string::npos ? std::string() : cur.substr(a, b - a + 1));
      cur.clear();
    } else {
      cur += c;
    }
  }
  return out;
}

bool positiveNumber(const std::string& s) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && errno != ERANGE && std::isfinite(v) && v > 0.0;
}

/// Schema of plugin `key` of the interface of `section` (InputError listing the valid keys).
const PluginInfo& pluginInfo(const Registry& r, const std::string& section, const std::string& key) {
  const std::string context = "--vary " + section;
  auto check = [&](auto keys) {
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) return;
    std::string valid;
    for (const auto& k : keys) valid += (valid.empty() ? "" : ", ") + k;
    throw InputError(context + ": unknown " + section + " plugin '" + key + "'; valid: " +
                     (valid.empty() ? std::string("(none loaded)") : valid));
  };
  if (section == "element") return check(r.keys<ElementTransfer>()), r.info<ElementTransfer>(key);
  if (section == "search") return check(r.keys<EigenStrategy>()), r.info<EigenStrategy>(key);
  if (section == "damped_search") return check(r.keys<DampedEigenStrategy>()), r.info<DampedEigenStrategy>(key);
  return check(r.keys<TimeIntegrator>()), r.info<TimeIntegrator>(key);
}

const Selection* selectionOf(const std::string& key) {
  const std::string section = key.substr(0, key.find('.'));
  for (const auto& s : pluginSections())
    if (s.section == section) return &s;
  return nullptr;
}

}  // namespace

const std::vector<Selection>& pluginSections() {
  static const std::vector<Selection> s = [] {
    std::vector<Selection> v;
    for (const auto& sec : studySections()) {
      if (sec.plugin_kind.empty()) continue;
      const ParamSpec& key = sec.schema.specs().front();
      v.push_back({sec.name, key.name, key.default_value.value_or("")});
    }
    return v;
  }();
  return s;
}

Axis parseAxis(const std::string& option) {
  const auto eq = option.find('=');
  const std::string key = eq == std::string::npos ? option : option.substr(0, eq);
  const auto dot = key.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == key.size())
    throw InputError("--vary '" + option + "': expected section.key=value1,value2,... (e.g. element.subdivisions=1,2,4)");
  Axis a{key, splitList(option.substr(eq + 1)), true};
  for (const auto& v : a.values)
    if (v.empty()) throw InputError("--vary " + key + ": empty value in '" + option.substr(eq + 1) + "'");
  std::set<std::string> seen;
  for (const auto& v : a.values) {
    if (!seen.insert(v).second) throw InputError("--vary " + key + ": value '" + v + "' is listed twice");
    a.numeric = a.numeric && positiveNumber(v);
  }
  return a;
}

std::vector<std::string> Combination::overrides() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value_index.size(); ++i)
    if (const std::string* v = value(i)) out.push_back((*axes)[i].key + "=" + *v);
  return out;
}

std::string Combination::label() const {
  std::string out;
  for (const auto& o : overrides()) out += (out.empty() ? "" : " ") + o;
  return out;
}

const std::string* Combination::value(std::size_t axis) const {
  const int k = value_index[axis];
  return k < 0 ? nullptr : &(*axes)[axis].values[std::size_t(k)];
}

std::vector<Combination> combinations(const std::vector<Axis>& axes, const Registry& registry,
                                      const std::function<std::string(const std::string&)>& base_value) {
  if (axes.empty()) throw InputError("whirl compare needs at least one --vary section.key=value1,value2,...");
  for (std::size_t i = 0; i < axes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (axes[i].key == axes[j].key) throw InputError("--vary " + axes[i].key + " is given twice");
  // plugin keys named by selector axes must exist
  for (const auto& a : axes)
    if (const Selection* s = selectionOf(a.key); s && a.key == s->section + "." + s->selector)
      for (const auto& v : a.values) pluginInfo(registry, s->section, v);

  // the plugin a section selects in the combination `idx` (an axis, the study, or the default)
  auto selected = [&](const Selection& s, const std::vector<int>& idx) {
    std::string plugin = base_value(s.section + "." + s.selector);
    if (plugin.empty()) plugin = s.fallback;
    for (std::size_t j = 0; j < axes.size(); ++j)
      if (axes[j].key == s.section + "." + s.selector && idx[j] >= 0) plugin = axes[j].values[std::size_t(idx[j])];
    return plugin;
  };
  std::vector<Combination> out;
  std::vector<bool> declared(axes.size(), false);
  std::vector<int> idx(axes.size(), 0);
  std::set<std::vector<int>> seen;
  while (true) {
    Combination c{idx, nullptr};
    c.axes = &axes;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const Selection* s = selectionOf(axes[i].key);
      const std::string param = axes[i].key.substr(axes[i].key.find('.') + 1);
      if (!s || param == s->selector) {
        declared[i] = true;
        continue;
      }
      if (pluginInfo(registry, s->section, selected(*s, idx)).schema.find(param)) declared[i] = true;
      else c.value_index[i] = -1;
    }
    if (seen.insert(c.value_index).second) out.push_back(c);
    std::size_t k = axes.size();
    while (k > 0 && ++idx[k - 1] == int(axes[k - 1].values.size())) idx[--k] = 0;
    if (k == 0) break;
  }
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (declared[i]) continue;
    const Selection& s = *selectionOf(axes[i].key);
    std::set<std::string> plugins;
    for (const auto& c : out) plugins.insert(selected(s, c.value_index));
    std::string valid;
    for (const auto& p : plugins) {
      valid += (valid.empty() ? "" : "; ") + p + ": " + s.section + "." + s.selector;
      for (const auto& spec : pluginInfo(registry, s.section, p).schema.specs()) valid += ", " + s.section + "." + spec.name;
    }
    throw InputError("--vary " + axes[i].key + ": no selected " + s.section + " plugin declares '" +
                     axes[i].key.substr(s.section.size() + 1) + "'; valid keys (" + valid + ")");
  }
  return out;
}

}  // namespace whirl::compare
