#include "swarm/formation/laplacian_similarity.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace swarm::formation {
namespace {

// Below this distance (m) two UAVs are treated as coincident: the edge weight
// is zero and the edge carries no gradient. 1e-12 m is far below any physical
// separation yet well above the rounding noise of metre-scale coordinates.
constexpr double kCoincidentDistanceM = 1e-12;

void fill_distances(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                    Eigen::MatrixXd& distance) {
  const Eigen::Index n = positions.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    distance(i, i) = 0.0;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double d = (positions.col(i) - positions.col(j)).norm();
      distance(i, j) = d;
      distance(j, i) = d;
    }
  }
}

}  // namespace

Eigen::MatrixXd normalized_laplacian(const Eigen::Ref<const Eigen::Matrix3Xd>& positions) {
  const Eigen::Index n = positions.cols();
  if (n < 2) throw std::invalid_argument("normalized_laplacian: needs at least 2 positions");
  Eigen::MatrixXd distance(n, n);
  fill_distances(positions, distance);
  const Eigen::VectorXd degree = distance.rowwise().sum();
  Eigen::MatrixXd laplacian = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (i != j) laplacian(i, j) = -distance(i, j) / std::sqrt(degree(i) * degree(j));
    }
  }
  return laplacian;
}

LaplacianSimilarity::LaplacianSimilarity(
    const Eigen::Ref<const Eigen::Matrix3Xd>& desired_positions) {
  const Eigen::Index n = desired_positions.cols();
  if (n < 2) {
    throw std::invalid_argument(
        "LaplacianSimilarity: the desired formation needs at least 2 UAVs, got " +
        std::to_string(n));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      if ((desired_positions.col(i) - desired_positions.col(j)).norm() <= kCoincidentDistanceM) {
        throw std::invalid_argument("LaplacianSimilarity: desired positions " + std::to_string(i) +
                                    " and " + std::to_string(j) + " coincide");
      }
    }
  }
  desired_laplacian_ = normalized_laplacian(desired_positions);
  distance_.resize(n, n);
  inv_sqrt_degree_.resize(n);
  error_.resize(n, n);
  degree_term_.resize(n);
}

double LaplacianSimilarity::evaluate(const Eigen::Ref<const Eigen::Matrix3Xd>& positions) {
  const Eigen::Index n = size();
  fill_distances(positions, distance_);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double degree = distance_.row(i).sum();
    if (!(degree > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    inv_sqrt_degree_(i) = 1.0 / std::sqrt(degree);
  }
  // The diagonals of L and L_des are both 1, so only off-diagonal entries
  // contribute to the Frobenius norm.
  double f = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    error_(i, i) = 0.0;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double l_ij = -distance_(i, j) * inv_sqrt_degree_(i) * inv_sqrt_degree_(j);
      const double e = l_ij - desired_laplacian_(i, j);
      error_(i, j) = e;
      error_(j, i) = e;
      f += 2.0 * e * e;
    }
  }
  return f;
}

double LaplacianSimilarity::value(const Eigen::Ref<const Eigen::Matrix3Xd>& positions) {
  if (positions.cols() != size()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return evaluate(positions);
}

// Derivation (s_i = d_i^-1/2, L_ij = -A_ij s_i s_j for i != j, E = L - L_des):
//   df = 2 sum_{i!=j} E_ij dL_ij
//      = -2 sum_{i!=j} E_ij s_i s_j dA_ij  +  2 sum_i beta_i dd_i,
//   with ds_i = -s_i^3 dd_i / 2, dd_i = sum_k dA_ik and
//   beta_i = s_i^3 sum_j E_ij A_ij s_j.
// Collecting the coefficient of each unordered edge {i, j}:
//   df = sum_{i<j} w_ij dA_ij,  w_ij = -4 E_ij s_i s_j + 2 (beta_i + beta_j),
// and dA_ij/dp_i = (p_i - p_j) / A_ij = -dA_ij/dp_j.
double LaplacianSimilarity::value_and_gradient(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                                               Eigen::Ref<Eigen::Matrix3Xd> gradient) {
  const Eigen::Index n = size();
  if (positions.cols() != n || gradient.cols() != n) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  gradient.setZero();
  const double f = evaluate(positions);
  if (std::isnan(f)) return f;
  for (Eigen::Index i = 0; i < n; ++i) {
    double sum = 0.0;
    for (Eigen::Index j = 0; j < n; ++j)
      sum += error_(i, j) * distance_(i, j) * inv_sqrt_degree_(j);
    const double s = inv_sqrt_degree_(i);
    degree_term_(i) = s * s * s * sum;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double a = distance_(i, j);
      if (a <= kCoincidentDistanceM) continue;
      const double w = -4.0 * error_(i, j) * inv_sqrt_degree_(i) * inv_sqrt_degree_(j) +
                       2.0 * (degree_term_(i) + degree_term_(j));
      const Eigen::Vector3d edge_gradient = (w / a) * (positions.col(i) - positions.col(j));
      gradient.col(i) += edge_gradient;
      gradient.col(j) -= edge_gradient;
    }
  }
  return f;
}

}  // namespace swarm::formation
