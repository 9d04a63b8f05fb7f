#include "whirl/io/deck/DeckWriter.hpp"

#include <sstream>

#include "whirl/io/deck/CardLayout.hpp"

namespace whirl::deck {

namespace {

namespace L = layout;

class Writer {
 public:
  std::string str() const { return out_.str(); }

  /// One card: integers then reals, in the order of `f`.
  void card(const L::Fields& f, const std::vector<long>& ints, const std::vector<double>& reals, const std::string& what) {
    CardImage c;
    std::size_t i = 0, r = 0;
    for (const auto& spec : f) {
      if (spec.kind == FieldKind::Integer) {
        if (i < ints.size()) c.put(spec, formatInteger(ints[i++], spec, what + " " + spec.name));
      } else if (r < reals.size()) {
        c.put(spec, formatReal(reals[r++], spec, what + " " + spec.name));
      }
    }
    out_ << c.str() << "\n";
  }
  void list(const std::vector<int>& v, const char* name, const std::string& what) {
    for (std::size_t start = 0; start < v.size(); start += L::kListPerCard) {
      CardImage c;
      for (std::size_t i = start; i < v.size() && i < start + L::kListPerCard; ++i) {
        const FieldSpec f = L::listField(int(i), name, "");
        c.put(f, formatInteger(v[i], f, what + " " + name));
      }
      out_ << c.str() << "\n";
    }
  }
  void text(const std::string& ident, const std::string& title) {
    CardImage c;
    c.putText(1, 16, ident.substr(0, 15));
    c.putText(17, 64, title.substr(0, 64));
    out_ << c.str() << "\n";
  }

 private:
  std::ostringstream out_;
};

}  // namespace

std::string writeDeck(const Deck& d) {
  Writer w;
  w.card(L::card1(), {d.ncase, d.krun}, {}, "Card 1");
  w.text(d.ident, d.title);
  w.card(L::card3(), {d.lseg, d.lmat, d.lmas, d.lbea, d.ltyp, d.lexi, d.lpri}, {}, "Card 3");
  for (const auto& s : d.segments)
    w.card(L::card4(), {s.index}, {s.length, s.stiffness_id, s.stiffness_od, s.mass_id, s.mass_od},
           "Card 4 of segment " + std::to_string(s.index));
  for (const auto& m : d.materials)
    w.card(L::card5(), {m.index, m.first}, {m.density, m.E, m.G}, "Card 5 of material " + std::to_string(m.index));
  for (const auto& m : d.masses)
    w.card(L::card6(), {m.index, m.station}, {m.weight, m.polar, m.transverse, m.offset},
           "Card 6 of lumped mass " + std::to_string(m.index));
  for (const auto& b : d.bearings)
    w.card(L::card7(), {b.index, b.station},
           {b.misalignment[0], b.misalignment[1], b.static_k[0], b.static_k[1], b.static_angular[0], b.static_angular[1]},
           "Card 7 of bearing " + std::to_string(b.index));
  w.list(d.action_stations, "N8", "Card 8");
  w.list(d.action_codes, "K8", "Card 9");
  for (const auto& g : d.groups) {
    w.card(L::card10(), {g.lrun}, {}, "Card 10");
    w.card(L::card11(), {g.points, g.frequency_groups}, {g.lo, g.hi}, "Card 11");
    for (std::size_t p = 0; p < std::size_t(g.points); ++p) {
      if (p < g.nominal.size())
        for (const auto& n : g.nominal[p]) w.card(L::card12(), {n.bearing, n.more}, {n.k, n.k_theta}, "Card 12");
      if (g.lrun == 0)
        for (const auto& f : g.frequencies) w.card(L::card13(), {f.index, f.points}, {f.lo, f.hi}, "Card 13");
    }
  }
  if (!d.has_level2) return w.str();
  const auto& c = d.control;
  w.card(L::card14(), {c.irun, c.itype, c.ibrg, c.ipri, c.idiag, c.igen, c.islo, c.ibeg}, {}, "Card 14");
  for (std::size_t g = 0; g < d.level2.size(); ++g) {
    const auto& l2 = d.level2[g];
    const auto ends = iterationSetEnds(d.groups[g], c);
    std::size_t set = 0;
    for (std::size_t k = 0; k < l2.combinations.size(); ++k) {
      const auto& cc = l2.combinations[k];
      for (const auto& r : cc.revisions) {
        w.card(L::card15(), {r.index, r.station, r.type, r.irev}, {}, "Card 15");
        if (r.irev == 1) w.card(L::card15a(), {}, std::vector<double>(r.c.begin(), r.c.end()), "Card 15A");
      }
      if (cc.has_excitation) {
        const auto& e = cc.excitation;
        w.card(L::card16(), {e.count, e.ifdata}, {}, "Card 16");
        if (e.ifdata == 1) {
          w.list(e.stations, "NFORCE", "Card 16A");
          w.list(e.types, "KFORCE", "Card 16B");
          for (const auto& v : e.values) w.card(L::card16c(), {}, {v[0], v[1], v[2], v[3]}, "Card 16C");
        }
      }
      if (set < ends.size() && ends[set] == int(k)) {
        for (const auto& p : l2.starts[set].pairs) w.card(L::card17(), {}, {p[0], p[1]}, "Card 17");
        ++set;
      }
    }
  }
  return w.str();
}

}  // namespace whirl::deck
