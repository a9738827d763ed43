// Extensions of C++ encoders: a plugin class that also derives from StateSpace or Score
// offers mimic.encoder.state_space/1 or mimic.encoder.score/1 (interfaces/mimic/ext/), and
// its descriptor says so (MIMIC_CAP_STATE_SPACE, MIMIC_CAP_SCORE). The SDK fills the C
// structs, checks their sizes and catches every exception.
#pragma once

#include <Eigen/Core>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "core/sdk/boundary.hpp"
#include "core/signal/demonstration.hpp"
#include "mimic/ext/score.h"
#include "mimic/ext/state_space.h"
#include "mimic/ext/task_parameters.h"

namespace mimic::sdk {

/// One state as a linear system (Eq. 2) with its Gaussian over [x; ẋ] and the affine
/// position target it gives, x̂ = P x + Q ẋ + r (see ext/state_space.h).
struct LinearState {
  double weight = 0.0;
  Eigen::VectorXd mean;        ///< 2D
  Eigen::MatrixXd covariance;  ///< 2D x 2D
  Eigen::MatrixXd A;           ///< D x D
  Eigen::VectorXd b;           ///< D
  Eigen::MatrixXd P, Q;        ///< D x D
  Eigen::VectorXd r;           ///< D
};

/// The model as a mixture of linear systems. Called after fit or load (throw Error(state)
/// before).
class StateSpace {
 public:
  virtual ~StateSpace() = default;
  virtual int num_states() const = 0;
  virtual LinearState linear_state(int index) const = 0;
  /// f(x) of the autonomous dynamics ẋ = f(x).
  virtual Eigen::VectorXd field_velocity(const Eigen::VectorXd& x) const = 0;
};

/// The log-likelihood of a whole trajectory under the model.
class Score {
 public:
  virtual ~Score() = default;
  virtual double score(const Demonstration& trajectory) const = 0;
};

/// A landmark frame {A, b} (ext/task_parameters.h).
struct Frame {
  Eigen::MatrixXd A;  ///< D x D orientation
  Eigen::VectorXd b;  ///< D position
};

/// Landmark frames for fitting, for a reproduction and, in real time, moving ones.
class TaskParameters {
 public:
  virtual ~TaskParameters() = default;
  /// P of the fitted model (0 before fit or load).
  virtual int num_frames() const = 0;
  /// frames[m]: the P frames of demonstration m of the next fit.
  virtual void set_demo_frames(std::vector<std::vector<Frame>> frames) = 0;
  /// The reproduction's P frames; sizes what update_frame writes into.
  virtual void set_frames(std::vector<Frame> frames) = 0;
  /// Real-time: frame `index` moved. No allocation.
  virtual mimic_status update_frame(int index, const mimic_frame& frame,
                                    mimic_error* err) noexcept = 0;
};

Demonstration to_demonstration(const mimic_demo& view, int dim, const std::string& label);
/// Copies a frame set (checked sizes, finite values).
std::vector<Frame> to_frames(const mimic_frame_set& set, const std::string& label);
/// Writes `s` into the caller's struct (checked sizes; NULL buffers skipped).
void write_linear_state(const LinearState& s, mimic_linear_state& out);

template <class T>
constexpr mimic_capabilities encoder_extension_bits() {
  return (std::is_base_of_v<StateSpace, T> ? MIMIC_CAP_STATE_SPACE : 0) |
         (std::is_base_of_v<Score, T> ? MIMIC_CAP_SCORE : 0) |
         (std::is_base_of_v<TaskParameters, T> ? MIMIC_CAP_TASK_PARAMETERS : 0);
}

template <class T>
const void* encoder_extension(const char* id) noexcept {
  if (!id) return nullptr;
  if constexpr (std::is_base_of_v<StateSpace, T>) {
    static const mimic_encoder_state_space table = {
        sizeof(mimic_encoder_state_space),
        [](void* p) -> int32_t {
          try {
            return p ? static_cast<T*>(p)->num_states() : 0;
          } catch (...) {
            return 0;
          }
        },
        [](void* p, int32_t index, mimic_linear_state* out, mimic_error* err) {
          return guarded(err, ExportCommon<T>::id, "state_space.state", [&] {
            if (!p || !out) throw Error("null argument");
            const T& self = *static_cast<T*>(p);
            if (index < 0 || index >= self.num_states())
              throw Error("state index " + std::to_string(index) + " out of range");
            write_linear_state(self.linear_state(index), *out);
          });
        },
        [](void* p, const double* x, int32_t dim, double* v, mimic_error* err) {
          return guarded(err, ExportCommon<T>::id, "state_space.velocity", [&] {
            if (!p || !x || !v) throw Error("null argument");
            const Eigen::VectorXd f =
                static_cast<T*>(p)->field_velocity(Eigen::Map<const Eigen::VectorXd>(x, dim));
            if (f.size() != dim)
              throw Error("point has dimension " + std::to_string(dim) + ", the model " +
                          std::to_string(f.size()));
            Eigen::Map<Eigen::VectorXd>(v, dim) = f;
          });
        }};
    if (std::strcmp(id, MIMIC_EXT_ENCODER_STATE_SPACE) == 0) return &table;
  }
  if constexpr (std::is_base_of_v<Score, T>) {
    static const mimic_encoder_score table = {
        sizeof(mimic_encoder_score),
        [](void* p, const mimic_demo* trajectory, int32_t dim, mimic_score* out, mimic_error* err) {
          return guarded(err, ExportCommon<T>::id, "score", [&] {
            if (!p || !trajectory || !out || out->struct_size < sizeof(uint32_t))
              throw Error("null or unsized argument");
            const Demonstration d = to_demonstration(*trajectory, dim, "trajectory");
            if (d.length() == 0) throw Error("empty trajectory");
            mimic_score s{};
            s.struct_size = sizeof s;
            s.log_likelihood = static_cast<T*>(p)->score(d);
            s.samples = d.length();
            copy_sized(out, s);
          });
        }};
    if (std::strcmp(id, MIMIC_EXT_ENCODER_SCORE) == 0) return &table;
  }
  if constexpr (std::is_base_of_v<TaskParameters, T>) {
    static const mimic_encoder_task_parameters table = {
        sizeof(mimic_encoder_task_parameters),
        [](void* p) -> int32_t {
          try {
            return p ? static_cast<T*>(p)->num_frames() : 0;
          } catch (...) {
            return 0;
          }
        },
        [](void* p, const mimic_frame_set* sets, int64_t num_demos, int64_t stride,
           mimic_error* err) {
          return guarded(err, ExportCommon<T>::id, "set_demo_frames", [&] {
            if (!p || (!sets && num_demos > 0) || num_demos < 0) throw Error("null argument");
            if (num_demos > 0 && stride < static_cast<int64_t>(sizeof(mimic_frame_set)))
              throw Error("set_stride is smaller than ABI 2.0's mimic_frame_set");
            std::vector<std::vector<Frame>> all;
            for (int64_t m = 0; m < num_demos; ++m)
              all.push_back(to_frames(*reinterpret_cast<const mimic_frame_set*>(
                                          reinterpret_cast<const char*>(sets) + m * stride),
                                      "demonstration " + std::to_string(m + 1)));
            static_cast<T*>(p)->set_demo_frames(std::move(all));
          });
        },
        [](void* p, const mimic_frame_set* frames, mimic_error* err) {
          return guarded(err, ExportCommon<T>::id, "set_frames", [&] {
            if (!p || !frames) throw Error("null argument");
            static_cast<T*>(p)->set_frames(to_frames(*frames, "reproduction"));
          });
        },
        [](void* p, int32_t index, const mimic_frame* frame, mimic_error* err) {
          return guarded(err, ExportCommon<T>::id, "update_frame", [&]() -> mimic_status {
            if (!p || !frame || frame->struct_size < sizeof(mimic_frame) || !frame->A || !frame->b)
              return fail(err, MIMIC_E_ARGUMENT, ExportCommon<T>::id, "update_frame: bad frame");
            return static_cast<T*>(p)->update_frame(index, *frame, err);
          });
        }};
    if (std::strcmp(id, MIMIC_EXT_ENCODER_TASK_PARAMETERS) == 0) return &table;
  }
  return nullptr;
}

}  // namespace mimic::sdk
