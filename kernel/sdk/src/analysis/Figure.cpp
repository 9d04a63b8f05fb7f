#include "whirl/analysis/Figure.hpp"

#include "whirl/core/NumberText.hpp"

namespace whirl {

std::string gnuplotText(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '^' || c == '_' || c == '@' || c == '&' || c == '{' || c == '}' || c == '~') out += '\\';
    out += c == '\'' ? std::string("''") : std::string(1, c);
  }
  return out + "'";
}

void addVerticalMarkers(Figure& f, const std::vector<double>& x, const std::vector<std::string>& labels,
                        const std::string& color) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string at = exact(x[i]);
    f.commands.push_back("set arrow from " + at + ", graph 0 to " + at + ", graph 1 nohead dt 3 lw 1.2 lc rgb '" +
                         color + "' back");
    if (i < labels.size())
      f.commands.push_back("set label " + gnuplotText(labels[i]) + " at " + at + ", graph 1.02 center tc rgb '" + color +
                           "' font ',10'");
  }
}

}  // namespace whirl
