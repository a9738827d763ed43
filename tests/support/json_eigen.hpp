// Reading the vectors and matrices of a plugin's inspect() JSON in tests.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace mimic::test {

inline Eigen::VectorXd json_vector(const nlohmann::json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v(static_cast<Eigen::Index>(i)) = j[i].get<double>();
  return v;
}

/// A JSON matrix stored as its rows.
inline Eigen::MatrixXd json_matrix(const nlohmann::json& j) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()),
                    j.empty() ? 0 : static_cast<Eigen::Index>(j[0].size()));
  for (std::size_t r = 0; r < j.size(); ++r)
    m.row(static_cast<Eigen::Index>(r)) = json_vector(j[r]).transpose();
  return m;
}

}  // namespace mimic::test
