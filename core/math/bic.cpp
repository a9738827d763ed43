#include "core/math/bic.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"

namespace mimic::math {
namespace {

int checked(int64_t count, const char* who) {
  if (count > std::numeric_limits<int>::max()) {
    throw Error(std::string(who) + ": parameter count " + std::to_string(count) + " overflows int");
  }
  return static_cast<int>(count);
}

void check(int K, int d, const char* who) {
  if (K < 1 || d < 1) {
    throw Error(std::string(who) + ": K = " + std::to_string(K) + ", d = " + std::to_string(d) +
                " (need both >= 1)");
  }
}

}  // namespace

int hmm_num_parameters(int K, int d) {
  check(K, d, "hmm_num_parameters");
  const int64_t k = K;
  const int64_t n = d;
  return checked((k - 1) + k * (k - 1) + k * n + k * n * (n + 1) / 2, "hmm_num_parameters");
}

int gmm_num_parameters(int K, int d) {
  check(K, d, "gmm_num_parameters");
  const int64_t k = K;
  const int64_t n = d;
  return checked((k - 1) + k * n + k * n * (n + 1) / 2, "gmm_num_parameters");
}

double bic(double log_likelihood, int num_parameters, int64_t num_samples) {
  if (num_samples < 1 || num_parameters < 0) {
    throw Error("bic: num_samples = " + std::to_string(num_samples) + ", num_parameters = " +
                std::to_string(num_parameters) + " (need N >= 1, n_p >= 0)");
  }
  return -2.0 * log_likelihood +
         static_cast<double>(num_parameters) * std::log(static_cast<double>(num_samples));
}

}  // namespace mimic::math
