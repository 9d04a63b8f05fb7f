#include "whirl/io/Listing.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl {

namespace {

std::string showUnit(const ParamSpec& s) {
  const bool real = s.type == ParamType::Real || s.type == ParamType::RealList;
  if (!real || s.quantity == Quantity::Dimensionless) return "-";
  return Units(UnitSystem::US).label(s.quantity) + " | " + Units(UnitSystem::SI).label(s.quantity);
}

std::string showRange(const ParamSpec& s) {
  if (!s.choices.empty()) {
    std::string c;
    for (const auto& v : s.choices) c += (c.empty() ? "" : ", ") + v;
    return "{" + c + "}";
  }
  if (s.type == ParamType::Boolean || s.type == ParamType::Text || s.type == ParamType::TextList ||
      s.type == ParamType::Path)
    return "";
  auto bound = [&](double v) {
    if (s.type == ParamType::Integer && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
    return shortest(v);
  };
  return "[" + bound(s.min) + ", " + bound(s.max) + "]";
}

const char* outputName(TableOutput o) {
  switch (o) {
    case TableOutput::Report: return "report";
    case TableOutput::Files: return "files";
    case TableOutput::CsvOnly: return "csv";
  }
  return "?";
}

}  // namespace

std::string listedDefault(const ParamSpec& s) {
  if (!s.default_value) return "(unset)";
  if (s.type != ParamType::Real) return s.default_value->empty() ? "\"\"" : *s.default_value;
  const std::string value = shortest(std::strtod(s.default_value->c_str(), nullptr));  // SI, as declared
  if (s.quantity == Quantity::Dimensionless) return value;
  return value + " " + Units(UnitSystem::SI).label(s.quantity);
}

std::string describeSpec(const ParamSpec& s, const std::string& indent) {
  std::ostringstream out;
  out << indent << std::left << std::setw(20) << s.name << " " << std::setw(8) << name(s.type) << " default "
      << std::setw(14) << listedDefault(s) << " unit " << std::setw(24) << showUnit(s) << " " << showRange(s) << "\n"
      << indent << "  " << s.description << "\n";
  return out.str();
}

void listPlugins(const Registry& registry, std::ostream& out) {
  std::string kind;
  bool first = true;
  for (const auto& p : registry.list()) {
    if (p.kind == InterfaceKind<Analysis>::name) continue;  // whirl analyses lists them
    if (p.kind != kind) {
      kind = p.kind;
      out << (first ? "" : "\n") << "[" << kind << "]\n";
      first = false;
    }
    out << "  " << p.key << " - " << p.description << "\n    file: " << p.source << "\n";
    for (const auto& s : p.schema.specs()) out << describeSpec(s, "    ");
  }
  if (kind.empty()) out << "(no plugins found on the search path)\n";
}

void listAnalyses(const Registry& registry, std::ostream& out, const std::string& only) {
  const auto keys = registry.keys<Analysis>();
  if (!only.empty() && !registry.has<Analysis>(only)) {
    std::string valid;
    for (const auto& k : keys) valid += (valid.empty() ? "" : ", ") + k;
    throw InputError("whirl analyses: unknown analysis '" + only + "'; valid: " + valid);
  }
  bool first = true;
  for (const std::string system : {"rotor", "isolated_mass"}) {
    for (const auto& key : keys) {
      const AnalysisInfo& a = registry.info<Analysis>(key);
      if (a.system != system || (!only.empty() && key != only)) continue;
      out << (first ? "" : "\n") << "[" << key << "] - " << a.description << "\n    system: " << a.system
          << "    file: " << a.source << "\n";
      first = false;
      if (!a.reads.empty()) {
        out << "    also reads:";
        for (const auto& r : a.reads) out << " [" << r << "]";
        out << "\n";
      }
      if (a.schema.specs().empty()) out << "    (no study keys)\n";
      for (const auto& s : a.schema.specs()) out << describeSpec(s, "    ");
      out << "    tables:";
      for (std::size_t i = 0; i < a.tables.size(); ++i)
        out << (i ? ", " : " ") << a.tables[i]->name << " (" << outputName(a.tables[i]->output) << ")";
      out << "\n";
    }
  }
  if (first) out << "(no analyses registered)\n";
}

}  // namespace whirl
