#include "whirl/io/ResultWriter.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "whirl/core/Files.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl {

namespace {

/// A cell in the text report; NaN, a missing value (a blank CSV field, null in JSON), is blank.
std::string show(const Cell& cell, int precision) {
  if (const auto* d = std::get_if<double>(&cell)) return std::isnan(*d) ? std::string() : significant(*d, precision);
  if (const auto* i = std::get_if<long>(&cell)) return std::to_string(*i);
  return std::get<std::string>(cell);
}

void appendExactCell(std::string& out, const Cell& cell) {
  if (const auto* d = std::get_if<double>(&cell)) {
    if (std::isfinite(*d)) appendShortest(out, *d);
  } else if (const auto* i = std::get_if<long>(&cell)) {
    out += std::to_string(*i);
  } else {
    out += std::get<std::string>(cell);
  }
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

void appendJsonCell(std::string& out, const Cell& cell) {
  if (const auto* d = std::get_if<double>(&cell)) {
    if (std::isfinite(*d)) appendShortest(out, *d);
    else out += "null";
  } else if (const auto* i = std::get_if<long>(&cell)) {
    out += std::to_string(*i);
  } else {
    out += jsonString(std::get<std::string>(cell));
  }
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void appendMap(std::string& os, const std::map<std::string, std::string>& m, const std::string& indent) {
  os += "{";
  bool first = true;
  for (const auto& [k, v] : m) {
    os += (first ? "\n" : ",\n") + indent + "  " + jsonString(k) + ": " + jsonString(v);
    first = false;
  }
  os += m.empty() ? "}" : "\n" + indent + "}";
}

}  // namespace

std::string columnHeader(const Column& c) { return c.unit.empty() ? c.name : c.name + " [" + c.unit + "]"; }

void printTable(const Table& t, std::ostream& out) {
  out << t.title << "\n";
  std::vector<std::size_t> width(t.columns.size());
  std::vector<std::vector<std::string>> text;
  for (std::size_t c = 0; c < t.columns.size(); ++c) width[c] = columnHeader(t.columns[c]).size();
  for (const auto& row : t.rows) {
    std::vector<std::string> r;
    for (std::size_t c = 0; c < row.size(); ++c) {
      r.push_back(show(row[c], t.columns[c].precision));
      width[c] = std::max(width[c], r.back().size());
    }
    text.push_back(std::move(r));
  }
  std::string line;
  auto cell = [&](const std::string& s, std::size_t w) {
    line += "  ";
    if (s.size() < w) line.append(w - s.size(), ' ');
    line += s;
  };
  for (std::size_t c = 0; c < t.columns.size(); ++c) cell(columnHeader(t.columns[c]), width[c]);
  out << line << "\n";
  for (const auto& r : text) {
    line.clear();
    for (std::size_t c = 0; c < r.size(); ++c) cell(r[c], width[c]);
    out << line << "\n";
  }
  if (t.rows.empty()) out << "  (none)\n";
}

void printReport(const Results& r, std::ostream& out) {
  for (const auto& e : r.report) {
    if (e.table >= 0) printTable(r.tables[std::size_t(e.table)], out);
    else out << e.text << "\n";
  }
}

void writeCsv(const Table& t, const std::string& path) {
  std::string os;
  for (std::size_t c = 0; c < t.columns.size(); ++c) os += (c ? "," : "") + csvField(columnHeader(t.columns[c]));
  os += "\n";
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) os += ',';
      if (std::holds_alternative<std::string>(row[c])) os += csvField(std::get<std::string>(row[c]));
      else appendExactCell(os, row[c]);
    }
    os += "\n";
  }
  writeFileAtomically(path, os);
}

void writeJson(const Results& r, const std::string& path) {
  std::string os = "{\n  \"info\": ";
  appendMap(os, r.info, "  ");
  os += ",\n  \"settings\": ";
  appendMap(os, r.settings, "  ");
  os += ",\n  \"plugins\": ";
  appendMap(os, r.plugins, "  ");
  os += ",\n  \"warnings\": [";
  for (std::size_t i = 0; i < r.warnings.size(); ++i) os += (i ? ", " : "") + jsonString(r.warnings[i]);
  os += "],\n  \"tables\": {";
  bool first = true;
  for (const auto& tab : r.tables) {
    if (tab.output() == TableOutput::CsvOnly) continue;
    os += (first ? "\n" : ",\n") + std::string("    ") + jsonString(tab.name) + ": {\n      \"title\": " +
          jsonString(tab.title) + ",\n      \"columns\": [";
    first = false;
    for (std::size_t c = 0; c < tab.columns.size(); ++c)
      os += (c ? ", " : "") + std::string("{\"name\": ") + jsonString(tab.columns[c].name) +
            ", \"unit\": " + jsonString(tab.columns[c].unit) + "}";
    os += "],\n      \"rows\": [";
    for (std::size_t i = 0; i < tab.rows.size(); ++i) {
      os += i ? ",\n        [" : "\n        [";
      for (std::size_t c = 0; c < tab.rows[i].size(); ++c) {
        if (c) os += ", ";
        appendJsonCell(os, tab.rows[i][c]);
      }
      os += "]";
    }
    os += tab.rows.empty() ? "]\n    }" : "\n      ]\n    }";
  }
  os += first ? "}\n}\n" : "\n  }\n}\n";
  writeFileAtomically(path, os);
}

std::vector<std::string> writeResults(const Results& r, const std::string& dir) {
  namespace fs = std::filesystem;
  createFolder(dir);
  std::vector<std::string> files, csv_only;
  for (const auto& t : r.tables) {
    writeCsv(t, (fs::path(dir) / (t.name + ".csv")).string());
    (t.output() == TableOutput::CsvOnly ? csv_only : files).push_back(t.name + ".csv");
  }
  writeJson(r, (fs::path(dir) / "results.json").string());
  files.insert(files.end(), csv_only.begin(), csv_only.end());
  files.push_back("results.json");
  return files;
}

}  // namespace whirl
