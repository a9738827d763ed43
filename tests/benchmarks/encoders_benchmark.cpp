// Benchmarks of the paper's M4 (learning time) and M5 (time of one retrieval iteration) for
// the five encoders, through the same loader and ABI the host uses. Speed targets live here,
// not in unit tests:
//   hmm, M5, K = 4, D = 7: under 1 µs per encoder + controller step (issue 13: 0.2 µs);
//   hmm, M4, K = 4, D = 7, 3 demos of 201 samples: under 20 ms;
//   hmm learning linear in the number of samples (1e3 .. 1e6) and polynomial in D (2 .. 28);
//   lwr, M4, D = 3, 3 demos of 201 samples, bandwidth fitted: under 50 ms (issue 10);
//   the baselines (tgmr, lwr, lwpr, dmp) beside hmm at K = 4 (or 4 basis functions / receptive
//   fields), D = 7, each with the controller the paper pairs it with (Fig. 4-5).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "benchmark_checks.hpp"
#include "core/data/vite.hpp"
#include "core/math/gmr.hpp"
#include "core/math/hmm.hpp"
#include "core/runtime/handles.hpp"
#include "core/runtime/plugin_registry.hpp"
#include "step_loop.hpp"

namespace {

using mimic::bench::expect;

const mimic::PluginRegistry& registry() { return mimic::bench::build_plugins(); }

mimic::DemoSet vite(int dims, int demos, uint64_t seed = 1) {
  mimic::ViteOptions o;
  o.dims = dims;
  o.demos = demos;
  o.seed = seed;
  return mimic::generate_vite(o);
}

std::string hmm_config(int K, const std::string& extra = "") {
  return "num_states = " + std::to_string(K) + "\n" + extra;
}

/// A benchmark of a wrong model measures nothing: the fit must have produced a model of
/// dimension D with `components` components (states, kernels, fields; 0: any), else the
/// benchmark is reported as failed (CI's smoke run fails on it).
void check_model(benchmark::State& state, mimic::EncoderHandle& encoder, int D, int components) {
  const mimic_encoder_info info = encoder.info();
  expect(
      state, info.dim == D && (components == 0 || info.num_components == components),
      "fit gave D = " + std::to_string(info.dim) + ", K = " + std::to_string(info.num_components));
}

/// M5: times one encoder step plus one adaptive PD step along a 3-demonstration VITE set of
/// dimension D (step_loop.hpp). weights: how many activation weights h_i to ask for (0: none).
void time_steps(benchmark::State& state, const char* encoder_id, const std::string& encoder_config,
                const std::string& controller_config, int D, int weights) {
  mimic::bench::StepLoop loop(encoder_id, encoder_config, controller_config, vite(D, 3), weights);
  for (auto _ : state) {
    loop.step();
    benchmark::DoNotOptimize(loop.command());
  }
  // A benchmark of failing steps measures nothing: report it (CI's smoke run fails on it).
  const std::string failure = loop.failure();
  expect(state, failure.empty(), failure);
}

// M5: one HMM-GMR step plus one adaptive PD step.
void BM_RetrievalStep(benchmark::State& state) {
  const int K = static_cast<int>(state.range(0));
  const int D = static_cast<int>(state.range(1));
  time_steps(state, "hmm", hmm_config(K), "", D, K);
  state.SetLabel("K=" + std::to_string(K) + " D=" + std::to_string(D));
}
BENCHMARK(BM_RetrievalStep)->Args({4, 7})->Args({10, 14})->Args({4, 2});

// The same with the paper's forward variable and plain GMR (geometric durations, β = 1, no
// terminal states): what the defaults of issue 10 cost per step.
void BM_RetrievalStepPaperForward(benchmark::State& state) {
  const int K = static_cast<int>(state.range(0));
  const int D = static_cast<int>(state.range(1));
  time_steps(state, "hmm",
             hmm_config(K,
                        "duration = \"geometric\"\nforward_likelihood_scale = 1.0\n"
                        "convergence = \"none\""),
             "", D, K);
  state.SetLabel("K=" + std::to_string(K) + " D=" + std::to_string(D) + ", the paper's");
}
BENCHMARK(BM_RetrievalStepPaperForward)->Args({4, 7})->Args({10, 14});

// The two GMR kernels of a step (core/math/gmr_kernels.hpp), without the ABI: the K densities
// of x and Eq. (2)'s mixture of K linear systems, with the fixed-size kernels (1) or the
// dynamic-size ones (0). The ratio is what the dispatch buys.
void BM_GmrKernels(benchmark::State& state) {
  const int K = static_cast<int>(state.range(0));
  const int D = static_cast<int>(state.range(1));
  const bool fixed = state.range(2) != 0;
  mimic::math::HmmOptions o;
  o.num_states = K;
  const auto demos = vite(D, 3);
  std::vector<Eigen::MatrixXd> sequences;  // [x; ẋ], as the hmm encoder learns them
  for (const auto& d : demos.demos) {
    sequences.emplace_back(2 * D, d.length());
    sequences.back() << d.position, d.velocity;
  }
  const auto hmm = mimic::math::fit_hmm(sequences, o).first;
  std::vector<int> x(static_cast<std::size_t>(D)), v(static_cast<std::size_t>(D));
  for (int d = 0; d < D; ++d)
    x[static_cast<std::size_t>(d)] = d, v[static_cast<std::size_t>(d)] = D + d;
  const mimic::math::Gmr gmr(hmm.states, x, v, {.fixed_size_kernels = fixed});
  auto ws = gmr.make_workspace();
  Eigen::VectorXd log_b(K), h = Eigen::VectorXd::Constant(K, 1.0 / K), out(D);
  const Eigen::MatrixXd& path = demos.demos[0].position;
  Eigen::Index t = 0;
  for (auto _ : state) {
    gmr.input_log_densities(path.col(t), log_b, ws);
    gmr.predict(path.col(t), h, out, nullptr, ws);
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(log_b.data());
    if (++t == path.cols()) t = 0;
  }
  expect(state, gmr.kernel_dim() == (fixed && D <= mimic::math::kMaxFixedGmrDim ? D : 0),
         "the kernels dispatched are of dimension " + std::to_string(gmr.kernel_dim()));
  state.SetLabel("K=" + std::to_string(K) + " D=" + std::to_string(D) +
                 (fixed ? " fixed-size" : " dynamic-size"));
}
BENCHMARK(BM_GmrKernels)->ArgsProduct({{4}, {2, 7}, {0, 1}})->Args({10, 14, 1});

// M4: learning on 3 demonstrations of the paper's length (201 samples each).
void BM_Learning(benchmark::State& state) {
  const int K = static_cast<int>(state.range(0));
  const int D = static_cast<int>(state.range(1));
  const auto demos = vite(D, 3);
  mimic::EncoderHandle encoder(registry().find(MIMIC_KIND_ENCODER, "hmm"), hmm_config(K));
  for (auto _ : state) encoder.fit(demos);
  check_model(state, encoder, D, K);
  state.SetLabel("K=" + std::to_string(K) + " D=" + std::to_string(D) + " N=603");
}
BENCHMARK(BM_Learning)->Args({4, 7})->Unit(benchmark::kMillisecond);

// Scaling of learning with the number of samples N (fixed 10 Baum-Welch iterations,
// so the time per iteration is measured): expected linear in N.
void BM_LearningSamples(benchmark::State& state) {
  const int64_t N = state.range(0);
  const int demos = static_cast<int>(std::max<int64_t>(1, N / 201));
  const auto data = vite(7, demos);
  mimic::EncoderHandle encoder(registry().find(MIMIC_KIND_ENCODER, "hmm"),
                               hmm_config(4, "max_iterations = 10\ntolerance = 0.0\n"));
  for (auto _ : state) encoder.fit(data);
  check_model(state, encoder, 7, 4);
  state.SetComplexityN(static_cast<int64_t>(demos) * 201);
}
BENCHMARK(BM_LearningSamples)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

// Scaling of learning with the dimension D (N = 603, 10 iterations).
void BM_LearningDimension(benchmark::State& state) {
  const int D = static_cast<int>(state.range(0));
  const auto data = vite(D, 3);
  mimic::EncoderHandle encoder(registry().find(MIMIC_KIND_ENCODER, "hmm"),
                               hmm_config(4, "max_iterations = 10\ntolerance = 0.0\n"));
  for (auto _ : state) encoder.fit(data);
  check_model(state, encoder, D, 4);
  state.SetComplexityN(D);
}
BENCHMARK(BM_LearningDimension)->DenseRange(2, 28, 2)->Unit(benchmark::kMillisecond);

// Issue 13: no failed fit over 100 seeds of VITE data at each D = 2..14 (K = 4, 3 demonstrations
// of 201 samples): 1300 fits, every one must give a model of the data's size. The time is per
// fit.
void BM_FitsOverSeeds(benchmark::State& state) {
  mimic::EncoderHandle encoder(registry().find(MIMIC_KIND_ENCODER, "hmm"), hmm_config(4));
  int failed = 0, fits = 0;
  std::string first_failure;
  for (auto _ : state) {
    for (int D = 2; D <= 14; ++D)
      for (uint64_t seed = 1; seed <= 100; ++seed) {
        ++fits;
        try {
          encoder.fit(vite(D, 3, seed));
          if (encoder.info().dim != D || encoder.info().num_components != 4)
            throw std::runtime_error("a model of the wrong size");
        } catch (const std::exception& e) {
          if (failed++ == 0)
            first_failure =
                "D = " + std::to_string(D) + ", seed " + std::to_string(seed) + ": " + e.what();
        }
      }
  }
  expect(state, failed == 0,
         std::to_string(failed) + " of " + std::to_string(fits) +
             " fits failed; first: " + first_failure);
  state.SetItemsProcessed(fits);
  state.SetLabel("hmm K=4, D=2..14, seeds 1..100");
}
BENCHMARK(BM_FitsOverSeeds)->Iterations(1)->Unit(benchmark::kMillisecond);

// The five encoders side by side (Sec. III, Fig. 4-5): K = 4, D = 7, 3 VITE demonstrations.
struct Method {
  const char* encoder;
  const char* encoder_config;
  const char* controller_config;
  int components;  ///< what info() reports after the fit
};
constexpr Method kMethods[] = {
    {"hmm", "num_states = 4", "", 4},
    {"tgmr", "num_states = 4", "", 4},
    {"lwr", "", "", 603},  // bandwidth fitted with Ceres; LWR has no K: its memory is the data
    {"lwpr", "num_receptive_fields = 4", "", 4},
    {"dmp", "num_basis = 4\nkv = 25.0", "gain = \"fixed\"\nkv = 25.0\nkp = 156.25", 4},
};

// M5: one encoder step plus one adaptive PD step.
void BM_MethodStep(benchmark::State& state, const Method& m) {
  time_steps(state, m.encoder, m.encoder_config, m.controller_config, 7, 0);
  state.SetLabel(std::string(m.encoder) + " K=4 D=7");
}

// M4: learning on 3 demonstrations of 201 samples.
void BM_MethodLearning(benchmark::State& state, const Method& m) {
  const auto demos = vite(7, 3);
  mimic::EncoderHandle encoder(registry().find(MIMIC_KIND_ENCODER, m.encoder), m.encoder_config);
  for (auto _ : state) encoder.fit(demos);
  check_model(state, encoder, 7, m.components);
  state.SetLabel(std::string(m.encoder) + " K=4 D=7 N=603");
}

// M4 of lwr on the 3-D VITE set of issue 10, its Ceres bandwidth fit included.
void BM_LwrLearning3D(benchmark::State& state) {
  const auto demos = vite(3, 3);
  mimic::EncoderHandle encoder(registry().find(MIMIC_KIND_ENCODER, "lwr"), "");
  for (auto _ : state) encoder.fit(demos);
  check_model(state, encoder, 3, 603);
  state.SetLabel("lwr D=3 N=603, bandwidth fitted");
}
BENCHMARK(BM_LwrLearning3D)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  for (const Method& m : kMethods) {
    benchmark::RegisterBenchmark((std::string("BM_MethodStep/") + m.encoder).c_str(), BM_MethodStep,
                                 m);
    benchmark::RegisterBenchmark((std::string("BM_MethodLearning/") + m.encoder).c_str(),
                                 BM_MethodLearning, m)
        ->Unit(benchmark::kMillisecond);
  }
  return mimic::bench::run_benchmarks(argc, argv);
}
