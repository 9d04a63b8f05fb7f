#include "whirl/study/compare/Comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"
#include "whirl/study/compare/CompareTables.hpp"

namespace whirl {

const TableSpecPtr& tables::comparison::spec() {
  static const TableSpecPtr t = [] {
    ColumnSpec axis = keyColumn("{axis}");
    axis.repeated = true;
    ColumnSpec order = valueColumn("{order}", ColumnUnit::fixed("-"), 3);
    order.repeated = true;
    return declareTable("comparison", "Result quantities of every combination against the reference ({reference})",
                        {keyColumn("quantity"), axis, valueColumn("value", ColumnUnit::fixed(""), 10),
                         valueColumn("reference", ColumnUnit::fixed(""), 10), valueColumn("difference", ColumnUnit::fixed(""), 3),
                         valueColumn("relative difference", ColumnUnit::fixed("-"), 3), order, infoColumn("status"),
                         infoColumn("run time", ColumnUnit::fixed("ms"), 4), infoColumn("evaluations")});
  }();
  return t;
}

const TableSpecPtr& tables::combinations::spec() {
  static const TableSpecPtr t = [] {
    ColumnSpec axis = keyColumn("{axis}");
    axis.repeated = true;
    return declareTable("combinations", "Combinations run",
                        {keyColumn("combination"), axis, infoColumn("run time", ColumnUnit::fixed("ms"), 4),
                         infoColumn("evaluations"), infoColumn("warnings"), infoColumn("note")});
  }();
  return t;
}

}  // namespace whirl

namespace whirl::compare {

namespace {

constexpr double kBlank = std::numeric_limits<double>::quiet_NaN();

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\""), b = s.find_last_not_of(" \t\r\"");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

/// Appends a number (built in place: GCC 12 misreads a converted temporary as uninitialised).
void number(std::vector<Cell>& row, double x) { row.emplace_back(std::in_place_index<0>, x); }
void count(std::vector<Cell>& row, long n) { row.emplace_back(std::in_place_index<1>, n); }
void text(std::vector<Cell>& row, std::string s) { row.emplace_back(std::in_place_index<2>, std::move(s)); }

std::string rootLabel(int k) { return "root " + std::to_string(k); }

/// Labels rows without a mode number: "root k" after the reference's roots of their group
/// (nearest first, one-to-one, within half the gap to the neighbouring roots), "extra root k"
/// for rows that match none. Without a reference: by ascending value.
void labelRoots(std::vector<ResultValue>& values, const std::map<std::string, double>* reference) {
  struct Row {
    std::size_t first;  // index of the match value
    double x;
    int label = 0;  // > 0: root k, < 0: extra root k
  };
  std::map<std::pair<std::string, std::string>, std::vector<Row>> groups;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i].mode.empty() && values[i].match_key)
      groups[{values[i].table, values[i].group}].push_back(Row{i, values[i].value});
  for (auto& [key, rows] : groups) {
    std::vector<double> roots;
    if (reference) {
      ResultValue probe = values[rows.front().first];
      for (int k = 1;; ++k) {
        probe.mode = rootLabel(k);
        const auto it = reference->find(probe.id());
        if (it == reference->end()) break;
        roots.push_back(it->second);
      }
    } else {
      for (const auto& r : rows) roots.push_back(r.x);
      std::sort(roots.begin(), roots.end());
    }
    struct Pair {
      double d;
      std::size_t row, root;
    };
    std::vector<Pair> pairs;
    for (std::size_t j = 0; j < roots.size(); ++j) {
      const double scale = std::max(std::fabs(roots[j]), 1e-300);
      double gap = std::numeric_limits<double>::infinity();
      if (j > 0) gap = std::min(gap, std::fabs(roots[j] - roots[j - 1]));
      if (j + 1 < roots.size()) gap = std::min(gap, std::fabs(roots[j + 1] - roots[j]));
      const double cap = std::isfinite(gap) ? 0.5 * gap / scale : 0.5;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const double d = std::fabs(rows[i].x - roots[j]) / scale;
        if (d <= cap || !reference) pairs.push_back({d, i, j});
      }
    }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    std::vector<bool> taken(roots.size(), false);
    for (const auto& p : pairs) {
      if (rows[p.row].label != 0 || taken[p.root]) continue;
      rows[p.row].label = int(p.root) + 1;
      taken[p.root] = true;
    }
    std::vector<std::size_t> extra;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (rows[i].label == 0) extra.push_back(i);
    std::sort(extra.begin(), extra.end(), [&](std::size_t a, std::size_t b) { return rows[a].x < rows[b].x; });
    for (std::size_t k = 0; k < extra.size(); ++k) rows[extra[k]].label = -int(k + 1);
    for (const auto& r : rows) {
      const ResultValue& m = values[r.first];
      const std::string label = r.label > 0 ? rootLabel(r.label) : "extra " + rootLabel(-r.label);
      for (auto& v : values)
        if (v.mode.empty() && v.table == m.table && v.group == m.group && v.row == m.row) v.mode = label;
    }
  }
}

