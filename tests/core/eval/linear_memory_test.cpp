// Issue 13, item 4: M2 and the DTW path in linear memory. Each case runs in a child process
// whose address space is limited (setrlimit) far below what a full DTW cost matrix would take,
// so an O(Ta Tb) allocation fails there instead of passing unnoticed.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

#include "core/eval/metrics.hpp"
#include "core/math/dtw.hpp"

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

/// This process's address space now, bytes (/proc/self/status VmSize).
double address_space() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmSize:", 0) == 0) return std::stod(line.substr(7)) * 1024.0;
  return 0.0;
}

/// Runs `body` in a child whose address space may grow by `extra` bytes at most; its exit code
/// (0: body returned true; 1: false; 2: out of memory).
int in_limited_child(double extra, const std::function<bool()>& body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const auto limit = static_cast<rlim_t>(address_space() + extra);
    const rlimit r{limit, limit};
    ::setrlimit(RLIMIT_AS, &r);
    try {
      ::_exit(body() ? 0 : 1);
    } catch (const std::bad_alloc&) {
      ::_exit(2);
    } catch (...) {
      ::_exit(3);
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// A smooth 2-D stroke of n samples (a handwriting-like curve), shifted by `offset`.
Eigen::MatrixXd stroke(Eigen::Index n, double offset) {
  Eigen::MatrixXd x(2, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(n - 1);
    x(0, k) = (1 - s) * 0.5 + 0.1 * std::sin(3 * M_PI * s) + offset;
    x(1, k) = (1 - s) * 0.4 + 0.05 * std::sin(5 * M_PI * s * (1 + offset)) - offset;
  }
  return x;
}

constexpr double kMiB = 1 << 20;

// M2 on two 50 000-sample recordings: a full cost matrix is 20 GB; the child may use 200 MB.
TEST(LinearMemory, M2OnTwoFiftyThousandSampleRecordingsFitsIn200MB) {
  if (kSanitized) GTEST_SKIP() << "the sanitizer's shadow memory cannot live under RLIMIT_AS";
  const Eigen::MatrixXd a = stroke(50000, 0.0), b = stroke(50000, 0.01);
  const int code = in_limited_child(200 * kMiB, [&] {
    const double m2 = mimic::metric_m2(a, {b});
    std::printf("M2 = %.6g\n", m2);
    return std::isfinite(m2) && m2 > 0 && m2 < 0.05;
  });
  EXPECT_EQ(code, 0) << "2: out of memory";
  // The limit does bite: the full matrix of a far smaller pair does not fit.
  EXPECT_EQ(
      in_limited_child(
          200 * kMiB,
          [&] { return mimic::dtw_full_matrix(stroke(8000, 0.0), stroke(8000, 0.01)).cost > 0; }),
      2);
}

// The path too: 50 000 x 4 000 samples is 1.6 GB as a full matrix; dtw() takes about three
// 32 MiB blocks and gives the same path as the full matrix of a pair that fits.
TEST(LinearMemory, DtwPathOfALongRecordingFitsInBoundedMemory) {
  if (kSanitized) GTEST_SKIP() << "the sanitizer's shadow memory cannot live under RLIMIT_AS";
  const Eigen::MatrixXd a = stroke(50000, 0.0), b = stroke(4000, 0.02);
  const int code = in_limited_child(200 * kMiB, [&] {
    const mimic::DtwResult r = mimic::dtw(a, b);
    return r.path.front() == std::make_pair(Eigen::Index{0}, Eigen::Index{0}) &&
           r.path.back() == std::make_pair(Eigen::Index{49999}, Eigen::Index{3999}) &&
           r.cost == mimic::dtw_distance(a, b).cost;
  });
  EXPECT_EQ(code, 0) << "2: out of memory";
}

}  // namespace
