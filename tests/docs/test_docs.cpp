// The documentation says what the code does. docs/reference/ is the generated study-key and
// plugin reference: it must equal what `whirl analyses --markdown` and `whirl plugins
// --markdown` print now. Every default the hand-written docs state ("`key` (default X)" in
// prose, "key = v   # default X" in an INI example) must be the default its schema declares.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "TestSupport.hpp"
#include "whirl/study/Listing.hpp"
#include "whirl/study/Sections.hpp"

namespace fs = std::filesystem;

namespace {

using whirl::test::registry;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// First differing line of two texts ("" if equal).
std::string firstDifference(const std::string& want, const std::string& got) {
  std::istringstream a(want), b(got);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ha = bool(std::getline(a, la)), hb = bool(std::getline(b, lb));
    if (!ha && !hb) return "";
    if (!ha || !hb || la != lb)
      return "line " + std::to_string(line) + ": file has '" + (ha ? la : "<end>") + "', the code prints '" +
             (hb ? lb : "<end>") + "'";
  }
}

void expectReference(const std::string& file, const std::string& printed, const char* command) {
  const fs::path p = fs::path(WHIRL_SOURCE_DIR) / "docs" / "reference" / file;
  ASSERT_TRUE(fs::exists(p)) << p;
  EXPECT_EQ(firstDifference(slurp(p), printed), "")
      << p << " is stale; regenerate it with `build/bin/whirl " << command << " --markdown > docs/reference/" << file << "`";
}

TEST(Reference, AnalysesListingIsTheGeneratedOne) {
  std::ostringstream out;
  whirl::listAnalyses(registry(), out, "", whirl::ListingFormat::Markdown);
  expectReference("analyses.md", out.str(), "analyses");
}

TEST(Reference, PluginsListingIsTheGeneratedOne) {
  std::ostringstream out;
  whirl::listPlugins(registry(), out, whirl::ListingFormat::Markdown);
  expectReference("plugins.md", out.str(), "plugins");
}

TEST(Reference, EveryAnalysisAndSharedSectionIsListed) {
  const std::string text = slurp(fs::path(WHIRL_SOURCE_DIR) / "docs" / "reference" / "analyses.md");
  for (const auto& key : registry().keys<whirl::Analysis>())
    EXPECT_NE(text.find("### `" + key + "`"), std::string::npos) << key;
  for (const auto& s : whirl::studySections()) EXPECT_NE(text.find("### `[" + s.name + "]`"), std::string::npos) << s.name;
}

// --- documented defaults ------------------------------------------------------------------

/// Every declaration of parameter `key`: in section `section` only, or anywhere if "".
std::vector<whirl::ParamSpec> declarations(const std::string& section, const std::string& key) {
  std::vector<whirl::ParamSpec> out;
  auto add = [&](const whirl::ParamSchema& s) {
    if (const auto* spec = s.find(key)) out.push_back(*spec);
  };
  const std::string base = section.substr(0, section.find('@'));
  for (const auto& a : registry().keys<whirl::Analysis>())
    if (section.empty() || a == base) add(registry().info<whirl::Analysis>(a).schema);
  for (const auto& s : whirl::studySections()) {
    if (!section.empty() && s.name != base) continue;
    add(s.schema);
    for (const auto& p : registry().list())  // a selection section also holds its plugins' parameters
      if (!s.plugin_kind.empty() && p.kind == s.plugin_kind) add(p.schema);
  }
  if (section.empty())
    for (const auto& p : registry().list()) add(p.schema);
  return out;
}

