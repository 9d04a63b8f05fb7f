// Analysis contract (whirl/analysis/Analysis.hpp) over every registered analysis key.
//
// The registration (every key): AnalysisInfo names its key and the system it runs on
// ("rotor" | "isolated_mass"), describes itself, describes every study key of its schema,
// and declares at least one table, each with a name, a title and named columns; table names
// are unique within the analysis and across the analyses of its system (two analyses of one
// study write their tables into one folder), unless they share the declaration.
//
// A run (every [[analysis]] case of the case files; a key without one runs with its defaults
// on a bundled model of its system): the analysis runs through whirl::Study as `whirl run`
// runs it (analysis.run = the key, or key@instance), and
// - Study::run prints nothing (standard output and error, C++ and C streams);
// - every table is an instance of one of the analysis' declared TableSpecs (Table::spec points
//   to one of AnalysisInfo::tables and names the table), tables of an instance are named
//   TABLE@instance; every declared column that is neither repeated nor optional is there once,
//   every column refers to a declared one, every row has one cell per column, a column with a
//   physical quantity holds numbers, numbers are finite — NaN only in the columns the case
//   lists in `nan` ("table:column", "table:*") as documented gaps;
// - the text report refers only to tables of the run;
// - a second run gives the same tables (run may be called more than once).
// Case keys: key, model (path relative to the cases file), study (an INI file; default none),
// set (study overrides "section.key=value"), units (output units), instance, nan.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <unistd.h>

#include "ContractSupport.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/study/Study.hpp"

using namespace whirl;
using whirl::contract::Case;
namespace fs = std::filesystem;

namespace {

/// A folder of this process for the empty study file and the output folders, removed at exit.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("whirl_analysis_contract_" + std::to_string(::getpid()));
  Scratch() {
    fs::create_directories(dir);
    std::ofstream(dir / "empty.ini") << "# no study settings: the analysis' defaults\n";
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};
fs::path scratch() {
  static const Scratch s;
  return s.dir;
}

/// The bundled model an analysis without a case runs on.
std::string defaultModel(const std::string& system) {
  const std::string root = std::string(WHIRL_SOURCE_DIR) + "/models/";
  return system == "isolated_mass" ? root + "irvine_appendix_a/model.toml" : root + "jeffcott/model.toml";
}

class AnalysisInfoContract : public ::testing::TestWithParam<std::string> {};
class AnalysisRunContract : public ::testing::TestWithParam<Case> {};

bool nanAllowed(const Case& c, const std::string& table, const std::string& column) {
  for (const auto& g : c.texts("nan"))
    if (g == table + ":" + column || g == table + ":*") return true;
  return false;
}

std::string cellText(const Cell& cell) { return text(cell); }

}  // namespace

TEST_P(AnalysisInfoContract, RegistrationIsComplete) {
  const std::string& key = GetParam();
  const AnalysisInfo& a = contract::registry().info<Analysis>(key);
  EXPECT_EQ(a.key, key);
  EXPECT_EQ(a.kind, "analysis");
  EXPECT_TRUE(a.system == "rotor" || a.system == "isolated_mass") << key << ": system '" << a.system << "'";
  EXPECT_FALSE(a.description.empty()) << key << " has no description";
  for (const ParamSpec& s : a.schema.specs()) {
    EXPECT_FALSE(s.name.empty()) << key << ": a study key without a name";
    EXPECT_FALSE(s.description.empty()) << key << "." << s.name << " has no description";
  }
  EXPECT_FALSE(a.tables.empty()) << key << " declares no table";
  std::set<std::string> names;
  for (const TableSpecPtr& t : a.tables) {
    ASSERT_TRUE(t) << key << ": a null table declaration";
    EXPECT_FALSE(t->name.empty()) << key << ": a table without a name";
    EXPECT_FALSE(t->title.empty()) << key << ": table " << t->name << " has no title";
    EXPECT_FALSE(t->columns.empty()) << key << ": table " << t->name << " has no columns";
    for (const ColumnSpec& col : t->columns) EXPECT_FALSE(col.name.empty()) << key << ": table " << t->name;
    EXPECT_TRUE(names.insert(t->name).second) << key << " declares table " << t->name << " twice";
    EXPECT_EQ(t->name.find('@'), std::string::npos) << key << ": '@' is the instance separator";
  }
  // across the analyses of one system: one name, one declaration
  for (const auto& other : contract::registry().keys<Analysis>()) {
    if (other == key || contract::registry().info<Analysis>(other).system != a.system) continue;
    for (const TableSpecPtr& mine : a.tables)
      for (const TableSpecPtr& theirs : contract::registry().info<Analysis>(other).tables)
        if (mine && theirs && mine->name == theirs->name) {
          EXPECT_EQ(mine.get(), theirs.get()) << key << " and " << other << " both declare a table " << mine->name;
        }
  }
}

