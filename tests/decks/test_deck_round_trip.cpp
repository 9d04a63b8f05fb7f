// deck -> Whirl model + study -> deck: every card field must come back (to the precision of the
// deck's 10-column fields; the values pass through SI and back, hence 1e-12 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "DeckTestSupport.hpp"
#include "TestSupport.hpp"
#include "whirl/io/deck/DeckReader.hpp"
#include "whirl/io/deck/DeckToWhirl.hpp"
#include "whirl/io/deck/DeckWriter.hpp"
#include "whirl/io/deck/WhirlInput.hpp"
#include "whirl/io/deck/WhirlToDeck.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;
using namespace whirl::deck;
using namespace whirl::decktest;
namespace fs = std::filesystem;

namespace {

void same(double a, double b, const std::string& what) {
  EXPECT_LE(std::fabs(a - b), 1e-12 * std::max(std::fabs(a), std::fabs(b))) << what << ": " << a << " vs " << b;
}
template <std::size_t N>
void same(const std::array<double, N>& a, const std::array<double, N>& b, const std::string& what) {
  for (std::size_t i = 0; i < N; ++i) same(a[i], b[i], what + "[" + std::to_string(i) + "]");
}

/// Every field of two decks.
void expectSameDeck(const Deck& a, const Deck& b) {
  EXPECT_EQ(a.ncase, b.ncase);
  EXPECT_EQ(a.krun, b.krun);
  EXPECT_EQ(a.ident, b.ident);
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(std::vector<int>({a.lseg, a.lmat, a.lmas, a.lbea, a.ltyp, a.lexi, a.lpri}),
            std::vector<int>({b.lseg, b.lmat, b.lmas, b.lbea, b.ltyp, b.lexi, b.lpri}));
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    const auto &x = a.segments[i], &y = b.segments[i];
    EXPECT_EQ(x.index, y.index);
    same(std::array<double, 5>{x.length, x.stiffness_id, x.stiffness_od, x.mass_id, x.mass_od},
         std::array<double, 5>{y.length, y.stiffness_id, y.stiffness_od, y.mass_id, y.mass_od}, "segment " + std::to_string(i + 1));
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    EXPECT_EQ(a.materials[i].first, b.materials[i].first);
    same(std::array<double, 3>{a.materials[i].density, a.materials[i].E, a.materials[i].G},
         std::array<double, 3>{b.materials[i].density, b.materials[i].E, b.materials[i].G}, "material");
  }
  ASSERT_EQ(a.masses.size(), b.masses.size());
  for (std::size_t i = 0; i < a.masses.size(); ++i) {
    const auto &x = a.masses[i], &y = b.masses[i];
    EXPECT_EQ(x.station, y.station);
    same(std::array<double, 4>{x.weight, x.polar, x.transverse, x.offset},
         std::array<double, 4>{y.weight, y.polar, y.transverse, y.offset}, "mass " + std::to_string(i + 1));
  }
  ASSERT_EQ(a.bearings.size(), b.bearings.size());
  for (std::size_t i = 0; i < a.bearings.size(); ++i) {
    EXPECT_EQ(a.bearings[i].station, b.bearings[i].station);
    same(a.bearings[i].misalignment, b.bearings[i].misalignment, "misalignment");
    same(a.bearings[i].static_k, b.bearings[i].static_k, "static k");
    same(a.bearings[i].static_angular, b.bearings[i].static_angular, "static angular");
  }
  EXPECT_EQ(a.action_stations, b.action_stations);
  EXPECT_EQ(a.action_codes, b.action_codes);
  ASSERT_EQ(a.groups.size(), b.groups.size());
  for (std::size_t g = 0; g < a.groups.size(); ++g) {
    const auto &x = a.groups[g], &y = b.groups[g];
    EXPECT_EQ(x.lrun, y.lrun);
    EXPECT_EQ(x.points, y.points);
    EXPECT_EQ(x.frequency_groups, y.frequency_groups);
    same(x.lo, y.lo, "SPE1");
    same(x.hi, y.hi, "SPE2");
    ASSERT_EQ(x.nominal.size(), y.nominal.size());
    for (std::size_t p = 0; p < x.nominal.size(); ++p)
      for (std::size_t n = 0; n < x.nominal[p].size(); ++n) {
        EXPECT_EQ(x.nominal[p][n].more, y.nominal[p][n].more);
        same(x.nominal[p][n].k, y.nominal[p][n].k, "Card 12 k");
        same(x.nominal[p][n].k_theta, y.nominal[p][n].k_theta, "Card 12 k_theta");
      }
    ASSERT_EQ(x.frequencies.size(), y.frequencies.size());
    for (std::size_t j = 0; j < x.frequencies.size(); ++j) {
      EXPECT_EQ(x.frequencies[j].points, y.frequencies[j].points);
      same(x.frequencies[j].lo, y.frequencies[j].lo, "FR1");
      same(x.frequencies[j].hi, y.frequencies[j].hi, "FR2");
    }
  }
  EXPECT_EQ(a.has_level2, b.has_level2);
  const auto &c = a.control, &e = b.control;
  EXPECT_EQ(std::vector<int>({c.irun, c.itype, c.ibrg, c.ipri, c.idiag, c.igen, c.islo, c.ibeg}),
            std::vector<int>({e.irun, e.itype, e.ibrg, e.ipri, e.idiag, e.igen, e.islo, e.ibeg}));
  ASSERT_EQ(a.level2.size(), b.level2.size());
  for (std::size_t g = 0; g < a.level2.size(); ++g) {
    ASSERT_EQ(a.level2[g].combinations.size(), b.level2[g].combinations.size());
    for (std::size_t k = 0; k < a.level2[g].combinations.size(); ++k) {
      const auto &x = a.level2[g].combinations[k], &y = b.level2[g].combinations[k];
      ASSERT_EQ(x.revisions.size(), y.revisions.size());
      for (std::size_t r = 0; r < x.revisions.size(); ++r) {
        EXPECT_EQ(x.revisions[r].station, y.revisions[r].station);
        EXPECT_EQ(x.revisions[r].type, y.revisions[r].type);
        EXPECT_EQ(x.revisions[r].irev, y.revisions[r].irev);
        same(x.revisions[r].c, y.revisions[r].c, "Card 15A");
      }
      EXPECT_EQ(x.has_excitation, y.has_excitation);
      EXPECT_EQ(x.excitation.ifdata, y.excitation.ifdata);
      EXPECT_EQ(x.excitation.stations, y.excitation.stations);
      EXPECT_EQ(x.excitation.types, y.excitation.types);
      ASSERT_EQ(x.excitation.values.size(), y.excitation.values.size());
      for (std::size_t i = 0; i < x.excitation.values.size(); ++i)
        for (std::size_t q = 0; q < 4; ++q)  // unbalance passes through amount and phase: absolute 1e-14 in-oz
          EXPECT_NEAR(x.excitation.values[i][q], y.excitation.values[i][q], 1e-14) << "Card 16C";
    }
    ASSERT_EQ(a.level2[g].starts.size(), b.level2[g].starts.size());
  }
}