/// `documented` read as `spec`'s default: booleans on/off/true/false, numbers numerically (an
/// SI prefix on the SI unit label allowed: "208 GPa"), words exactly.
bool sameDefault(const whirl::ParamSpec& spec, std::string documented) {
  if (!spec.default_value) return false;
  const std::string& declared = *spec.default_value;
  if (spec.type == whirl::ParamType::Boolean) {
    if (documented == "on") documented = "true";
    if (documented == "off") documented = "false";
    return documented == declared;
  }
  if (spec.type == whirl::ParamType::Real || spec.type == whirl::ParamType::Integer ||
      spec.type == whirl::ParamType::RealList) {
    char* end = nullptr;
    double v = std::strtod(documented.c_str(), &end);
    if (end == documented.c_str()) return false;
    std::string unit(end);
    while (!unit.empty() && unit.front() == ' ') unit.erase(0, 1);
    if (!unit.empty()) {
      const std::string si = whirl::Units(whirl::UnitSystem::SI).label(spec.quantity);
      const std::map<char, double> prefix{{'k', 1e3}, {'M', 1e6}, {'G', 1e9}, {'m', 1e-3}, {'u', 1e-6}};
      if (unit.size() == si.size() + 1 && unit.substr(1) == si && prefix.count(unit[0])) v *= prefix.at(unit[0]);
      else if (unit != si) return false;
    }
    const double d = std::strtod(declared.c_str(), nullptr);
    return std::fabs(v - d) <= 1e-12 * std::fabs(d);
  }
  return documented == declared;
}

struct Claim {
  std::string where, section, key, value;
};

/// The defaults the hand-written docs state.
std::vector<Claim> claims() {
  std::vector<Claim> out;
  const std::regex prose(R"(`([a-z_][a-z0-9_]*)`[^`\n]{0,40}?\(default ([^),;]+)\))");
  const std::regex ini_section(R"(^\[([a-z_][a-z0-9_@-]*)\])");
  const std::regex ini_default(R"(^([a-z_][a-z0-9_.]*)\s*=\s*([^#]*?)\s*#.*?\bdefault\b(.*)$)");
  const std::regex first_word(R"(^\s*([^\s,;()]+))");
  std::vector<fs::path> files{fs::path(WHIRL_SOURCE_DIR) / "README.md"};
  for (const auto& e : fs::directory_iterator(fs::path(WHIRL_SOURCE_DIR) / "docs"))
    if (e.path().extension() == ".md") files.push_back(e.path());
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string line, section;
    bool ini = false;
    for (int n = 1; std::getline(in, line); ++n) {
      const std::string where = f.filename().string() + ":" + std::to_string(n);
      if (line.rfind("```", 0) == 0) {
        ini = line == "```ini";
        section.clear();
        continue;
      }
      std::smatch m;
      if (ini) {
        if (std::regex_search(line, m, ini_section)) section = m[1];
        else if (std::regex_search(line, m, ini_default)) {
          const std::string rest = m[3], key = m[1], shown = m[2];
          std::smatch w;
          if (rest.empty()) out.push_back({where, section, key, shown});  // "# default": the value shown
          else if (rest.front() != ':' && std::regex_search(rest, w, first_word)) out.push_back({where, section, key, w[1]});
        }
        continue;
      }
      for (auto it = std::sregex_iterator(line.begin(), line.end(), prose); it != std::sregex_iterator(); ++it)
        out.push_back({where, "", (*it)[1], (*it)[2]});
    }
  }
  return out;
}

TEST(Docs, EveryDocumentedDefaultIsTheDeclaredOne) {
  int checked = 0;
  for (const auto& c : claims()) {
    const auto decls = declarations(c.section, c.key);
    if (decls.empty()) continue;  // a model-file key or a name in prose: no schema to hold it to
    ++checked;
    bool ok = false;
    std::string declared;
    for (const auto& d : decls) {
      ok = ok || sameDefault(d, c.value);
      declared += (declared.empty() ? "" : " or ") + whirl::listedDefault(d);
    }
    EXPECT_TRUE(ok) << c.where << ": the docs say `" << (c.section.empty() ? "" : c.section + ".") << c.key
                    << "` defaults to '" << c.value << "', the code declares " << declared;
  }
  EXPECT_GE(checked, 10) << "the scan of documented defaults found too few to mean anything";
}

}  // namespace
