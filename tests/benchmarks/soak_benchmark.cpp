// Soak (issue 14, item 7): the reproduction loop of the host (HMM-GMR encoder, adaptive PD
// controller, point-mass robot, through the loader and the C ABI) run for 10^7 steps at D = 14,
// one reproduction after another from starts that cycle around the demonstrations' (each as
// long as a demonstration, then every plugin reset). It checks, and fails the binary unless:
//   memory stays flat: the resident set after the run is within 1 MiB of what it was after
//     the first 1 % of the steps, and (outside sanitizer builds) the steps allocate nothing;
//   the state stays bounded: every position and velocity finite, every position within ten
//     times the demonstrations' extent of their goal.
// The 10^5-step case is the quick version CI's smoke run runs (its filter skips the 10^7 one);
// the full one: build/bin/mimic_bench_soak --benchmark_filter=10000000.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "allocation_counter.hpp"
#include "benchmark_checks.hpp"
#include "core/data/vite.hpp"
#include "core/runtime/handles.hpp"
#include "core/runtime/plugin_registry.hpp"

namespace {

using mimic::bench::expect;

constexpr int kDim = 14;
constexpr double kDt = 0.003;  // VITE's step (Sec. III-A)

/// The resident set of this process (bytes), from /proc/self/statm.
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

void BM_Soak(benchmark::State& state) {
  const int64_t steps = state.range(0);
  const mimic::PluginRegistry registry({std::filesystem::path(MIMIC_BUILD_PLUGIN_DIR)});
  mimic::EncoderHandle encoder(registry.find(MIMIC_KIND_ENCODER, "hmm"), "");
  mimic::ControllerHandle controller(registry.find(MIMIC_KIND_CONTROLLER, "adaptive_pd"), "");
  mimic::RobotHandle robot(registry.find(MIMIC_KIND_ROBOT, "point_mass"), "");
  mimic::ViteOptions vite;
  vite.dims = kDim;
  vite.demos = 3;
  const mimic::DemoSet demos = mimic::generate_vite(vite);
  encoder.fit(demos);
  controller.set_time_scale(demos.mean_duration(), kDt);
  const auto& first = demos.demos.front();
  const Eigen::VectorXd goal = first.position.rightCols(1);
  double extent = 0.0;
  for (const auto& d : demos.demos)
    extent = std::max(extent, (d.position.colwise() - goal).colwise().norm().maxCoeff());
  const Eigen::Index episode = first.length();

  Eigen::VectorXd x(kDim), v(kDim), x_hat(kDim), v_hat(kDim), acc(kDim), h(16);
  mimic_state_buffer buffer{sizeof(mimic_state_buffer), kDim, kDim, x.data(), v.data(), 0.0};
  mimic_target target{};
  target.struct_size = sizeof target;
  target.dim = kDim;
  target.position = x_hat.data();
  target.velocity = v_hat.data();
  target.weights = h.data();
  target.weights_capacity = static_cast<int32_t>(h.size());
  mimic_command command{sizeof(mimic_command), kDim, acc.data(), 0.0, 0.0};
  mimic_error err{};

  int64_t failed_steps = 0, allocations = 0, episodes = 0;
  double worst_distance = 0.0, resident_after_warmup = 0.0, resident_growth = 0.0;
  bool finite = true;
  for (auto _ : state) {
    int64_t k = 0;
    while (k < steps) {
      // The next start: a demonstration's, moved by up to a quarter of the extent.
      const auto& demo = demos.demos[static_cast<std::size_t>(episodes % 3)];
      Eigen::VectorXd start = demo.position.col(0);
      start(episodes % kDim) += 0.25 * extent * std::sin(0.7 * static_cast<double>(episodes));
      ++episodes;
      encoder.reset(start, Eigen::VectorXd(), kDt);
      controller.reset(kDim, kDt);
      robot.reset(start, Eigen::VectorXd::Zero(kDim));
      const mimic::test::AllocationCounter counter;
      for (Eigen::Index s = 0; s < episode && k < steps; ++s, ++k) {
        mimic_status status = robot.read_state(buffer, err);
        const mimic_state now{sizeof(mimic_state), kDim, x.data(), v.data(), buffer.t};
        target.valid = 0;
        status |= encoder.step(now, kDt, target, err);
        status |= controller.step(now, target, kDt, command, err);
        status |= robot.apply(acc.data(), kDim, kDt, err);
        failed_steps += status != MIMIC_OK;
        finite = finite && x.allFinite() && v.allFinite();
        worst_distance = std::max(worst_distance, (x - goal).norm());
      }
      allocations += counter.count();
      // The state the last step left.
      failed_steps += robot.read_state(buffer, err) != MIMIC_OK;
      finite = finite && x.allFinite() && v.allFinite();
      worst_distance = std::max(worst_distance, (x - goal).norm());
      // Measured between reproductions: reading /proc allocates.
      if (resident_after_warmup == 0.0 && k >= steps / 100)
        resident_after_warmup = resident_bytes();
    }
    resident_growth = resident_bytes() - resident_after_warmup;
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["reproductions"] = static_cast<double>(episodes);
  state.counters["time_per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["resident_growth_KiB"] = resident_growth / 1024.0;
  state.counters["worst_distance_over_extent"] = worst_distance / extent;
  expect(state, failed_steps == 0, std::to_string(failed_steps) + " steps failed: " + err.message);
  expect(state, finite, "a position or velocity was not finite");
  expect(state, worst_distance <= 10.0 * extent,
         "the robot went " + std::to_string(worst_distance / extent) +
             " times the demonstrations' extent from the goal");
  expect(state, resident_growth <= 1024.0 * 1024.0,
         "the resident set grew by " + std::to_string(resident_growth / 1024.0) + " KiB");
  if (mimic::test::allocation_counting_available())
    expect(state, allocations == 0, std::to_string(allocations) + " allocations in the steps");
}
BENCHMARK(BM_Soak)->Arg(100000)->Arg(10000000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) { return mimic::bench::run_benchmarks(argc, argv); }
