// Versioned model files: {"format": "mimic.hmm", "version": 1, "checksum": "...",
// "model": {...}}. The checksum (FNV-1a 64 of the model's canonical JSON) makes
// a tampered or damaged file a clear error instead of a silently different model.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/math/gaussian.hpp"
#include "core/math/likelihood_bounds.hpp"

namespace mimic::sdk {

/// The checksum a model file carries for `model`: FNV-1a 64 of its canonical JSON, in hex.
std::string model_checksum(const nlohmann::json& model);

/// The file text for `model` (doubles written so they read back bit for bit).
std::string write_model_file(const std::string& format, int version, const nlohmann::json& model);

/// Parses a model file and checks its format, version and checksum; returns the
/// "model" object. Errors name what is wrong ("not valid JSON (truncated?)",
/// "format is 'mimic.dmp', expected 'mimic.hmm'", "version 2, this build reads 3: refit it ..."
/// (older; a newer file says so), "checksum mismatch: the file was modified").
nlohmann::json read_model_file(std::string_view bytes, const std::string& format, int version);

/// Throws mimic::Error (io) naming the first member of `given` (a model file's "model") that
/// `written` (the same model read and written again by this build) lacks: a member this build
/// neither reads nor writes, from a hand edit or a newer writer, is refused rather than
/// silently dropped. Objects are compared member by member, arrays element by element.
void check_no_unknown_members(const nlohmann::json& given, const nlohmann::json& written);

/// The integer member j[name], in [lo, hi]; throws mimic::Error (io) naming it otherwise: a
/// float (converting a double out of an integer's range is undefined behaviour, found by
/// fuzz_model_*), a string, or a value out of range (a large integer would wrap).
int64_t json_integer(const nlohmann::json& j, const char* name, int64_t lo, int64_t hi);
/// json_integer, or `fallback` when j is not an object holding `name`.
int64_t json_integer_or(const nlohmann::json& j, const char* name, int64_t fallback, int64_t lo,
                        int64_t hi);
/// The largest dimension and component count a model file may declare: bounds far beyond any
/// demonstration, which keep the sizes computed from them from overflowing.
inline constexpr int64_t kMaxModelDim = 10000;
inline constexpr int64_t kMaxModelComponents = 1000000;

/// Reading helpers that throw mimic::Error naming the member.
Eigen::VectorXd json_vector(const nlohmann::json& j, const char* name, Eigen::Index size = -1);
Eigen::MatrixXd json_matrix(const nlohmann::json& j, const char* name, Eigen::Index rows = -1,
                            Eigen::Index cols = -1);
nlohmann::json to_json(const Eigen::VectorXd& v);
nlohmann::json to_json(const Eigen::MatrixXd& m);  ///< row-major list of rows

/// [{"mean": [...], "covariance": [[...], ...]}, ...]
nlohmann::json to_json(const std::vector<math::Gaussian>& gaussians);
/// The list j[name] of exactly `count` Gaussians of dimension `dim`, each checked to be finite,
/// symmetric and positive definite; errors name the entry (1-based).
std::vector<math::Gaussian> json_gaussians(const nlohmann::json& j, const char* name, int count,
                                           int dim);
/// {"lower": [...], "upper": [...]}
nlohmann::json to_json(const math::Box& box);
/// The box j[name] of dimension `dim`, lower strictly below upper in every dimension.
math::Box json_box(const nlohmann::json& j, const char* name, int dim);

}  // namespace mimic::sdk
