#include "whirl/study/Sections.hpp"

#include <stdexcept>

namespace whirl {

namespace {

StudySection selection(const char* name, const char* system, const char* key, const char* def, const char* kind,
                       const char* what, const char* read_by) {
  StudySection s{name, system, std::string("selects the ") + what + " plugin; its parameters go in the same section", {}, kind,
                 read_by};
  s.schema.text(key, def, {}, std::string("key of the ") + what + " plugin (whirl plugins lists them under [" + kind + "])");
  return s;
}

std::vector<StudySection> declare() {
  std::vector<StudySection> v;
  {
    StudySection a{"analysis", "", "what the run does", {}, "", "every run"};
    a.schema.words("run", std::nullopt, {},
                   "analyses in the order they run; NAME@LABEL runs another instance of NAME (default: "
                   "natural_frequencies for a rotor, modes for an isolated mass)");
    a.schema.text("units", "", {"", "us", "si"}, "unit system of the report and tables (empty: the model's own)");
    v.push_back(std::move(a));
  }
  v.push_back(selection("element", "rotor", "model", "euler_distributed", "element", "shaft element", "every rotor run"));
  v.push_back(selection("search", "rotor", "method", "newton", "search", "undamped root search", "every rotor run"));
  v.push_back(selection("damped_search", "rotor", "method", "seed_newton", "damped_search", "damped eigenvalue strategy",
                        "analyses that list it under 'also reads'"));
  {
    StudySection l1{"level1", "rotor", "the run's one Level-I rotor impedance", {}, "", "analyses that list it under 'also reads'"};
    l1.schema.text("cache", "", {}, "Level-I interim file kept between runs (the seed's Level I file); empty: none");
    v.push_back(std::move(l1));
  }
  {
    StudySection l2{"level2", "rotor", "where the Level-II bearings sit (for every Level-II analysis of the run)", {}, "",
                    "analyses that list it under 'also reads'"};
    l2.schema.words("move", std::vector<std::string>{}, {}, "bearings moved to other action stations: NAME@STATION, ...");
    l2.schema.words("remove", std::vector<std::string>{}, {}, "bearings left out of Level II: NAME, ...");
    v.push_back(std::move(l2));
  }
  v.push_back(selection("integrator", "isolated_mass", "method", "cvode", "integrator", "time integrator",
                        "shock analyses"));
  {
    StudySection d{"damping", "isolated_mass", "modal damping of the study, overriding the model's", {}, "",
                   "every isolated-mass run"};
    d.schema.real("ratio", std::nullopt, Quantity::Dimensionless, "modal damping ratio of every mode");
    d.schema.reals("ratios", std::nullopt, Quantity::Dimensionless, "modal damping ratio per mode (ascending frequency)");
    d.schema.real("q", std::nullopt, Quantity::Dimensionless, "amplification Q of every mode (ratio = 1/(2Q))");
    d.schema.reals("qs", std::nullopt, Quantity::Dimensionless, "amplification Q per mode");
    v.push_back(std::move(d));
  }
  {
    StudySection s{"srs", "isolated_mass", "the shock response spectrum's oscillators", {}, "", "every isolated-mass run"};
    s.schema.real("f_min_hz", 10.0, Quantity::Frequency, "lowest SRS natural frequency", 1e-6);
    s.schema.real("f_max_hz", 2000.0, Quantity::Frequency, "highest SRS natural frequency", 1e-6);
    s.schema.integer("points_per_octave", 6, "SRS frequencies per octave", 1, 96);
    s.schema.real("q", 10.0, Quantity::Dimensionless, "amplification Q = 1/(2 zeta) of the SRS oscillators", 0.5000001, 1e6);
    v.push_back(std::move(s));
  }
  {
    StudySection o{"output", "isolated_mass", "what an isolated-mass run writes", {}, "", "every isolated-mass run"};
    o.schema.boolean("histories", true, "write the shock time histories (CSV)");
    v.push_back(std::move(o));
  }
  return v;
}

}  // namespace

const std::vector<StudySection>& studySections() {
  static const std::vector<StudySection> sections = declare();
  return sections;
}

const StudySection& studySection(const std::string& name) {
  for (const auto& s : studySections())
    if (s.name == name) return s;
  throw std::out_of_range("no study section '" + name + "'");
}

}  // namespace whirl
