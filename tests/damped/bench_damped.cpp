// Performance targets of the damped analyses (issues 4 and 16), one core, on the 32-segment
// sample rotor (models/tonnesen_lund) with its two bearings replaced by 8-coefficient damped,
// cross-coupled linear bearings:
//   UnbalanceResponse200Speeds  <= 20 ms   (Level I built inside the timed loop)
//   DampedModesTwoWindows50Speeds/seed_newton, /state_space  <= 100 ms each
// and the exact (unreduced) state space alone (Level II built outside the timed loop, the
// strategy does not use it):
//   StateSpaceSampleRotor6Modes        <= 5 ms    one speed, 6 modes (8000 rpm, 40-300 Hz)
//   StateSpaceTwoDisk48Elements6Modes  <= 4 ms    48 uniform elements, two disks, 6 modes
//   StateSpace1000Elements10Modes      <= 100 ms  1000 elements, 10 modes
#include <benchmark/benchmark.h>

#include <memory>

#include "whirl/rotor/DampedAnalysis.hpp"
#include "whirl/io/ModelReader.hpp"
#include "whirl/plugin/Registry.hpp"

using namespace whirl;

namespace {

constexpr double kPi = 3.14159265358979323846;

Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    reg->loadDirectory(WHIRL_TEST_PLUGIN_DIR);
    return reg;
  }();
  return *r;
}

RawParams params(std::initializer_list<std::pair<const char*, std::string>> list) {
  RawParams out;
  for (const auto& [k, v] : list) out[k] = RawParam{v, std::string("bench key ") + k, ""};
  return out;
}

