#include "lwpr_model.hpp"

#include <Eigen/Cholesky>
#include <limits>

#include "core/common/error.hpp"
#include "core/sdk/model_file.hpp"

namespace mimic::lwpr {

namespace {

using sdk::json_matrix;
using sdk::json_vector;
using sdk::to_json;

nlohmann::json field_to_json(const math::LwprReceptiveField& f) {
  return {{"c", to_json(f.c)},
          {"M", to_json(f.M)},
          {"D", to_json(f.D)},
          {"alpha", to_json(f.alpha)},
          {"meta_b", to_json(f.meta_b)},
          {"meta_h", to_json(f.meta_h)},
          {"beta0", f.beta0},
          {"mean_x", to_json(f.mean_x)},
          {"var_x", to_json(f.var_x)},
          {"U", to_json(f.U)},
          {"P", to_json(f.P)},
          {"beta", to_json(f.beta)},
          {"SXresYres", to_json(f.SXresYres)},
          {"SSXres", to_json(f.SSXres)},
          {"SSs2", to_json(f.SSs2)},
          {"SSYres", to_json(f.SSYres)},
          {"sum_w", to_json(f.sum_w)},
          {"sum_e_cv2", to_json(f.sum_e_cv2)},
          {"n_data", to_json(f.n_data)},
          {"lambda", to_json(f.lambda)},
          {"H", to_json(f.H)},
          {"r", to_json(f.r)},
          {"sum_e2", f.sum_e2},
          {"SSp", f.SSp},
          {"trustworthy", f.trustworthy}};
}

double number(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number())
    throw Error(std::string("model: no number \"") + key + "\"", ErrorKind::io);
  return j[key].get<double>();
}

math::LwprReceptiveField field_from_json(const nlohmann::json& j, int n) {
  math::LwprReceptiveField f;
  f.c = json_vector(j, "c", n);
  for (auto [name, m] : {std::pair{"M", &f.M},
                         {"D", &f.D},
                         {"alpha", &f.alpha},
                         {"meta_b", &f.meta_b},
                         {"meta_h", &f.meta_h}})
    *m = json_matrix(j, name, n, n);
  // The distance metric D = MᵀM (Vijayakumar et al. 2005, Sec. 3): one that is not symmetric
  // positive definite weighs points far from the centre above 1, without bound (issue 14).
  const double scale = f.D.cwiseAbs().maxCoeff();
  if (!((f.D - f.D.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale) ||
      Eigen::LLT<Eigen::MatrixXd>(f.D).info() != Eigen::Success)
    throw Error("model: a receptive field's distance metric D is not symmetric positive definite",
                ErrorKind::io);
  f.beta0 = number(j, "beta0");
  f.mean_x = json_vector(j, "mean_x", n);
  f.var_x = json_vector(j, "var_x", n);
  f.beta = json_vector(j, "beta");
  const auto R = f.beta.size();
  for (auto [name, m] :
       {std::pair{"U", &f.U}, {"P", &f.P}, {"SXresYres", &f.SXresYres}, {"SSXres", &f.SSXres}})
    *m = json_matrix(j, name, n, R);
  for (auto [name, v] : {std::pair{"SSs2", &f.SSs2},
                         {"SSYres", &f.SSYres},
                         {"sum_w", &f.sum_w},
                         {"sum_e_cv2", &f.sum_e_cv2},
                         {"n_data", &f.n_data},
                         {"lambda", &f.lambda},
                         {"H", &f.H},
                         {"r", &f.r}})
    *v = json_vector(j, name, R);
  f.sum_e2 = number(j, "sum_e2");
  f.SSp = number(j, "SSp");
  if (!j.contains("trustworthy") || !j["trustworthy"].is_boolean())
    throw Error("model: a receptive field has no boolean \"trustworthy\"", ErrorKind::io);
  f.trustworthy = j["trustworthy"].get<bool>();
  return f;
}

nlohmann::json options_to_json(const math::LwprOptions& o) {
  return {{"init_D", o.init_D},
          {"init_alpha", o.init_alpha},
          {"w_gen", o.w_gen},
          {"w_prune", o.w_prune},
          {"penalty", o.penalty},
          {"init_lambda", o.init_lambda},
          {"final_lambda", o.final_lambda},
          {"tau_lambda", o.tau_lambda},
          {"init_S2", o.init_S2},
          {"add_threshold", o.add_threshold},
          {"init_n_reg", o.init_n_reg},
          {"max_n_reg", o.max_n_reg},
          {"diag_only", o.diag_only},
          {"update_D", o.update_D},
          {"meta", o.meta},
          {"meta_rate", o.meta_rate},
          {"norm_in", to_json(o.norm_in)},
          {"norm_out", to_json(o.norm_out)},
          {"update_cutoff", o.update_cutoff},
          {"predict_cutoff", o.predict_cutoff},
          {"seed", o.seed}};
}

math::LwprOptions options_from_json(const nlohmann::json& j, int n_in, int n_out) {
  math::LwprOptions o;
  for (auto [name, v] : {std::pair{"init_D", &o.init_D},
                         {"init_alpha", &o.init_alpha},
                         {"w_gen", &o.w_gen},
                         {"w_prune", &o.w_prune},
                         {"penalty", &o.penalty},
                         {"init_lambda", &o.init_lambda},
                         {"final_lambda", &o.final_lambda},
                         {"tau_lambda", &o.tau_lambda},
                         {"init_S2", &o.init_S2},
                         {"add_threshold", &o.add_threshold},
                         {"meta_rate", &o.meta_rate},
                         {"update_cutoff", &o.update_cutoff},
                         {"predict_cutoff", &o.predict_cutoff}})
    *v = number(j, name);
  o.init_n_reg = static_cast<int>(sdk::json_integer(j, "init_n_reg", 1, sdk::kMaxModelDim));
  o.max_n_reg = static_cast<int>(sdk::json_integer(j, "max_n_reg", 1, sdk::kMaxModelDim));
  for (auto [name, b] :
       {std::pair{"diag_only", &o.diag_only}, {"update_D", &o.update_D}, {"meta", &o.meta}}) {
    if (!j.contains(name) || !j[name].is_boolean())
      throw Error(std::string("model: no boolean \"") + name + "\"", ErrorKind::io);
    *b = j[name].get<bool>();
  }
  o.norm_in = json_vector(j, "norm_in", n_in);
  o.norm_out = json_vector(j, "norm_out", n_out);
  // The seed is any 64-bit unsigned integer (a cast of a double beyond it is undefined).
  if (!j.contains("seed") || !(j["seed"].is_number_unsigned() ||
                               (j["seed"].is_number_integer() && j["seed"].get<int64_t>() >= 0)))
    throw Error("model: lwpr option \"seed\" must be an unsigned integer", ErrorKind::io);
  o.seed = j["seed"].get<uint64_t>();
  return o;
}

}  // namespace

nlohmann::json model_to_json(const LwprModel& m) {
  nlohmann::json outputs = nlohmann::json::array();
  for (const auto& sub : m.lwpr.outputs) {
    nlohmann::json fields = nlohmann::json::array();
    for (const auto& f : sub.fields) fields.push_back(field_to_json(f));
    outputs.push_back({{"n_pruned", sub.n_pruned}, {"fields", fields}});
  }
  nlohmann::json nmse = nlohmann::json::array();
  for (double e : m.nmse) nmse.push_back(e);
  return {{"dim", m.dim},
          {"num_receptive_fields", m.num_receptive_fields},
          {"workspace", to_json(m.workspace)},
          {"log_likelihood_min", m.log_likelihood_min},
          {"fit", {{"w_gen", m.w_gen}, {"nmse", nmse}}},
          {"lwpr",
           {{"n_updates", m.lwpr.n_updates},
            {"options", options_to_json(m.lwpr.options)},
            {"outputs", outputs}}}};
}

LwprModel model_from_json(const nlohmann::json& j) {
  LwprModel m;
  m.dim = static_cast<int>(sdk::json_integer(j, "dim", 1, sdk::kMaxModelDim));
  m.workspace = sdk::json_box(j, "workspace", m.dim);
  m.log_likelihood_min = number(j, "log_likelihood_min");
  m.num_receptive_fields =
      static_cast<int>(sdk::json_integer(j, "num_receptive_fields", 0, sdk::kMaxModelComponents));
  if (j.contains("fit")) {
    m.w_gen = j["fit"].value("w_gen", 0.0);
    if (j["fit"].contains("nmse"))
      for (const auto& e : j["fit"]["nmse"]) m.nmse.push_back(e.get<double>());
  }
  if (!j.contains("lwpr") || !j["lwpr"].is_object())
    throw Error("model: no \"lwpr\" object", ErrorKind::io);
  const auto& l = j["lwpr"];
  m.lwpr.n_in = m.dim;
  m.lwpr.n_out = m.dim;
  m.lwpr.n_updates = sdk::json_integer(l, "n_updates", 0, std::numeric_limits<int64_t>::max());
  if (!l.contains("options")) throw Error("model: no lwpr \"options\"", ErrorKind::io);
  m.lwpr.options = options_from_json(l["options"], m.dim, m.dim);
  if (!l.contains("outputs") || !l["outputs"].is_array() ||
      static_cast<int>(l["outputs"].size()) != m.dim)
    throw Error("model: lwpr \"outputs\" must hold one sub-model per dimension", ErrorKind::io);
  for (const auto& sub : l["outputs"]) {
    math::LwprSubModel s;
    s.n_pruned =
        static_cast<int>(sdk::json_integer(sub, "n_pruned", 0, std::numeric_limits<int>::max()));
    if (!sub.contains("fields") || !sub["fields"].is_array())
      throw Error("model: a sub-model has no \"fields\"", ErrorKind::io);
    for (const auto& f : sub["fields"]) s.fields.push_back(field_from_json(f, m.dim));
    m.lwpr.outputs.push_back(std::move(s));
  }
  return m;
}

}  // namespace mimic::lwpr