/// deck -> files (models + studies) -> read back through Whirl's readers -> deck.
Deck roundTrip(const Deck& d, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("whirl_deck_rt_" + std::to_string(::getpid()) + "_" + tag);
  fs::create_directories(dir);
  const auto parts = deckToWhirl(d);
  std::vector<LoadedPart> loaded(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const fs::path m = dir / ("part" + std::to_string(k + 1) + ".toml"), s = dir / ("part" + std::to_string(k + 1) + ".ini");
    std::ofstream(m) << parts[k].model_toml;
    std::ofstream(s) << parts[k].study_ini;
    loadPart(loaded[k], m.string(), s.string(), {});
  }
  const auto src = whirlSources(loaded, test::registry());
  return readDeckText(writeDeck(whirlToDeck(src)), "round trip");
}

}  // namespace

TEST(DeckRoundTrip, WriterIsTheReadersInverse) {
  for (const char* name : {"critical_speeds.deck", "level1_soft.deck", "unbalance.deck", "damped_async.deck",
                           "async_resonance.deck"}) {
    const Deck d = readDeckText(shipped(name), name);
    const std::string text = writeDeck(d);
    expectSameDeck(d, readDeckText(text, "written"));
    EXPECT_EQ(writeDeck(readDeckText(text, "written")), text) << name;  // a fixed point
  }
}