std::map<std::string, double> byId(const std::vector<ResultValue>& values) {
  std::map<std::string, double> out;
  for (const auto& v : values) out.emplace(v.id(), v.value);
  return out;
}

/// Labels the unnumbered rows of every run (the reference combination's by ascending value,
/// every other against the reference) and returns the reference values by quantity id.
std::map<std::string, double> labelAgainstReference(std::vector<RunOutcome>& runs, const Reference& reference) {
  std::map<std::string, double> ref = reference.exact;
  if (reference.combination >= 0) {
    labelRoots(runs[std::size_t(reference.combination)].values, nullptr);
    ref = byId(runs[std::size_t(reference.combination)].values);
  }
  for (std::size_t c = 0; c < runs.size(); ++c)
    if (int(c) != reference.combination) labelRoots(runs[c].values, &ref);
  return ref;
}

/// The quantity ids in order of first appearance (the reference combination's first, if
/// any); `table_of` receives the table of each.
std::vector<std::string> quantityIds(const std::vector<RunOutcome>& runs, int reference,
                                     std::map<std::string, std::string>& table_of) {
  std::vector<std::size_t> order;
  if (reference >= 0) order.push_back(std::size_t(reference));
  for (std::size_t c = 0; c < runs.size(); ++c)
    if (int(c) != reference) order.push_back(c);
  std::vector<std::string> ids;
  for (std::size_t c : order)
    for (const auto& v : runs[c].values)
      if (table_of.emplace(v.id(), v.table).second) ids.push_back(v.id());
  return ids;
}

/// What every row of the comparison table reads.
struct RowInputs {
  const std::vector<Axis>& axes;
  const std::vector<Combination>& combos;
  const std::vector<RunOutcome>& runs;
  const Reference& reference;
  std::map<std::string, double> ref;                    ///< reference values by id
  std::map<std::string, std::string> table_of;          ///< table of every quantity id
  std::vector<std::map<std::string, double>> values;    ///< per combination: values by id
  std::map<std::vector<int>, std::size_t> index_of;     ///< combination of every value index

  /// The value of quantity `id` in combination c, if it produced one.
  std::optional<double> valueOf(std::size_t c, const std::string& id) const {
    const auto it = values[c].find(id);
    if (it == values[c].end()) return std::nullopt;
    return it->second;
  }
};

/// Appends the combination's value of every axis ("-" where the axis does not apply).
void axisValues(std::vector<Cell>& row, const Combination& combo, std::size_t axes) {
  for (std::size_t a = 0; a < axes; ++a) {
    const std::string* x = combo.value(a);
    text(row, x ? *x : std::string("-"));
  }
}

/// The observed convergence order of quantity `id` (difference `diff` from the reference
/// value `refv`) in combination c along numeric axis a, from the combination one value
/// coarser on that axis; blank without one or at machine level.
double observedOrder(const RowInputs& in, std::size_t c, std::size_t a, const std::string& id, double refv,
                     double diff) {
  std::vector<int> prev = in.combos[c].value_index;
  if (prev[a] <= 0) return kBlank;
  --prev[a];
  const auto it = in.index_of.find(prev);
  if (it == in.index_of.end()) return kBlank;
  const auto pv = in.valueOf(it->second, id);
  const double e1 = pv ? std::fabs(*pv - refv) : 0.0, e2 = std::fabs(diff);
  const double tiny = 1e-14 * std::fabs(refv);  // machine level: no order to observe
  const double x1 = std::stod(in.axes[a].values[std::size_t(prev[a])]);
  const double x2 = std::stod(in.axes[a].values[std::size_t(prev[a] + 1)]);
  return pv && e1 > tiny && e2 > tiny ? std::log(e1 / e2) / std::fabs(std::log(x2 / x1)) : kBlank;
}

/// The comparison row of quantity `id` in combination c (its value v, the reference value
/// refv; not both absent): axis values, value, reference, difference, relative difference,
/// observed orders, status, run time and evaluations.
std::vector<Cell> comparisonRow(const RowInputs& in, std::size_t c, const std::string& id,
                                const std::optional<double>& v, const std::optional<double>& refv) {
  const RunOutcome& run = in.runs[c];
  std::vector<Cell> row;
  text(row, id);
  axisValues(row, in.combos[c], in.axes.size());
  const double value = v ? *v : kBlank, reference = refv ? *refv : kBlank;
  const double diff = value - reference;
  number(row, value);
  number(row, reference);
  number(row, diff);
  number(row, reference != 0.0 ? diff / std::fabs(reference) : kBlank);
  for (std::size_t a = 0; a < in.axes.size(); ++a)
    if (in.axes[a].numeric) number(row, refv && v ? observedOrder(in, c, a, id, reference, diff) : kBlank);
  std::string status = int(c) == in.reference.combination ? "reference" : "ok";
  if (!run.failure.empty()) status = "failed";
  else if (!v) status = "missing";
  else if (!refv) status = in.reference.combination >= 0 ? "extra" : "no exact value";
  text(row, status);
  number(row, run.failure.empty() ? run.seconds * 1e3 : kBlank);
  const auto e = run.evaluations.find(in.table_of.at(id));
  if (e != run.evaluations.end()) count(row, e->second);
  else number(row, kBlank);
  return row;
}

