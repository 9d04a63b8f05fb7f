// Speed targets of Level I / Level II and the Campbell diagram (issue 3; docs/performance.md).
#include <benchmark/benchmark.h>

#include <Eigen/LU>

#include "TestSupport.hpp"
#include "whirl/rotor/Campbell.hpp"
#include "whirl/rotor/LevelTwo.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;

namespace {

constexpr double kPi = 3.14159265358979323846;

RotorModel sampleRotor() {  // 32 segments, action stations 2, 11, 18, 29
  return readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
}

std::vector<std::pair<double, double>> points() {  // 100 (Omega, nu) points
  std::vector<std::pair<double, double>> p;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) p.push_back({2 * kPi * (40.0 + 10.0 * i), 2 * kPi * (20.0 + 30.0 * j)});
  return p;
}

void LevelOne100Points(benchmark::State& state) {
  const RotorModel m = sampleRotor();
  auto el = test::element("euler_distributed");
  const auto pts = points();
  for (auto _ : state) {
    const LevelOne l1(m, *el, 2 * kPi * 350.0);  // fresh: nothing cached
    for (const auto& [spin, nu] : pts) benchmark::DoNotOptimize(l1.evaluate(spin, nu).Z[0].data());
  }
}
BENCHMARK(LevelOne100Points)->Unit(benchmark::kMillisecond);

void LevelTwo100Points(benchmark::State& state) {
  const RotorModel m = sampleRotor();
  auto el = test::element("euler_distributed");
  auto bearings = test::makeBearings(m);
  const auto pts = points();
  std::vector<LevelOnePoint> level1;
  {
    const LevelOne l1(m, *el, 2 * kPi * 350.0);
    for (const auto& [spin, nu] : pts) level1.push_back(l1.evaluate(spin, nu));
  }
  const LevelOne l1(m, *el, 2 * kPi * 350.0);
  const LevelTwo l2(l1, {{"B1", m.bearings[0].station, bearings.view[0]}, {"B2", m.bearings[1].station, bearings.view[1]}});
  for (auto _ : state) {
    for (const auto& p : level1) {
      const Eigen::MatrixXcd Z = l2.whirlImpedance(p, false);
      benchmark::DoNotOptimize(Eigen::PartialPivLU<Eigen::MatrixXcd>(Z).determinant());
    }
  }
}
BENCHMARK(LevelTwo100Points)->Unit(benchmark::kMillisecond);

void Campbell6x6Over50Speeds(benchmark::State& state) {
  const RotorModel m = sampleRotor();
  auto el = test::element("euler_distributed");
  auto bearings = test::makeBearings(m);
  auto search = test::search("newton", test::params({{"relative_tolerance", std::string(state.range(0) > 0 ? "1e-10" : "1e-12")}}));
  CampbellRequest rq;
  for (int i = 0; i < 50; ++i) rq.speeds.push_back(2 * kPi * (10.0 + 5.0 * i));  // 600 .. 15300 rpm
  rq.nu_min = 2 * kPi * 10.0;
  rq.nu_max = 2 * kPi * 1500.0;  // holds 6 modes of each sense
  rq.points = 12;
  rq.modes = 6;
  std::size_t curves = 0;
  for (auto _ : state) {
    const auto r = campbellDiagram(m, *el, bearings.view, *search, rq);
    curves = r.curves.size();
    state.counters["evaluations"] = double(r.evaluations);
    benchmark::DoNotOptimize(r.curves.data());
  }
  state.counters["curves"] = double(curves);
}
BENCHMARK(Campbell6x6Over50Speeds)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