TEST(DeckRoundTrip, CriticalSpeedDeckThroughWhirl) {
  const Deck d = readDeckText(shipped("critical_speeds.deck"), "critical_speeds.deck");
  ASSERT_EQ(deckToWhirl(d).size(), 1u);
  expectSameDeck(d, roundTrip(d, "cs"));
}

TEST(DeckRoundTrip, LevelOneOnlyDeckThroughWhirl) {
  const Deck d = readDeckText(shipped("level1_soft.deck"), "level1_soft.deck");
  expectSameDeck(d, roundTrip(d, "l1"));
}

TEST(DeckRoundTrip, UnbalanceDeckWithLevelTwoRevisionsThroughWhirl) {
  const Deck d = readDeckText(shipped("unbalance.deck"), "unbalance.deck");
  const auto parts = deckToWhirl(d);
  ASSERT_EQ(parts.size(), 1u);  // same Level I springs; group 2 revises the Level II bearings in its analysis
  EXPECT_NE(parts[0].study_ini.find("[unbalance_response@g2]"), std::string::npos) << parts[0].study_ini;
  EXPECT_NE(parts[0].study_ini.find("bearing.B1 = model=linear k=154540.0 b=55.446"), std::string::npos);
  EXPECT_NE(parts[0].study_ini.find("stations = 29"), std::string::npos);
  expectSameDeck(d, roundTrip(d, "ub"));
}

/// level1_soft.deck with a second speed group on other Level I springs (Card 12).
std::string twoPartDeck() {
  auto ls = lines(shipped("level1_soft.deck"));
  ls[0] = "    2    0";
  ls.push_back("    1");
  ls.push_back("   11    1    2000.0    9000.0");
  ls.push_back("    1    1  800000.0       0.0");
  ls.push_back("    2    0  800000.0       0.0");
  return joined(ls);
}

TEST(DeckRoundTrip, AsynchronousResonanceDeckThroughWhirl) {
  const Deck d = readDeckText(shipped("async_resonance.deck"), "async_resonance.deck");
  ASSERT_EQ(deckToWhirl(d).size(), 2u);  // the groups' Level I springs differ (Table 8)
  expectSameDeck(d, roundTrip(d, "ar"));
}

TEST(DeckRoundTrip, TwoPartDeckThroughWhirl) {
  const Deck d = readDeckText(twoPartDeck(), "two_part.deck");
  const auto parts = deckToWhirl(d);
  ASSERT_EQ(parts.size(), 2u);  // a Whirl model has one set of Level I springs
  EXPECT_EQ(parts[1].groups, std::vector<int>{2});
  EXPECT_NE(parts[1].model_toml.find("k = 800000.0"), std::string::npos);
  expectSameDeck(d, roundTrip(d, "two"));
}

TEST(DeckRoundTrip, AsynchronousResponseDeckThroughWhirl) {
  // IRUN 4: Card 13 frequency groups, eight-coefficient revisions, space-fixed forces changing
  // from one speed group to the next, IGEN = -2 damped modes
  const Deck d = readDeckText(shipped("damped_async.deck"), "damped_async.deck");
  ASSERT_EQ(deckToWhirl(d).size(), 1u);  // both speed groups share their bearings
  expectSameDeck(d, roundTrip(d, "da"));
  // with user starting values (IBEG = -1): Card 17 follows the last combination of each set
  Deck u = d;
  u.control.ibeg = -1;
  u.level2[0].starts = {StartCards{{{68.1, 0.5}, {68.1, 0.5}}}};
  u.level2[1].starts = {StartCards{{{97.6, 0.6}, {102.7, 2.0}}}};
  const std::string text = writeDeck(u);
  const Deck back = readDeckText(text, "starts.deck");
  expectSameDeck(u, back);
  EXPECT_EQ(back.level2[1].starts[0].pairs[1][0], 102.7);
  expectSameDeck(u, roundTrip(u, "starts"));
  auto ls = lines(text);
  std::vector<std::string> cut;
  for (const auto& l : ls)
    if (l.find("6.81E+01") == std::string::npos) cut.push_back(l);
  const std::string e = errorOf([&] { readDeckText(joined(cut), "t.deck"); });
  EXPECT_NE(e.find("Card 17 (starting value 1 of iteration set 1, speed group 1)"), std::string::npos) << e;
  EXPECT_NE(e.find("columns 1-20 (FBRG"), std::string::npos) << e;  // the next card read as Card 17
}