/// One row per combination: number, axis values, run time, evaluations, warnings and a note
/// (the failure, else the first warning; "reference" first for the reference).
Table combinationsTable(const std::vector<std::string>& keys, const std::vector<Combination>& combos,
                        const std::vector<RunOutcome>& runs, int reference) {
  Table k = makeTable(tables::combinations::spec(), Units(), {}, {{tables::combinations::Axis, keys}});
  for (std::size_t c = 0; c < combos.size(); ++c) {
    std::vector<Cell> row;
    count(row, long(c + 1));
    axisValues(row, combos[c], keys.size());
    long evals = 0;
    for (const auto& [name, n] : runs[c].evaluations) evals += n;
    number(row, runs[c].failure.empty() ? runs[c].seconds * 1e3 : kBlank);
    count(row, evals);
    count(row, long(runs[c].warnings.size()));
    std::string note = runs[c].failure.empty() ? "" : "failed: " + runs[c].failure;
    if (note.empty() && !runs[c].warnings.empty()) note = runs[c].warnings.front();
    if (int(c) == reference) note = "reference" + (note.empty() ? "" : "; " + note);
    text(row, note);
    k.rows.push_back(std::move(row));
  }
  return k;
}

}  // namespace

std::map<std::string, double> readExactValues(const std::string& path) {
  std::istringstream in(readInputFile(path, "the exact-values file (--exact)"));
  std::map<std::string, double> out;
  std::string line;
  std::size_t id_col = 0, value_col = 1;  // a two-column file, or compare.csv by its header
  bool header = false;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = path + ":" + std::to_string(n);
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> fields;
    for (std::size_t a = 0, b; a <= t.size(); a = b + 1) {
      b = std::min(t.find(',', a), t.size());
      fields.push_back(trim(t.substr(a, b - a)));
    }
    if (!header && out.empty() && fields.front() == "quantity") {
      header = true;
      for (std::size_t i = 0; i < fields.size(); ++i)
        if (fields[i] == "value") value_col = i;
      continue;
    }
    if (fields.size() <= std::max(id_col, value_col))
      throw InputError(where + ": expected 'quantity id,value' (the id as in the quantity column of compare.csv)");
    const std::string id = fields[id_col], text = fields[value_col];
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v)) {
      if (header && text.empty()) continue;  // a quantity the run of that file did not produce
      throw InputError(where + ": value '" + text + "' of '" + id + "' is not a finite number");
    }
    if (!out.emplace(id, v).second) throw InputError(where + ": '" + id + "' is given twice");
  }
  if (out.empty()) throw InputError("--exact " + path + ": no values in the file");
  return out;
}

int namedReference(const std::vector<Combination>& combos, const std::vector<std::string>& pairs) {
  for (std::size_t c = 0; c < combos.size(); ++c) {
    const auto o = combos[c].overrides();
    if (std::all_of(pairs.begin(), pairs.end(),
                    [&](const std::string& p) { return std::find(o.begin(), o.end(), p) != o.end(); }))
      return int(c);
  }
  std::string valid;
  for (const auto& c : combos) valid += "\n  " + c.label();
  std::string asked;
  for (const auto& p : pairs) asked += (asked.empty() ? "" : " ") + p;
  throw InputError("--reference " + asked + ": no combination has these settings; the combinations are:" + valid);
}

ComparisonTables compareRuns(const std::vector<Axis>& axes, const std::vector<Combination>& combos,
                             std::vector<RunOutcome>& runs, const Reference& reference) {
  std::map<std::string, double> ref = labelAgainstReference(runs, reference);
  RowInputs in{axes, combos, runs, reference, std::move(ref), {}, {}, {}};
  const std::vector<std::string> ids = quantityIds(runs, reference.combination, in.table_of);
  for (const auto& r : runs) in.values.push_back(byId(r.values));

  ComparisonTables out;
  for (const auto& [id, v] : reference.exact)
    if (!in.table_of.count(id)) out.unused_exact.push_back(id);

  for (std::size_t c = 0; c < combos.size(); ++c) in.index_of[combos[c].value_index] = c;

  std::vector<std::string> keys, orders;
  for (const auto& a : axes) {
    keys.push_back(a.key);
    if (a.numeric) orders.push_back("order in " + a.key);
  }
  Table& t = out.comparison;
  t = makeTable(tables::comparison::spec(), Units(), {{"reference", reference.description}},
                {{tables::comparison::Axis, keys}, {tables::comparison::Order, orders}});
  for (const auto& id : ids) {
    const auto r = in.ref.find(id);
    const std::optional<double> refv = r != in.ref.end() ? std::optional<double>(r->second) : std::nullopt;
    for (std::size_t c = 0; c < combos.size(); ++c) {
      const auto v = in.valueOf(c, id);
      if (v || refv) t.rows.push_back(comparisonRow(in, c, id, v, refv));
    }
  }
  out.combinations = combinationsTable(keys, combos, runs, reference.combination);
  return out;
}

}  // namespace whirl::compare
