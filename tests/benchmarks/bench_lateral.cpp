// Speed and memory targets of the lateral analyses (recorded in docs/performance.md).
// Run: build/bin/bench_lateral   (one core; targets: issue 2, item 9)
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "TestSupport.hpp"
#include "whirl/io/ModelReader.hpp"

// --- peak heap use, counted by replacing the global allocator of this benchmark binary ---
namespace {
std::atomic<long> g_current{0}, g_peak{0};
}
void* operator new(std::size_t n) {
  void* p = std::malloc(n + 16);
  if (!p) throw std::bad_alloc();
  *static_cast<std::size_t*>(p) = n;
  const long now = g_current += long(n);
  long peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
  return static_cast<char*>(p) + 16;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  char* base = static_cast<char*>(p) - 16;
  g_current -= long(*reinterpret_cast<std::size_t*>(base));
  std::free(base);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

using namespace whirl;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Critical speeds of the 32-segment sample rotor between 1000 and 30000 rpm (three criticals).
void CriticalSpeeds32Segments(benchmark::State& state) {
  const RotorModel m = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
  auto bearings = test::makeBearings(m);
  auto el = test::element("euler_distributed");
  auto search = test::search("newton");
  CriticalSpeedRequest rq;
  rq.spin_min = 1000 * 2 * kPi / 60;
  rq.spin_max = 30000 * 2 * kPi / 60;
  rq.points = 40;
  rq.shapes = false;
  std::size_t found = 0;
  for (auto _ : state) {
    const auto c = criticalSpeeds(m, *el, bearings.view, *search, rq);
    found = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["criticals"] = double(found);
}
BENCHMARK(CriticalSpeeds32Segments)->Unit(benchmark::kMillisecond);

/// A 4-m rotor of N unequal segments with seven disks, spinning at 6000 rpm: the first 10
/// forward natural frequencies (the spectrum hardly depends on N).
RotorModel longRotor(int n) {
  RotorModel m = test::uniformShaft(4.0, 0.06, n);
  double total = 0.0;
  for (int k = 0; k < n; ++k) {
    m.segments[std::size_t(k)].length = 1.0 + 0.3 * std::sin(0.37 * k);
    total += m.segments[std::size_t(k)].length;
  }
  for (auto& s : m.segments) s.length *= 4.0 / total;
  for (int d = 1; d <= 7; ++d) m.bodies.push_back(RigidBody{"disk", d * n / 8, 5.0, 0.02, 0.01, 0.0});
  m.constraints.push_back(Constraint{0, true, false, false});
  m.constraints.push_back(Constraint{n, true, false, false});
  return m;
}

void FirstTenForwardModes(benchmark::State& state) {
  const int n = int(state.range(0));
  const RotorModel m = longRotor(n);
  auto el = test::element("euler_distributed");
  auto search = test::search("newton");
  NaturalFrequencyRequest rq;
  rq.speeds = {6000 * 2 * kPi / 60};
  rq.nu_min = 2 * kPi * 1.0;
  rq.nu_max = 2 * kPi * 800.0;  // holds the first 11 forward modes
  rq.points = 20;
  rq.backward = false;
  rq.shapes = false;
  std::size_t modes = 0;
  long peak = 0;
  for (auto _ : state) {
    g_peak = g_current.load();
    const long before = g_current.load();
    const auto f = naturalFrequencies(m, *el, {}, *search, rq);
    peak = std::max(peak, g_peak.load() - before);
    modes = f.size();
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["modes"] = double(modes);
  state.counters["peak_heap_bytes"] = double(peak);
  state.counters["bytes_per_segment"] = double(peak) / n;
}
BENCHMARK(FirstTenForwardModes)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

/// Natural frequencies of the 32-segment sample rotor at 8000 rpm, 10-1000 Hz, on linear
/// bearings: isotropic (forward and backward searched apart) or anisotropic (kyy = kxx / 2:
/// the coupled forward/backward system, twice the size, complex, labelled by orbit).
void NaturalFrequenciesSampleRotor(benchmark::State& state, bool anisotropic) {
  const RotorModel m = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
  RawParams p = anisotropic ? test::params({{"kxx", "1.4e8"}, {"kyy", "7e7"}}) : test::params({{"k", "1.4e8"}});
  std::vector<std::unique_ptr<BearingImpedance>> owned;
  std::vector<const BearingImpedance*> view;
  for (std::size_t b = 0; b < m.bearings.size(); ++b) {
    owned.push_back(test::registry().make<BearingImpedance>("linear", p, Units(), "bench"));
    view.push_back(owned.back().get());
  }
  auto el = test::element("euler_distributed");
  auto search = test::search("newton");
  NaturalFrequencyRequest rq;
  rq.speeds = {8000 * 2 * kPi / 60};
  rq.nu_min = 2 * kPi * 10.0;
  rq.nu_max = 2 * kPi * 1000.0;
  rq.points = 40;
  rq.shapes = true;
  std::size_t modes = 0;
  for (auto _ : state) {
    const auto f = naturalFrequencies(m, *el, view, *search, rq);
    modes = f.size();
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["modes"] = double(modes);
}
BENCHMARK_CAPTURE(NaturalFrequenciesSampleRotor, isotropic, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(NaturalFrequenciesSampleRotor, anisotropic, true)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
