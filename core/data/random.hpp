// Portable random draws for the generators (VITE data, perturbation forces, Sec. III).
//
// std::mt19937_64 is specified bit for bit by the standard, but the std:: distributions
// are not: libstdc++ and libc++ turn the same engine output into different numbers. These
// helpers fix the mapping so a seed gives the same dataset on every platform.
#pragma once

#include <cstdint>
#include <random>

namespace mimic {

/// Uniform on [0, 1): the top 53 bits of one engine output times 2^-53.
double uniform01(std::mt19937_64& rng);

/// Uniform on [lo, hi).
double uniform(std::mt19937_64& rng, double lo, double hi);

/// Standard normal N(0, 1) by Box-Muller (two uniform01 draws per call, the sine branch
/// discarded so every call consumes exactly two engine outputs).
double standard_normal(std::mt19937_64& rng);

/// Uniform integer in [0, n) for n >= 1, without modulo bias (rejection).
std::uint64_t uniform_index(std::mt19937_64& rng, std::uint64_t n);

}  // namespace mimic