struct Fixture {
  RotorModel model = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
  std::unique_ptr<ElementTransfer> element = registry().make<ElementTransfer>("euler_distributed", {}, Units(), "bench");
  std::unique_ptr<BearingImpedance> b1 = registry().make<BearingImpedance>(
      "linear",
      params({{"kxx", "1.4e8"}, {"kyy", "1.1e8"}, {"kxy", "2e7"}, {"kyx", "-1.5e7"}, {"bxx", "6e4"}, {"byy", "5e4"},
              {"bxy", "4e3"}, {"byx", "4e3"}}),
      Units(), "bench");
  std::unique_ptr<BearingImpedance> b2 = registry().make<BearingImpedance>(
      "linear",
      params({{"kxx", "1.3e8"}, {"kyy", "1.2e8"}, {"kxy", "1.5e7"}, {"kyx", "-1e7"}, {"bxx", "5e4"}, {"byy", "4.5e4"},
              {"bxy", "3e3"}, {"byx", "3e3"}}),
      Units(), "bench");
  std::vector<BearingPlacement> placements() const {
    return {{"B1", model.bearings[0].station, b1.get()}, {"B2", model.bearings[1].station, b2.get()}};
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void UnbalanceResponse200Speeds(benchmark::State& state) {
  Fixture& f = fixture();
  const std::vector<Unbalance> ub = {{17, 7.2e-4, 0.0}};  // 1 oz*in at station 18
  const auto speeds = makeGrid(2 * kPi * 1000 / 60, 2 * kPi * 30000 / 60, 200, GridSpacing::Linear);
  for (auto _ : state) {
    const LevelOne l1(f.model, *f.element, speeds.back());
    const LevelTwo l2(l1, f.placements());
    double sum = 0.0;
    for (double W : speeds) sum += forcedResponse(l2, W, W, unbalanceLoads(ub, W)).orbits[2].major;
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(UnbalanceResponse200Speeds)->Unit(benchmark::kMillisecond);

void DampedModesTwoWindows50Speeds(benchmark::State& state, const std::string& key) {
  Fixture& f = fixture();
  const auto strategy = registry().make<DampedEigenStrategy>(key, {}, Units(), "bench");
  DampedModeRequest rq;
  rq.speeds = makeGrid(0.0, 2 * kPi * 15000 / 60, 50, GridSpacing::Linear);
  rq.windows = {{2 * kPi * 60, 2 * kPi * 130}, {2 * kPi * 150, 2 * kPi * 260}};
  rq.points = 7;
  rq.modes = 1;
  std::size_t found = 0;
  for (auto _ : state) {
    const LevelOne l1(f.model, *f.element, 2 * kPi * 300);
    const LevelTwo l2(l1, f.placements());
    const auto run = dampedModes(l2, *f.element, *strategy, rq);
    found = run.modes.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["modes"] = double(found);
}
BENCHMARK_CAPTURE(DampedModesTwoWindows50Speeds, seed_newton, std::string("seed_newton"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DampedModesTwoWindows50Speeds, state_space, std::string("state_space"))->Unit(benchmark::kMillisecond);

/// A uniform steel shaft of `n` segments (1 element each) with two disks and two damped,
/// cross-coupled bearings, SI.
std::string uniformRotorToml(int n, double length) {
  const double l = length / n;
  std::string t = "[model]\nname = \"bench\"\nunits = \"si\"\n[[material]]\nname = \"steel\"\ndensity = 7850.0\n"
                  "elastic_modulus = 2.1e11\nshear_modulus = 8.1e10\n[[segment]]\nlength = " +
                  std::to_string(l) + "\nouter_diameter = 0.05\ncount = " + std::to_string(n) + "\n";
  for (int d : {n / 3, 2 * n / 3})
    t += "[[disk]]\nstation = " + std::to_string(d + 1) + "\nmass = 15.0\npolar_inertia = 0.12\ntransverse_inertia = 0.06\n";
  for (int b : {n / 12, n - n / 12})
    t += "[[bearing]]\nstation = " + std::to_string(b + 1) +
         "\nmodel = \"linear\"\nkxx = 3e7\nkyy = 2e7\nkxy = 4e6\nkyx = -4e6\nbxx = 4000.0\nbyy = 3000.0\n";
  for (int a : {n / 12, n / 3, 2 * n / 3, n - n / 12})
    t += "[[action]]\nstation = " + std::to_string(a + 1) + "\ncapability = [\"force\"]\n";
  return t;
}

/// The state space alone at one speed over one window, on a rotor read from `toml`.
void stateSpaceOnce(benchmark::State& state, const RotorModel& model, int elements_per_segment, double rpm,
                    double f_lo, double f_hi, int modes) {
  const auto element = registry().make<ElementTransfer>("euler_distributed", {}, Units(), "bench");
  std::vector<std::unique_ptr<BearingImpedance>> bearings;
  std::vector<BearingPlacement> placed;
  for (const auto& b : model.bearings) {
    bearings.push_back(registry().make<BearingImpedance>(b.model, b.params, model.units, "bench"));
    placed.push_back({b.name, b.station, bearings.back().get()});
  }
  const auto strategy = registry().make<DampedEigenStrategy>(
      "state_space", params({{"elements_per_segment", std::to_string(elements_per_segment)}}), Units(), "bench");
  const LevelOne l1(model, *element, 2 * kPi * rpm / 60);
  const LevelTwo l2(l1, placed);
  DampedModeRequest rq;
  rq.speeds = {2 * kPi * rpm / 60};
  rq.windows = {{2 * kPi * f_lo, 2 * kPi * f_hi}};
  rq.modes = modes;
  std::size_t found = 0;
  for (auto _ : state) {
    const auto run = dampedModes(l2, *element, *strategy, rq);
    found = run.modes.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["modes"] = double(found);
}

void StateSpaceSampleRotor6Modes(benchmark::State& state) {
  Fixture& f = fixture();
  const auto strategy = registry().make<DampedEigenStrategy>("state_space", {}, Units(), "bench");
  const LevelOne l1(f.model, *f.element, 2 * kPi * 300);
  const LevelTwo l2(l1, f.placements());
  DampedModeRequest rq;
  rq.speeds = {2 * kPi * 8000 / 60};
  rq.windows = {{2 * kPi * 40, 2 * kPi * 300}};
  rq.modes = 6;
  std::size_t found = 0;
  for (auto _ : state) {
    const auto run = dampedModes(l2, *f.element, *strategy, rq);
    found = run.modes.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["modes"] = double(found);
}
BENCHMARK(StateSpaceSampleRotor6Modes)->Unit(benchmark::kMillisecond);

void StateSpaceTwoDisk48Elements6Modes(benchmark::State& state) {
  static const RotorModel model = readModelText(uniformRotorToml(48, 1.5), "bench48.toml");
  stateSpaceOnce(state, model, 1, 6000, 10, 400, 6);
}
BENCHMARK(StateSpaceTwoDisk48Elements6Modes)->Unit(benchmark::kMillisecond);

void StateSpace1000Elements10Modes(benchmark::State& state) {
  static const RotorModel model = readModelText(uniformRotorToml(1000, 3.0), "bench1000.toml");
  stateSpaceOnce(state, model, 1, 3000, 5, 400, 10);
}
BENCHMARK(StateSpace1000Elements10Modes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
