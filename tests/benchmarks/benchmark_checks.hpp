// What the benchmark binaries share: a benchmark checks what it timed, and the binary exits
// with 1 when any check failed, so that CI's smoke run of a broken build fails.
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

namespace mimic::bench {

/// How many benchmarks failed a check.
inline int g_failed_checks = 0;

/// The benchmarks' assertion: unless `ok`, marks the benchmark as failed (Google Benchmark's
/// error report) and counts it.
inline void expect(benchmark::State& state, bool ok, const std::string& what) {
  if (ok) return;
  ++g_failed_checks;
  state.SkipWithError(what.c_str());
}

/// Google Benchmark's main, then 1 if any check failed.
inline int run_benchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_failed_checks > 0) std::fprintf(stderr, "%d benchmark check(s) failed\n", g_failed_checks);
  return g_failed_checks > 0 ? 1 : 0;
}

}  // namespace mimic::bench
