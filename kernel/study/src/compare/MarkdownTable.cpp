#include "whirl/study/compare/MarkdownTable.hpp"
#include "whirl/core/NumberText.hpp"

#include <cmath>
#include <cstdio>

namespace whirl::compare {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string show(const Cell& cell, int precision) {
  if (const auto* d = std::get_if<double>(&cell)) return std::isfinite(*d) ? significant(*d, precision) : "";
  if (const auto* i = std::get_if<long>(&cell)) return std::to_string(*i);
  return escape(std::get<std::string>(cell));
}

}  // namespace

void writeMarkdown(const Table& t, std::ostream& out) {
  out << "|";
  for (const auto& c : t.columns) out << " " << escape(c.unit.empty() ? c.name : c.name + " [" + c.unit + "]") << " |";
  out << "\n|";
  for (std::size_t c = 0; c < t.columns.size(); ++c) out << "---|";
  out << "\n";
  for (const auto& row : t.rows) {
    out << "|";
    for (std::size_t c = 0; c < row.size(); ++c) out << " " << show(row[c], t.columns[c].precision) << " |";
    out << "\n";
  }
}

}  // namespace whirl::compare
