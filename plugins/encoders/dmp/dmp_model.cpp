#include "dmp_model.hpp"

#include <cmath>
#include <limits>

#include "core/common/error.hpp"
#include "core/sdk/model_file.hpp"

namespace mimic::dmp {

nlohmann::json model_to_json(const DmpModel& m) {
  const Phase& p = m.phase;
  return {{"dim", m.dim},
          {"num_basis", m.num_basis()},
          {"mode", p.mode == Mode::discrete ? "discrete" : "periodic"},
          {"spacing", p.spacing == Spacing::time ? "time" : "phase"},
          {"alpha", p.alpha},
          {"period", p.period},
          {"duration", p.duration},
          {"width", p.width},
          {"kv", m.kv},
          {"kp", m.kp},
          {"centers", sdk::to_json(Eigen::MatrixXd(m.centers.transpose()))},  // K rows of D
          {"fit",
           {{"residual_rms", m.residual_rms},
            {"solver_iterations", m.solver_iterations},
            {"num_samples", m.num_samples}}}};
}

DmpModel model_from_json(const nlohmann::json& j) {
  DmpModel m;
  m.dim = static_cast<int>(sdk::json_integer(j, "dim", 1, sdk::kMaxModelDim));
  const int K = static_cast<int>(sdk::json_integer(j, "num_basis", 1, sdk::kMaxModelComponents));
  auto positive = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_number() || !(j[key].get<double>() > 0) ||
        !std::isfinite(j[key].get<double>()))
      throw Error(std::string("model: \"") + key + "\" must be a finite number > 0", ErrorKind::io);
    return j[key].get<double>();
  };
  const std::string mode = j.value("mode", "");
  const std::string spacing = j.value("spacing", "");
  if (mode != "discrete" && mode != "periodic")
    throw Error("model: \"mode\" must be \"discrete\" or \"periodic\"", ErrorKind::io);
  if (spacing != "time" && spacing != "phase")
    throw Error("model: \"spacing\" must be \"time\" or \"phase\"", ErrorKind::io);
  m.phase.mode = mode == "discrete" ? Mode::discrete : Mode::periodic;
  m.phase.spacing = spacing == "time" ? Spacing::time : Spacing::phase;
  m.phase.alpha = positive("alpha");
  m.phase.period = positive("period");
  m.phase.duration = positive("duration");
  m.phase.width = positive("width");
  m.phase.K = K;
  m.kv = positive("kv");
  m.kp = positive("kp");
  m.centers = sdk::json_matrix(j, "centers", K, m.dim).transpose();
  if (j.contains("fit")) {
    m.residual_rms = j["fit"].value("residual_rms", 0.0);
    m.solver_iterations = static_cast<int>(
        sdk::json_integer_or(j["fit"], "solver_iterations", 0, 0, std::numeric_limits<int>::max()));
    m.num_samples =
        sdk::json_integer_or(j["fit"], "num_samples", 0, 0, std::numeric_limits<int64_t>::max());
  }
  return m;
}

}  // namespace mimic::dmp