TEST(DeckRoundTrip, ConversionRefusesWhatWhirlCannotHold) {
  // Card 12 stiffness changing from speed point 1 to 2 (I6 = 1 at the last bearing: a set per point)
  const std::string base = shipped("level1_soft.deck");
  auto ls = lines(base);
  ASSERT_GE(ls.size(), 62u);
  ls[61].replace(5, 5, "    1");
  std::vector<std::string> more = {ls.begin(), ls.begin() + 62};
  more.push_back("    1    1  100000.0       0.0");
  more.push_back("    2    0  100000.0       0.0");
  const Deck d = readDeckText(joined(more), "t.deck");
  const std::string e = errorOf([&] { deckToWhirl(d); });
  EXPECT_NE(e.find("speed group 1: the bearing data (Card 12 or 15A) change at speed point 2"), std::string::npos) << e;
}

TEST(DeckRoundTrip, WritingADeckRefusesWhatADeckCannotHold) {
  const std::string rotor = R"([model]
units = "us"
[[material]]
density = 0.283
elastic_modulus = 3e7
shear_modulus = 1.15e7
[[segment]]
length = 10.0
outer_diameter = 2.0
count = 4
[[action]]
station = 3
code = 3
)";
  auto write = [](const std::string& model, const std::vector<std::pair<std::string, std::string>>& study) {
    const RotorModel m = readModelText(model, "m.toml");
    StudySettings s;
    for (const auto& [k, v] : study) s.set(k, v, "study key " + k);
    WhirlSource src;
    src.model = &m;
    src.study = &s;
    src.study_name = "s.ini";
    return errorOf([&] { whirlToDeck({src}); });
  };
  const std::vector<std::pair<std::string, std::string>> crit = {{"analysis.run", "critical_speeds"},
                                                                 {"critical_speeds.speed_groups_rpm", "1000:9000:11"}};
  EXPECT_EQ(write(rotor, crit), "(no error)");
  EXPECT_NE(write(rotor + "[[constraint]]\nstation = 1\nfix = \"deflection\"\n", crit).find("[[constraint]]"), std::string::npos);
  EXPECT_NE(write(rotor + "[[torsional_spring]]\nstation = 1\nk = 100.0\n", crit).find("torsional_spring"), std::string::npos);
  const std::string e40 = write(rotor, {{"analysis.run", "critical_speeds"}, {"critical_speeds.speed_groups_rpm", "1000:9000:40"}});
  EXPECT_NE(e40.find("critical_speeds.speed_groups_rpm asks for 40 points in a group"), std::string::npos) << e40;
  const std::string lin = write(rotor, {{"analysis.run", "critical_speeds"}, {"critical_speeds.speed_groups_rpm", "1000:9000:11"},
                                        {"critical_speeds.spacing", "linear"}});
  EXPECT_NE(lin.find("geometric"), std::string::npos) << lin;
  const std::string campbell = write(rotor, {{"analysis.run", "campbell"}});
  EXPECT_NE(campbell.find("'campbell' has no counterpart in the report's program"), std::string::npos) << campbell;
  std::string many = rotor;
  for (int i = 0; i < 60; ++i) many += "[[segment]]\nlength = 1.0\nouter_diameter = 2.0\n";
  EXPECT_EQ(write(many, crit), "(no error)");  // 64 segments: within the limit
  for (int i = 0; i < 20; ++i) many += "[[segment]]\nlength = 1.0\nouter_diameter = 2.0\n";
  EXPECT_NE(write(many, crit).find("84 segments (the report's maximum is 75)"), std::string::npos);
}

