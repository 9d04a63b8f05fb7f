#include "whirl/core/ParamText.hpp"

#include <set>

#include "whirl/core/NumberText.hpp"

namespace whirl {

std::string valueText(const ParamSpec& spec, const ParamSet::Value& v, const Units& shown) {
  const std::string unit = spec.quantity != Quantity::Dimensionless ? " " + shown.label(spec.quantity) : "";
  if (const double* si = std::get_if<double>(&v)) return significant(shown.fromSI(spec.quantity, *si), 6) + unit;
  if (const long* i = std::get_if<long>(&v)) return std::to_string(*i);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* list = std::get_if<std::vector<double>>(&v)) {
    std::string out;
    for (double x : *list) out += (out.empty() ? "" : ", ") + significant(shown.fromSI(spec.quantity, x), 6);
    return out + unit;
  }
  if (const auto* words = std::get_if<std::vector<std::string>>(&v)) {
    std::string out;
    for (const auto& w : *words) out += (out.empty() ? "" : ", ") + w;
    return out;
  }
  return std::get<std::string>(v);
}

std::string describeParams(const ParamSchema& schema, const RawParams& raw, const Units& written, const Units& shown,
                           const std::map<std::string, ParamSet::Value>& typed) {
  ParamSet values = schema.validate(raw, written, "report");
  for (const auto& [name, value] : typed) values.set(name, value);
  std::set<std::string> names;
  for (const auto& [name, given] : raw) names.insert(name);
  for (const auto& [name, value] : typed) names.insert(name);
  std::string out;
  for (const auto& name : names) {
    const ParamSpec* spec = schema.find(name);
    out += " " + name + "=" + valueText(*spec, values.values().at(name), shown);
  }
  return out;
}

}  // namespace whirl
