// Cost of the bearing models (issue 5, performance): coefficient evaluation per key, and a
// Level-II asynchronous-resonance sweep (Campbell-type: 3 speeds, coupled anisotropic modes)
// of the Tonnesen & Lund rotor on two fluid_film_table bearings against the same rotor on two
// anisotropic `linear` bearings. Run: build/bin/bench_bearings
#include <benchmark/benchmark.h>

#include <cmath>

#include "TestSupport.hpp"
#include "whirl/rotor/LevelTwo.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;

namespace {

RawParams journal() {
  return test::params({{"builtin", "plain360_LD0.30"}, {"diameter", "2.468"}, {"length", "0.74"},
                       {"clearance", "0.00181"}, {"viscosity", "4.857e-7"}, {"static_load", "206.66"}});
}

std::unique_ptr<BearingImpedance> make(const std::string& key) {
  const Units us(UnitSystem::US);
  if (key == "linear") return test::registry().make<BearingImpedance>(key, test::params({{"k", "8e5"}}), us, "b");
  if (key == "fluid_film_table" || key == "short_bearing") {
    RawParams p = journal();
    if (key == "short_bearing") p.erase("builtin");
    return test::registry().make<BearingImpedance>(key, p, us, "b");
  }
  if (key == "ball_bearing")
    return test::registry().make<BearingImpedance>(
        key, test::params({{"balls", "9"}, {"ball_diameter", "0.5"}, {"pitch_diameter", "2.56"},
                           {"contact_angle_deg", "15"}, {"axial_preload", "100"}}), us, "b");
  throw InputError("bench: no case for " + key);
}

void coefficients(benchmark::State& state, const std::string& key) {
  auto b = make(key);
  double rpm = 3000.0;
  for (auto _ : state) {
    rpm = rpm > 29000.0 ? 3000.0 : rpm + 1.37;  // a new speed every call (no memo hits)
    const double spin = rpmToRadPerSec(rpm);
    benchmark::DoNotOptimize(b->coefficients(spin, spin));
  }
}
BENCHMARK_CAPTURE(coefficients, linear, std::string("linear"));
BENCHMARK_CAPTURE(coefficients, fluid_film_table, std::string("fluid_film_table"));
BENCHMARK_CAPTURE(coefficients, short_bearing, std::string("short_bearing"));
BENCHMARK_CAPTURE(coefficients, ball_bearing, std::string("ball_bearing"));

/// Tonnesen & Lund rotor with both bearings replaced (fluid film, or linear with the fluid
/// film's coefficients at 6000 rpm so that both take the coupled anisotropic path).
struct Rotor {
  RotorModel model;
  std::vector<std::unique_ptr<BearingImpedance>> owned;
  std::vector<BearingPlacement> placements;
  Rotor(bool fluid) : model(readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml")) {
    auto film = make("fluid_film_table");
    const BearingCoefficients c = film->coefficients(rpmToRadPerSec(6000.0), 0.0);
    for (auto& b : model.bearings) {
      if (fluid) {
        owned.push_back(make("fluid_film_table"));
      } else {
        RawParams p;
        const char* names[] = {"kxx", "kxy", "kyx", "kyy", "bxx", "bxy", "byx", "byy"};
        for (int e = 0; e < 4; ++e) {
          p[std::string(names[e])] = RawParam{std::to_string(c.K(e / 2, e % 2)), "bench", ""};
          p[std::string(names[4 + e])] = RawParam{std::to_string(c.B(e / 2, e % 2)), "bench", ""};
        }
        owned.push_back(test::registry().make<BearingImpedance>("linear", p, Units(), "b"));
      }
      placements.push_back(BearingPlacement{b.name, b.station, owned.back().get()});
    }
  }
};

ResonanceRequest sweep() {
  ResonanceRequest rq;
  for (double rpm : {3000.0, 6000.0, 9000.0}) rq.speeds.push_back(rpmToRadPerSec(rpm));
  rq.nu_min = hzToRadPerSec(5.0);
  rq.nu_max = hzToRadPerSec(400.0);
  rq.points = 40;
  return rq;
}

void resonances(benchmark::State& state, bool fluid, bool fresh_level_one) {
  Rotor r(fluid);
  auto element = test::element("euler_distributed");
  auto search = test::search("newton");
  const ResonanceRequest rq = sweep();
  auto warm = std::make_unique<LevelOne>(r.model, *element, rq.nu_max);
  long modes = 0;
  for (auto _ : state) {
    if (fresh_level_one) warm = std::make_unique<LevelOne>(r.model, *element, rq.nu_max);
    const LevelTwo l2(*warm, r.placements);
    modes = long(asynchronousResonances(l2, *search, rq).size());
    benchmark::DoNotOptimize(modes);
  }
  state.counters["modes"] = double(modes);
}
BENCHMARK_CAPTURE(resonances, linear_full, false, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(resonances, fluid_film_table_full, true, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(resonances, linear_level2_only, false, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(resonances, fluid_film_table_level2_only, true, false)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
