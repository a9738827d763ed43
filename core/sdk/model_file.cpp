#include "core/sdk/model_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/common/error.hpp"

namespace mimic::sdk {

namespace {

/// FNV-1a 64 from `basis`: the standard offset basis 14695981039346656037, or the one files
/// before 0.2.0's end carried (1469598103934665603, a digit short), which they are read with.
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;
constexpr std::uint64_t kEarlierOffsetBasis = 1469598103934665603ull;

std::string fnv1a64(std::string_view s, std::uint64_t basis = kFnvOffsetBasis) {
  std::uint64_t h = basis;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace

std::string model_checksum(const nlohmann::json& model) { return fnv1a64(model.dump()); }

std::string write_model_file(const std::string& format, int version, const nlohmann::json& model) {
  nlohmann::json file;
  file["format"] = format;
  file["version"] = version;
  file["checksum"] = model_checksum(model);
  file["model"] = model;
  return file.dump(1) + "\n";
}

nlohmann::json read_model_file(std::string_view bytes, const std::string& format, int version) {
  nlohmann::json file = nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (file.is_discarded())
    throw Error("model file is not valid JSON (truncated or damaged?)", ErrorKind::io);
  if (!file.is_object() || !file.contains("format") || !file["format"].is_string())
    throw Error("model file has no \"format\" (expected \"" + format + "\")", ErrorKind::io);
  if (file["format"] != format)
    throw Error("model file format is '" + file["format"].get<std::string>() + "', expected '" +
                    format + "'",
                ErrorKind::io);
  if (!file.contains("version") || !file["version"].is_number_integer())
    throw Error("model file has no integer \"version\"", ErrorKind::io);
  if (const int given = file["version"].get<int>(); given != version)
    throw Error("model file is version " + std::to_string(given) + ", this build reads " + format +
                    " version " + std::to_string(version) +
                    (given < version ? ": refit it from its demonstrations (a run without "
                                       "[encoder] model writes a new model.json)"
                                     : ": it was written by a newer mimic"),
                ErrorKind::io);
  if (!file.contains("model") || !file["model"].is_object())
    throw Error("model file has no \"model\"", ErrorKind::io);
  if (!file.contains("checksum") || !file["checksum"].is_string() ||
      (file["checksum"] != model_checksum(file["model"]) &&
       file["checksum"] != fnv1a64(file["model"].dump(), kEarlierOffsetBasis)))
    throw Error("model file checksum mismatch: the file was modified or damaged", ErrorKind::io);
  return file["model"];
}

namespace {

void check_members(const nlohmann::json& given, const nlohmann::json& written,
                   const std::string& path) {
  if (given.is_object() && written.is_object()) {
    for (const auto& [key, value] : given.items()) {
      const std::string at = path.empty() ? key : path + "." + key;
      if (!written.contains(key))
        throw Error("model: unknown member \"" + at + "\" (this build neither reads nor writes it)",
                    ErrorKind::io);
      check_members(value, written[key], at);
    }
  } else if (given.is_array() && written.is_array()) {
    for (std::size_t i = 0; i < given.size() && i < written.size(); ++i)
      check_members(given[i], written[i], path + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

int64_t json_integer(const nlohmann::json& j, const char* name, int64_t lo, int64_t hi) {
  const auto fail = [&] {
    return Error("model: \"" + std::string(name) + "\" must be an integer in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]",
                 ErrorKind::io);
  };
  if (!j.is_object() || !j.contains(name)) throw fail();
  const nlohmann::json& v = j[name];
  if (v.is_number_unsigned()) {
    const auto u = v.get<uint64_t>();
    if (u > static_cast<uint64_t>(hi)) throw fail();
    return static_cast<int64_t>(u);
  }
  if (!v.is_number_integer()) throw fail();
  const auto i = v.get<int64_t>();
  if (i < lo || i > hi) throw fail();
  return i;
}

int64_t json_integer_or(const nlohmann::json& j, const char* name, int64_t fallback, int64_t lo,
                        int64_t hi) {
  if (!j.is_object() || !j.contains(name)) return fallback;
  return json_integer(j, name, lo, hi);
}

void check_no_unknown_members(const nlohmann::json& given, const nlohmann::json& written) {
  check_members(given, written, "");
}

Eigen::VectorXd json_vector(const nlohmann::json& j, const char* name, Eigen::Index size) {
  if (!j.contains(name) || !j[name].is_array())
    throw Error(std::string("model: \"") + name + "\" must be an array");
  const auto& a = j[name];
  if (size >= 0 && static_cast<Eigen::Index>(a.size()) != size)
    throw Error(std::string("model: \"") + name + "\" has " + std::to_string(a.size()) +
                " values, expected " + std::to_string(size));
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number()) throw Error(std::string("model: \"") + name + "\" must hold numbers");
    v(static_cast<Eigen::Index>(i)) = a[i].get<double>();
    if (!std::isfinite(v(static_cast<Eigen::Index>(i))))
      throw Error(std::string("model: \"") + name + "\" is not finite");
  }
  return v;
}

Eigen::MatrixXd json_matrix(const nlohmann::json& j, const char* name, Eigen::Index rows,
                            Eigen::Index cols) {
  if (!j.contains(name) || !j[name].is_array())
    throw Error(std::string("model: \"") + name + "\" must be an array of rows");
  const auto& a = j[name];
  const auto r = static_cast<Eigen::Index>(a.size());
  if (rows >= 0 && r != rows)
    throw Error(std::string("model: \"") + name + "\" has " + std::to_string(r) +
                " rows, expected " + std::to_string(rows));
  Eigen::MatrixXd m;
  for (Eigen::Index i = 0; i < r; ++i) {
    nlohmann::json row = {{"row", a[static_cast<std::size_t>(i)]}};
    const Eigen::VectorXd v = json_vector(row, "row", cols >= 0 ? cols : (i ? m.cols() : -1));
    if (i == 0) m.resize(r, v.size());
    if (v.size() != m.cols())
      throw Error(std::string("model: \"") + name + "\" has rows of different lengths");
    m.row(i) = v.transpose();
  }
  return m;
}

nlohmann::json to_json(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

nlohmann::json to_json(const Eigen::MatrixXd& m) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    a.push_back(to_json(Eigen::VectorXd(m.row(i).transpose())));
  return a;
}

nlohmann::json to_json(const std::vector<math::Gaussian>& gaussians) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& g : gaussians)
    a.push_back({{"mean", to_json(g.mean)}, {"covariance", to_json(g.covariance)}});
  return a;
}

std::vector<math::Gaussian> json_gaussians(const nlohmann::json& j, const char* name, int count,
                                           int dim) {
  if (!j.contains(name) || !j[name].is_array() || static_cast<int>(j[name].size()) != count)
    throw Error(
        std::string("model: \"") + name + "\" must hold " + std::to_string(count) + " Gaussians",
        ErrorKind::io);
  std::vector<math::Gaussian> out;
  for (int i = 0; i < count; ++i) {
    const auto& e = j[name][static_cast<std::size_t>(i)];
    math::Gaussian g{json_vector(e, "mean", dim), json_matrix(e, "covariance", dim, dim)};
    try {
      math::GaussianDensity check(g);  // SPD, finite, symmetric
    } catch (const Error& err) {
      throw Error(std::string("model: ") + name + " " + std::to_string(i + 1) + ": " + err.what(),
                  ErrorKind::io);
    }
    out.push_back(std::move(g));
  }
  return out;
}

nlohmann::json to_json(const math::Box& box) {
  return {{"lower", to_json(box.lower)}, {"upper", to_json(box.upper)}};
}

math::Box json_box(const nlohmann::json& j, const char* name, int dim) {
  if (!j.contains(name) || !j[name].is_object())
    throw Error(std::string("model: no \"") + name + "\" box", ErrorKind::io);
  math::Box b{json_vector(j[name], "lower", dim), json_vector(j[name], "upper", dim)};
  for (int d = 0; d < dim; ++d)
    if (!(b.lower(d) < b.upper(d)))
      throw Error(std::string("model: ") + name +
                      " lower bound must be below the upper bound in dimension " +
                      std::to_string(d + 1),
                  ErrorKind::io);
  return b;
}

}  // namespace mimic::sdk