INSTANTIATE_TEST_SUITE_P(Analyses, AnalysisInfoContract, ::testing::ValuesIn(contract::registry().keys<Analysis>()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST_P(AnalysisRunContract, TablesAreInstancesOfTheDeclaredSpecs) {
  const Case& c = GetParam();
  ASSERT_TRUE(c.registered) << c.file << ": analysis case for '" << c.key << "', which is not registered";
  const AnalysisInfo& info = contract::registry().info<Analysis>(c.key);
  const std::string instance = c.text("instance", "");
  const std::string entry = instance.empty() ? c.key : c.key + "@" + instance;

  StudyOptions o;
  o.model_path = c.file.empty() ? defaultModel(info.system) : c.path("model");
  o.study_path = c.path("study").empty() ? (scratch() / "empty.ini").string() : c.path("study");
  o.overrides = c.texts("set");
  o.overrides.push_back("analysis.run=" + entry);
  o.output_dir = (scratch() / c.label).string();
  o.output_units = c.text("units", "");

  std::unique_ptr<Study> study;
  try {
    study = std::make_unique<Study>(contract::registry(), o);
  } catch (const InputError& e) {
    FAIL() << c.key << (c.file.empty() ? " cannot run with its defaults on " + o.model_path +
                                             ": give it an [[analysis]] case (tests/contract/contract_cases.toml or "
                                             "a file in WHIRL_CONTRACT_CASES)\n"
                                       : " case of " + c.file + ": ")
           << e.what();
  }
  std::vector<Results> parts;
  Results all;
  const std::string printed =
      contract::captureOutput([&] { all = study->run(silentProgress(), [&](const Results& p) { parts.push_back(p); }); });
  EXPECT_EQ(printed, "") << c.key << ": Study::run printed";
  ASSERT_EQ(parts.size(), 1u);
  const Results& r = parts[0];
  EXPECT_FALSE(r.tables.empty()) << c.key << " made no table";
  std::string made;  // recorded in the test's XML report: what the case covered
  for (const Table& t : r.tables) made += (made.empty() ? "" : ", ") + t.name + " (" + std::to_string(t.rows.size()) + " rows)";
  RecordProperty("tables", made);

  for (const Table& t : r.tables) {
    SCOPED_TRACE("table " + t.name);
    ASSERT_TRUE(t.spec) << "a table without its declaration";
    bool declared = false;
    for (const TableSpecPtr& s : info.tables) declared = declared || s.get() == t.spec.get();
    EXPECT_TRUE(declared) << "made from a TableSpec that " << c.key << " does not declare (" << t.spec->name << ")";
    EXPECT_TRUE(t.spec->names(t.name)) << "not a name of its declaration " << t.spec->name;
    EXPECT_FALSE(t.title.empty());
    const auto& specs = t.spec->columns;
    std::vector<int> seen(specs.size(), 0);
    for (const Column& col : t.columns) {
      ASSERT_TRUE(col.spec >= 0 && col.spec < int(specs.size())) << "column " << col.name << " refers to no declared column";
      ++seen[std::size_t(col.spec)];
    }
    for (std::size_t k = 0; k < specs.size(); ++k) {
      if (!specs[k].repeated && !specs[k].optional) {
        EXPECT_EQ(seen[k], 1) << "declared column " << specs[k].name << " appears " << seen[k] << " times";
      } else if (!specs[k].repeated) {
        EXPECT_LE(seen[k], 1) << "optional column " << specs[k].name << " appears " << seen[k] << " times";
      }
    }
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const auto& row = t.rows[i];
      ASSERT_EQ(row.size(), t.columns.size()) << "row " << i + 1 << " has " << row.size() << " cells for "
                                              << t.columns.size() << " columns";
      for (std::size_t k = 0; k < row.size(); ++k) {
        const Column& col = t.columns[k];
        const ColumnSpec& spec = specs[std::size_t(col.spec)];
        if (spec.unit.quantity) {
          EXPECT_FALSE(std::holds_alternative<std::string>(row[k]))
              << "row " << i + 1 << ", column " << col.name << " [" << col.unit << "] holds text '" << cellText(row[k]) << "'";
        }
        if (const double* v = std::get_if<double>(&row[k])) {
          const bool ok = std::isfinite(*v) || (std::isnan(*v) && nanAllowed(c, t.spec->name, spec.name));
          EXPECT_TRUE(ok) << "row " << i + 1 << ", column " << col.name << " = " << *v
                          << (std::isnan(*v) ? " (NaN: not a documented gap of the case)" : "");
        }
      }
    }
  }
  for (const ReportEntry& e : r.report) EXPECT_LT(e.table, int(r.tables.size())) << "report line refers to no table";

  // the whole run: the header's tables, then the analysis' own, named for the instance
  const std::size_t header = study->header().tables.size();
  ASSERT_EQ(all.tables.size(), header + r.tables.size());
  for (std::size_t k = 0; k < r.tables.size(); ++k)
    EXPECT_EQ(all.tables[header + k].name, instance.empty() ? r.tables[k].name : r.tables[k].name + "@" + instance);

  // run again: the same tables
  Results again;
  contract::captureOutput([&] { again = study->run(); });
  ASSERT_EQ(again.tables.size(), all.tables.size());
  for (std::size_t k = header; k < all.tables.size(); ++k) {
    const Table &a = all.tables[k], &b = again.tables[k];
    EXPECT_EQ(a.name, b.name);
    ASSERT_EQ(a.rows.size(), b.rows.size()) << a.name << ": the second run made another number of rows";
    for (std::size_t i = 0; i < a.rows.size(); ++i)
      for (std::size_t j = 0; j < a.rows[i].size() && j < b.rows[i].size(); ++j) {
        if (a.columns[j].name == "run time") continue;  // wall clock
        const double x = number(a.rows[i][j]), y = number(b.rows[i][j]);
        EXPECT_TRUE(text(a.rows[i][j]) == text(b.rows[i][j]) || (std::isnan(x) && std::isnan(y)))
            << a.name << " row " << i + 1 << " column " << a.columns[j].name << ": " << text(a.rows[i][j]) << " then "
            << text(b.rows[i][j]);
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Analyses, AnalysisRunContract, ::testing::ValuesIn(contract::casesFor<Analysis>("analysis")),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.label; });
