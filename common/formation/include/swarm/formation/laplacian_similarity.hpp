// Formation similarity of the paper's Eq. (1): f = ||L - L_des||_F^2, where L
// is the symmetric normalized Laplacian L = I - D^-1/2 A D^-1/2 of the
// complete graph over the UAVs.
//
// Edge weights. The paper (Sec. III-B) weights every edge by the Euclidean
// distance A_ij = ||p_i - p_j||; Quan et al. (2022, "Distributed swarm
// trajectory optimization for formation flight in dense environments") use the
// squared distance ||p_i - p_j||^2. We follow the paper. Both weightings are
// invariant to translation and rotation (they depend on distances only) and,
// through the degree normalization, to uniform scaling. The Euclidean weight
// grows linearly rather than quadratically with spread, so the metric and its
// gradient stay better balanced between near and far neighbours; the price is
// a gradient that is undefined when two UAVs coincide (handled below).
//
// Cost of a call: O(N^2) time, no heap allocation (all work matrices are sized
// in the constructor). The local planner evaluates this thousands of times per
// replan. An instance is not thread-safe: give each thread its own copy.
#pragma once

#include <Eigen/Core>

namespace swarm::formation {

// Symmetric normalized Laplacian of the complete Euclidean-distance graph over
// the columns of `positions` (3 x N, N >= 2). Allocates; meant for set-up and
// tests. Returns an N x N matrix.
Eigen::MatrixXd normalized_laplacian(const Eigen::Ref<const Eigen::Matrix3Xd>& positions);

class LaplacianSimilarity {
 public:
  // `desired_positions` (3 x N, N >= 2) is any instance of the desired shape
  // (e.g. the slot offsets). Throws std::invalid_argument if N < 2 or if two
  // desired positions coincide (then the desired Laplacian is not defined).
  explicit LaplacianSimilarity(const Eigen::Ref<const Eigen::Matrix3Xd>& desired_positions);

  int size() const { return static_cast<int>(desired_laplacian_.rows()); }
  const Eigen::MatrixXd& desired_laplacian() const { return desired_laplacian_; }

  // f for the current positions (3 x size()). Positions that coincide
  // contribute a zero-weight edge; if every other UAV coincides with one UAV
  // its degree is zero and f is returned as NaN (the metric is undefined).
  double value(const Eigen::Ref<const Eigen::Matrix3Xd>& positions);

  // f and its gradient df/dp_i in column i of `gradient` (3 x size()).
  // Where two UAVs coincide the distance is not differentiable; that edge
  // contributes no gradient (a subgradient of the distance, 0, is used).
  double value_and_gradient(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                            Eigen::Ref<Eigen::Matrix3Xd> gradient);

 private:
  // Fills distance_, inv_sqrt_degree_ and error_ (L - L_des) for `positions`;
  // returns f, or NaN if a degree is zero.
  double evaluate(const Eigen::Ref<const Eigen::Matrix3Xd>& positions);

  Eigen::MatrixXd desired_laplacian_;
  // Work matrices, sized once in the constructor so that calls do not allocate.
  Eigen::MatrixXd distance_;         // A_ij = ||p_i - p_j||
  Eigen::VectorXd inv_sqrt_degree_;  // s_i = d_i^-1/2, d_i = sum_j A_ij
  Eigen::MatrixXd error_;            // E = L - L_des (off-diagonal; diagonal is 0)
  Eigen::VectorXd degree_term_;      // beta_i = s_i^3 sum_j E_ij A_ij s_j
};

}  // namespace swarm::formation
