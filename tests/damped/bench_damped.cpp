// Performance targets of the damped analyses (issue 4), one core, on the 32-segment sample
// rotor (models/tonnesen_lund) with its two bearings replaced by 8-coefficient damped,
// cross-coupled linear bearings:
//   UnbalanceResponse200Speeds  <= 20 ms   (Level I built inside the timed loop)
//   DampedModesTwoWindows50Speeds/seed_newton, /state_space  <= 100 ms each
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

}  // namespace

BENCHMARK_MAIN();
