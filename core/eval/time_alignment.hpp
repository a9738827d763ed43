// Temporal alignment of demonstrations by Dynamic Time Warping, the first step of the TGMR
// baseline (Sec. III-B: "the demonstrations are first aligned in time through DTW, see [12]").
//
// Choices (the paper defers to [12], which aligns to one demonstration):
// - Reference: the medoid, the demonstration whose summed DTW cost to the others is the
//   smallest (a typical demonstration, not an outlier; it does not depend on the order).
// - Iterated: every demonstration is aligned to the reference, the reference is replaced by the
//   mean of the aligned demonstrations, and again, `iterations` times (a DTW barycentre
//   average; iteration 1 is [12]'s alignment to one demonstration). The reference keeps the
//   medoid's time axis throughout.
// - Warp: for reference sample k, the demonstration's time τ_k is the mean of the times of its
//   samples paired with k on the DTW path, smoothed by a centred moving average of `smoothing`
//   samples (monotone stays monotone), the ends kept. The aligned demonstration is the original
//   one interpolated linearly at τ_k, so it repeats no sample and keeps its shape.
// - Velocities of the aligned demonstrations: central differences on the reference's time axis
//   (the velocity of the warped motion, ẋ(τ_k) dτ/dt, which is what a reproduction on that
//   time axis must follow).
#pragma once

#include "core/signal/demonstration.hpp"

namespace mimic {

struct AlignmentOptions {
  int iterations = 3;  ///< >= 1
  int smoothing = 5;   ///< >= 1 samples, the moving-average window of the warp
};

struct Alignment {
  int reference = 0;  ///< index of the medoid demonstration, whose time axis all share
  DemoSet aligned;    ///< the demonstrations, in their order, all on the reference's times
};

/// The medoid: argmin_m Σ_n DTW(x_m, x_n). 0 for a single demonstration.
int medoid_demonstration(const DemoSet& demos);

/// Throws mimic::Error (argument) for an empty set, a demonstration shorter than 2 samples, or
/// bad options.
Alignment align_demonstrations(const DemoSet& demos, const AlignmentOptions& options = {});

}  // namespace mimic
