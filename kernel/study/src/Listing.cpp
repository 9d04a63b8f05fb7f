#include "whirl/study/Listing.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/study/Sections.hpp"

namespace whirl {

namespace {

bool isReal(const ParamSpec& s) { return s.type == ParamType::Real || s.type == ParamType::RealList; }

std::string showUnit(const ParamSpec& s) {
  if (!isReal(s) || s.quantity == Quantity::Dimensionless) return "-";
  return Units(UnitSystem::US).label(s.quantity) + " | " + Units(UnitSystem::SI).label(s.quantity);
}

std::string showRange(const ParamSpec& s) {
  if (!s.choices.empty()) {
    std::string c;
    for (const auto& v : s.choices) c += (c.empty() ? "" : ", ") + (v.empty() ? std::string("\"\"") : v);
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

/// Markdown cell text: pipes escaped, newlines folded.
std::string cell(std::string t) {
  std::string o;
  for (char c : t) {
    if (c == '|') o += "\\|";
    else if (c == '\n') o += ' ';
    else o += c;
  }
  return o;
}

/// The default in Markdown: as listed (SI), plus the US value where the label differs.
std::string markdownDefault(const ParamSpec& s) {
  std::string d = listedDefault(s);
  if (d == "\"\"") return "(empty)";
  if (d == "(unset)") return "(none)";
  if (s.type == ParamType::Real && s.default_value && s.quantity != Quantity::Dimensionless) {
    const Units us(UnitSystem::US), si(UnitSystem::SI);
    if (us.label(s.quantity) != si.label(s.quantity)) {
      const double v = std::strtod(s.default_value->c_str(), nullptr);
      d += " (" + shortest(us.fromSI(s.quantity, v)) + " " + us.label(s.quantity) + ")";
    }
  }
  return d;
}

void markdownKeys(const ParamSchema& schema, std::ostream& out) {
  if (schema.specs().empty()) {
    out << "No study keys.\n";
    return;
  }
  out << "| key | type | default | unit (US \\| SI) | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& s : schema.specs()) {
    std::string range = showRange(s);
    if (range == "[-inf, inf]") range = "";
    out << "| `" << s.name << "` | " << name(s.type) << " | " << cell(markdownDefault(s)) << " | "
        << cell(showUnit(s) == "-" ? "" : showUnit(s)) << " | " << cell(range) << " | " << cell(s.description) << " |\n";
  }
}

std::string columnUnit(const ColumnUnit& u) {
  const std::string us = u.label(Units(UnitSystem::US)), si = u.label(Units(UnitSystem::SI));
  return us == si ? us : us + " | " + si;
}

const char* roleName(ColumnRole r) {
  switch (r) {
    case ColumnRole::Key: return "key";
    case ColumnRole::Mode: return "mode";
    case ColumnRole::Method: return "method";
    case ColumnRole::Value: return "value";
    case ColumnRole::Info: return "info";
  }
  return "?";
}

void markdownTables(const AnalysisInfo& a, std::ostream& out) {
  for (const auto& t : a.tables) {
    out << "\n`" << t->name << ".csv` (" << outputName(t->output) << "): " << cell(t->title) << "\n\n";
    out << "| column | unit (US \\| SI) | role |\n|---|---|---|\n";
    for (const auto& c : t->columns)
      out << "| " << cell(c.name) << (c.repeated ? " (repeated)" : "") << " | " << cell(columnUnit(c.unit)) << " | "
          << roleName(c.role) << (c.tracked ? ", compared" : "") << " |\n";
  }
}

void markdownAnalysis(const std::string& key, const AnalysisInfo& a, std::ostream& out) {
  out << "\n### `" << key << "`\n\n" << cell(a.description) << ".\n\nSystem: " << a.system;
  if (!a.reads.empty()) {
    out << "; also reads";
    for (std::size_t i = 0; i < a.reads.size(); ++i) out << (i ? ", " : " ") << "[`[" << a.reads[i] << "]`](#" << a.reads[i] << ")";
  }
  out << ".\n\n";
  markdownKeys(a.schema, out);
  markdownTables(a, out);
}

void markdownSection(const StudySection& s, std::ostream& out) {
  out << "\n<a id=\"" << s.name << "\"></a>\n\n### `[" << s.name << "]`\n\n" << cell(s.description) << " (read by "
      << s.read_by << (s.system.empty() ? "" : ", " + s.system + " models") << ").\n\n";
  markdownKeys(s.schema, out);
  if (!s.plugin_kind.empty())
    out << "\nThe other keys of the section are the parameters of the selected plugin: see the `" << s.plugin_kind
        << "` plugins in [plugins.md](plugins.md).\n";
}

void textSection(const StudySection& s, std::ostream& out) {
  out << "[" << s.name << "] (shared section) - " << s.description << "\n    system: "
      << (s.system.empty() ? std::string("every") : s.system) << "    read by: " << s.read_by << "\n";
  for (const auto& spec : s.schema.specs()) out << describeSpec(spec, "    ");
  if (!s.plugin_kind.empty()) out << "    + the parameters of the selected " << s.plugin_kind << " plugin (whirl plugins)\n";
}

void textAnalysis(const std::string& key, const AnalysisInfo& a, std::ostream& out) {
  out << "[" << key << "] - " << a.description << "\n    system: " << a.system << "    file: " << a.source << "\n";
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

const char* systemTitle(const std::string& system) { return system == "rotor" ? "Rotor analyses" : "Isolated-mass analyses"; }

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

void listPlugins(const Registry& registry, std::ostream& out, ListingFormat format) {
  const bool md = format == ListingFormat::Markdown;
  if (md)
    out << "# Plugins and their parameters\n\n"
           "Generated by `whirl plugins --markdown` (the plugins built with Whirl); a test regenerates it, so it is\n"
           "what the code declares. Parameters go in the model (bearings) or in the study section that selects\n"
           "the plugin (`[element]`, `[search]`, `[damped_search]`, `[integrator]`); reals are given in the\n"
           "model's unit system, defaults and ranges are stated in SI.\n";
  std::string kind;
  bool first = true;
  for (const auto& p : registry.list()) {
    if (p.kind == InterfaceKind<Analysis>::name) continue;  // whirl analyses lists them
    if (p.kind != kind) {
      kind = p.kind;
      if (md) out << "\n## " << kind << "\n";
      else out << (first ? "" : "\n") << "[" << kind << "]\n";
      first = false;
    }
    if (md) {
      out << "\n### `" << p.key << "`\n\n" << cell(p.description) << " (`" << std::filesystem::path(p.source).filename().string()
          << "`).\n\n";
      markdownKeys(p.schema, out);
      continue;
    }
    out << "  " << p.key << " - " << p.description << "\n    file: " << p.source << "\n";
    for (const auto& s : p.schema.specs()) out << describeSpec(s, "    ");
  }
  if (kind.empty()) out << "(no plugins found on the search path)\n";
}

void listAnalyses(const Registry& registry, std::ostream& out, const std::string& only, ListingFormat format) {
  const bool md = format == ListingFormat::Markdown;
  const auto keys = registry.keys<Analysis>();
  const StudySection* section = nullptr;
  for (const auto& s : studySections())
    if (s.name == only) section = &s;
  if (!only.empty() && !registry.has<Analysis>(only) && !section) {
    std::string valid;
    for (const auto& k : keys) valid += (valid.empty() ? "" : ", ") + k;
    std::string shared;
    for (const auto& s : studySections()) shared += (shared.empty() ? "" : ", ") + s.name;
    throw InputError("whirl analyses: unknown analysis '" + only + "'; valid: " + valid + "; shared sections: " + shared);
  }
  if (md)
    out << "# Study keys of every analysis\n\n"
           "Generated by `whirl analyses --markdown`; a test regenerates it, so every key, default, unit and range\n"
           "here is the one the code declares. A study section `[NAME]` (or `[NAME@LABEL]` of an instance) holds\n"
           "the keys of analysis NAME; reals are given in the model's unit system unless the key names its unit\n"
           "(`_hz`, `_rpm`, `_deg`); defaults and ranges are stated in SI; a key without default is optional or\n"
           "required as its meaning says. Each table is written as\n"
           "`NAME.csv` and into `results.json`; *report* tables are also printed. Column roles: *key* and *mode*\n"
           "identify a row, *value* is a result (*compared*: followed by `whirl compare`), *info* describes it.\n";
  bool first = true;
  for (const std::string system : {"rotor", "isolated_mass"}) {
    bool heading = false;
    for (const auto& key : keys) {
      const AnalysisInfo& a = registry.info<Analysis>(key);
      if (a.system != system || (!only.empty() && key != only)) continue;
      if (md && !heading) out << "\n## " << systemTitle(system) << "\n";
      heading = true;
      if (md) markdownAnalysis(key, a, out);
      else {
        out << (first ? "" : "\n");
        textAnalysis(key, a, out);
      }
      first = false;
    }
  }
  if (md && only.empty()) out << "\n## Shared sections\n";
  for (const auto& s : studySections()) {
    if (!only.empty() && s.name != only) continue;
    if (md) markdownSection(s, out);
    else {
      out << (first ? "" : "\n");
      textSection(s, out);
    }
    first = false;
  }
  if (first) out << "(no analyses registered)\n";
}

}  // namespace whirl
