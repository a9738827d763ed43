// Demonstrations from MATLAB MAT-files (libmatio): the LASA handwriting dataset and the
// pbdlib 2-D letters (layout in ../shared/data/README.md, checked with matio):
//   LASA:    `demos`, a 1 x N cell of 1 x 1 structs with pos (D x T), t (1 x T), vel, acc
//            (D x T) and dt; 7 demos of 2 x 1000, every one ending at (0, 0), millimetres.
//   letters: `demos`, a 1 x N cell of structs with pos, vel, acc (D x 200) and no time
//            stamps; t_k = k * 0.01 s (kLettersDt, the step the files' vel was made with).
// Fields must be real double matrices; other fields (acc, dt) are ignored.
//
// Options: a 1-based selection of demos (in the order given, each index at most once; empty
// = all), sub-sampling by k (keep samples 0, k, 2k, ...: ceil(T / k) of them, t included),
// and the velocity source: `automatic` takes the file's `vel` (sub-sampled like pos, i.e. it
// stays the file's derivative at the kept samples: for LASA a forward difference over the
// original step) when present and non-empty, else central differences of the kept samples;
// `central_differences` always recomputes them from the kept samples.
// Labels read "GShape.mat demo 3" (the index in the file); the set is validated last.
#pragma once

#include <filesystem>
#include <vector>

#include "core/signal/demonstration.hpp"

namespace mimic {

/// The letters' sampling step (s): the README's "gradient of positions divided by 0.01".
inline constexpr double kLettersDt = 0.01;

struct MatOptions {
  std::vector<int> demos;  ///< 1-based selection, in the order given; empty = all
  int subsample = 1;       ///< keep every k-th sample, k >= 1
  enum class Velocity { automatic, central_differences } velocity = Velocity::automatic;
};

/// Loads a LASA MAT-file (needs `t` in every demo). Throws mimic::Error: io for a missing or
/// unreadable file or one that is not a MAT-file; argument for a missing `demos` variable, a
/// field of the wrong class or shape, a bad selection or sub-sampling factor; then whatever
/// validate_demo_set finds. Every message names the file.
DemoSet load_lasa(const std::filesystem::path& path, const MatOptions& options = {});

/// Loads a pbdlib letters MAT-file (t_k = k * kLettersDt before sub-sampling). Errors as
/// load_lasa.
DemoSet load_letters(const std::filesystem::path& path, const MatOptions& options = {});

}  // namespace mimic
