#include "whirl/io/deck/Deck.hpp"

namespace whirl::deck {

int combinationCount(const SpeedGroup& g) {
  if (g.lrun == 1) return g.points;
  int n = 0;
  for (const auto& f : g.frequencies) n += f.points;
  return g.points * n;
}

std::vector<int> iterationSetEnds(const SpeedGroup& g, const ControlCard& c) {
  std::vector<int> ends;
  if (c.igen == 0 || c.ibeg != -1) return ends;
  if (c.irun == 2) ends.push_back(combinationCount(g) - 1);
  if (c.irun == 4 || c.irun == 5) {
    int n = 0;
    for (const auto& f : g.frequencies) ends.push_back((n += f.points) - 1);
  }
  return ends;
}

int iterationSets(const SpeedGroup& g, const ControlCard& c) { return int(iterationSetEnds(g, c).size()); }

int dofCount(int code) {
  switch (code) {
    case 2: return 1;
    case 3: case 4: return 2;
    case 5: case 6: return 3;
    case 7: return 4;
    case 8: return 5;
    default: return 0;
  }
}

}  // namespace whirl::deck
