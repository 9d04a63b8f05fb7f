#include "whirl/report/ResultsReader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "whirl/core/CsvReader.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/isolator/IsolatedMassSystem.hpp"
#include "whirl/study/compare/CompareTables.hpp"

namespace whirl::report {

namespace {

using json = nlohmann::ordered_json;  // keeps the run's table order

std::map<std::string, std::string> stringMap(const json& j) {
  std::map<std::string, std::string> out;
  if (j.is_object())
    for (const auto& [k, v] : j.items()) out[k] = v.is_string() ? v.get<std::string>() : v.dump();
  return out;
}

Cell cell(const json& v) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (v.is_number_integer()) return v.get<long>();
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

}  // namespace

namespace {

/// The declaration a table read back belongs to: the first declared table of the run's kind (or
/// of a comparison) whose name matches, with the table's columns mapped onto it in order
/// (repeated and optional columns included). Null when no declaration fits.
TableSpecPtr declarationOf(const Table& t, const std::vector<TableSpecPtr>& specs, std::vector<int>& mapping) {
  const std::string base = t.name.substr(0, t.name.find('@'));
  const auto matches = [](const ColumnSpec& k, const Column& c) {
    return k.name == c.name || (!k.repeated && k.name.find('{') != std::string::npos);
  };
  for (const auto& spec : specs) {
    if (!spec->names(base)) continue;
    const auto& cols = spec->columns;
    mapping.assign(t.columns.size(), -1);
    std::size_t s = 0;
    bool ok = true;
    for (std::size_t c = 0; c < t.columns.size() && ok; ++c) {
      while (true) {
        if (s >= cols.size()) {
          ok = false;
          break;
        }
        if (cols[s].repeated) {  // zero or more instances: it ends where the next declared column matches
          if (s + 1 < cols.size() && matches(cols[s + 1], t.columns[c])) {
            ++s;
            continue;
          }
          mapping[c] = int(s);
          break;
        }
        if (matches(cols[s], t.columns[c])) {
          mapping[c] = int(s++);
          break;
        }
        if (!cols[s].optional) {
          ok = false;
          break;
        }
        ++s;
      }
    }
    if (ok) return spec;
  }
  return nullptr;
}

}  // namespace

Results readResults(const std::string& dir, const Registry& registry) {
  std::string path = (std::filesystem::path(dir) / "results.json").string();
  const std::string compare = (std::filesystem::path(dir) / "compare.json").string();
  if (!std::filesystem::exists(path) && std::filesystem::exists(compare)) path = compare;  // whirl compare -o DIR
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read (is '" + dir + "' a folder written by whirl run -o?)");
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  Results r;
  r.info = stringMap(j.value("info", json::object()));
  r.settings = stringMap(j.value("settings", json::object()));
  r.plugins = stringMap(j.value("plugins", json::object()));
  for (const auto& w : j.value("warnings", json::array())) r.warnings.push_back(w.is_string() ? w.get<std::string>() : w.dump());
  const json tables = j.value("tables", json::object());
  for (const auto& [name, t] : tables.items()) {
    Table tab;
    tab.name = name;
    tab.title = t.value("title", "");
    for (const auto& c : t.value("columns", json::array()))
      tab.columns.push_back({c.value("name", ""), c.value("unit", ""), 6});
    for (const auto& row : t.value("rows", json::array())) {
      if (!row.is_array() || row.size() != tab.columns.size())
        throw InputError(path + ": table '" + name + "' has a row of " + std::to_string(row.size()) + " cells for " +
                         std::to_string(tab.columns.size()) + " columns");
      std::vector<Cell> cells;
      for (const auto& v : row) cells.push_back(cell(v));
      tab.rows.push_back(std::move(cells));
    }
    r.tables.push_back(std::move(tab));
  }
  std::vector<std::string> extra;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".csv" && !r.find(e.path().stem().string())) extra.push_back(e.path().string());
  std::sort(extra.begin(), extra.end());
  for (const auto& p : extra) r.tables.push_back(readCsvTable(p));
  // the declarations: of the analyses of the run's model kind, and of a comparison
  const auto kind = r.info.find("model_kind");
  const std::string system = kind == r.info.end() ? "rotor" : kind->second;
  std::vector<TableSpecPtr> specs = {tables::comparison::spec(), tables::combinations::spec()};
  if (system != "rotor") specs.push_back(tables::isolators::spec());
  for (const auto& key : registry.keys<Analysis>()) {
    const AnalysisInfo& a = registry.info<Analysis>(key);
    if (a.system == system) specs.insert(specs.end(), a.tables.begin(), a.tables.end());
  }
  for (auto& t : r.tables) {
    std::vector<int> mapping;
    t.spec = declarationOf(t, specs, mapping);
    if (!t.spec) continue;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      t.columns[c].spec = mapping[c];
      t.columns[c].precision = t.spec->columns[std::size_t(mapping[c])].precision;
    }
  }
  return r;
}

Table readCsvTable(const std::string& path) {
  CsvFormat format;
  format.metadata = false;
  format.quotes = true;  // text cells as ResultWriter quotes them
  CsvReader csv = CsvReader::open(path, "result table", format);
  Table t;
  t.name = std::filesystem::path(path).stem().string();
  t.title = t.name + " (" + std::filesystem::path(path).filename().string() + ")";
  CsvRecord record;
  if (!csv.next(record)) throw InputError(path + ": empty CSV file");
  for (const auto& h : record.cells) {
    const auto open = h.rfind(" [");
    if (open != std::string::npos && h.back() == ']') t.columns.push_back({h.substr(0, open), h.substr(open + 2, h.size() - open - 3), 6});
    else t.columns.push_back({h, "", 6});
  }
  while (csv.next(record)) {
    const auto& f = record.cells;
    if (f.size() != t.columns.size())
      throw InputError(csv.where(record) + ": " + std::to_string(f.size()) + " fields for " +
                       std::to_string(t.columns.size()) + " columns");
    std::vector<Cell> row;
    for (std::size_t c = 0; c < f.size(); ++c) {
      const double v = number(Cell(f[c]));
      if (!t.columns[c].unit.empty() && (std::isfinite(v) || f[c].empty()))
        row.emplace_back(f[c].empty() ? std::numeric_limits<double>::quiet_NaN() : v);
      else row.emplace_back(f[c]);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace whirl::report