TEST(DeckRoundTrip, ShippedDecksDescribeTheShippedModel) {
  // the decks' rotor cards are model.toml's, rounded to the 10-column fields (9 digits): 1e-8
  // relative. A failure means model.toml changed: re-run make_decks.py after make_model.py.
  const RotorModel ref = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
  for (const char* name : {"critical_speeds.deck", "level1_soft.deck", "unbalance.deck", "damped_async.deck",
                           "async_resonance.deck"}) {
    const auto parts = deckToWhirl(readDeckText(shipped(name), name));
    const RotorModel m = readModelText(parts.front().model_toml, name);
    auto near = [&](double a, double b, const std::string& what) {
      EXPECT_LE(std::fabs(a - b), 1e-8 * std::fabs(b)) << name << " " << what << ": " << a << " vs " << b
                                                        << " (re-run models/tonnesen_lund/make_decks.py)";
    };
    ASSERT_EQ(m.segments.size(), ref.segments.size()) << name;
    for (std::size_t k = 0; k < m.segments.size(); ++k) {
      const Segment &a = m.segments[k], &b = ref.segments[k];
      const std::string s = "segment " + std::to_string(k + 1);
      near(a.length, b.length, s + " length");
      near(a.outer_diameter, b.outer_diameter, s + " D2");
      near(a.inner_diameter, b.inner_diameter, s + " D1");
      near(a.mass_outer_diameter, b.mass_outer_diameter, s + " D4");
      near(a.mass_inner_diameter, b.mass_inner_diameter, s + " D3");
    }
    ASSERT_EQ(m.bodies.size(), ref.bodies.size()) << name;
    for (std::size_t k = 0; k < m.bodies.size(); ++k) {
      EXPECT_EQ(m.bodies[k].station, ref.bodies[k].station);
      near(m.bodies[k].mass, ref.bodies[k].mass, "mass " + std::to_string(k + 1));
      near(m.bodies[k].polar, ref.bodies[k].polar, "polar inertia " + std::to_string(k + 1));
      near(m.bodies[k].transverse, ref.bodies[k].transverse, "transverse inertia " + std::to_string(k + 1));
    }
    ASSERT_EQ(m.materials.size(), ref.materials.size());
    near(m.materials[0].density, ref.materials[0].density, "density");
    near(m.materials[0].E, ref.materials[0].E, "E");
    near(m.materials[0].G, ref.materials[0].G, "G");
    ASSERT_EQ(m.bearings.size(), ref.bearings.size());
    for (std::size_t b = 0; b < m.bearings.size(); ++b) EXPECT_EQ(m.bearings[b].station, ref.bearings[b].station);
    ASSERT_EQ(m.actions.size(), ref.actions.size());
    for (std::size_t a = 0; a < m.actions.size(); ++a) {
      EXPECT_EQ(m.actions[a].station, ref.actions[a].station);
      EXPECT_EQ(m.actions[a].torque, ref.actions[a].torque);
      EXPECT_EQ(m.actions[a].force, ref.actions[a].force);
      EXPECT_EQ(m.actions[a].moment, ref.actions[a].moment);
    }
    near(m.units.gravitySI(), ref.units.gravitySI(), "gravity");
  }
}

TEST(DeckRoundTrip, StabilityAndDampedCriticalSpeedVariantsThroughWhirl) {
  // IRUN 5: the damped asynchronous deck without its excitation cards
  Deck s = readDeckText(shipped("damped_async.deck"), "damped_async.deck");
  s.control.irun = 5;
  for (auto& g : s.level2)
    for (auto& c : g.combinations) {
      c.has_excitation = false;
      c.excitation = {};
    }
  const Deck s2 = readDeckText(writeDeck(s), "stability.deck");
  expectSameDeck(s, s2);
  const auto sp = deckToWhirl(s2);
  EXPECT_NE(sp.front().study_ini.find("damped_modes"), std::string::npos);
  EXPECT_EQ(sp.front().study_ini.find("asynchronous_response"), std::string::npos);
  expectSameDeck(s2, roundTrip(s2, "irun5"));
  // IRUN 2 with damped critical speeds: IGEN = -1 and user starts (one pair per speed group)
  Deck u = readDeckText(shipped("unbalance.deck"), "unbalance.deck");
  u.control.igen = -1;
  u.control.ibeg = -1;
  u.level2[0].starts = {StartCards{{{72.5, 0.6}}}};
  u.level2[1].starts = {StartCards{{{118.0, 0.4}}}};
  const Deck u2 = readDeckText(writeDeck(u), "damped_crit.deck");
  expectSameDeck(u, u2);
  const auto up = deckToWhirl(u2);
  EXPECT_NE(up.front().study_ini.find("[damped_critical_speeds@g2]"), std::string::npos) << up.front().study_ini;
  EXPECT_NE(up.front().study_ini.find("starts = 118.0, 0.4"), std::string::npos);
  expectSameDeck(u2, roundTrip(u2, "dcs"));
}
