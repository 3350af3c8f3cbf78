#include "swarm/bspline/segment_basis.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::bspline {
namespace {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double result = 1.0;
  for (int i = 1; i <= k; ++i) result = result * (n - k + i) / i;
  return result;
}

double factorial(int n) {
  double result = 1.0;
  for (int i = 2; i <= n; ++i) result *= i;
  return result;
}

}  // namespace

SegmentBasis::SegmentBasis(int degree) : degree_(degree) {
  if (degree < kMinDegree || degree > kMaxDegree) {
    throw std::invalid_argument("B-spline degree must be in [" + std::to_string(kMinDegree) + ", " +
                                std::to_string(kMaxDegree) + "], got " + std::to_string(degree));
  }
  // Qin (2000), Eq. (7) with order k = p + 1:
  //   m_ij = C(p, i) / p! * sum_{s=j}^{p} (-1)^(s-j) C(p+1, s-j) (p-s)^(p-i)
  const int p = degree;
  matrix_.setZero(p + 1, p + 1);
  for (int i = 0; i <= p; ++i) {
    for (int j = 0; j <= p; ++j) {
      double sum = 0.0;
      for (int s = j; s <= p; ++s) {
        const double sign = ((s - j) % 2 == 0) ? 1.0 : -1.0;
        // 0^0 = 1 by convention (the constant term of the last basis piece).
        const double power = (p - i == 0) ? 1.0 : std::pow(static_cast<double>(p - s), p - i);
        sum += sign * binomial(p + 1, s - j) * power;
      }
      matrix_(i, j) = binomial(p, i) / factorial(p) * sum;
    }
  }
}

BasisWeights SegmentBasis::weights(double s, int order, double knot_interval_s) const {
  const int p = degree_;
  BasisWeights power_row = BasisWeights::Zero(p + 1);
  if (order <= p) {
    // d^order/ds^order s^k = k!/(k-order)! s^(k-order); the chain rule adds
    // dt^-order.
    const double time_scale = std::pow(knot_interval_s, -order);
    double s_power = 1.0;
    for (int k = order; k <= p; ++k) {
      power_row(k) = factorial(k) / factorial(k - order) * s_power * time_scale;
      s_power *= s;
    }
  }
  return matrix_.transpose() * power_row;
}

}  // namespace swarm::bspline
