#include "swarm/planner/lbfgs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::planner {
namespace {

// Bracketing grows the step by this factor per probe (N&W Alg. 3.5 leaves
// the choice open; doubling is the usual one).
constexpr double kStepExpansion = 2.0;
// The zoom keeps interpolated steps this fraction of the bracket away from
// its ends so the bracket shrinks geometrically (More & Thuente 1994 use
// comparable safeguards).
constexpr double kBracketSafeguard = 0.1;
// A correction pair is kept only with s.y > this * |y|^2 (positive curvature
// well above round-off), so the inverse Hessian stays positive definite.
constexpr double kCurvatureEpsilon = 1e-12;

bool finite(double v) { return std::isfinite(v); }

}  // namespace

const char* to_string(LbfgsStatus status) {
  switch (status) {
    case LbfgsStatus::kGradientConverged:
      return "gradient converged";
    case LbfgsStatus::kDecreaseConverged:
      return "decrease converged";
    case LbfgsStatus::kMaxIterations:
      return "max iterations";
    case LbfgsStatus::kMaxEvaluations:
      return "max evaluations";
    case LbfgsStatus::kStopRequested:
      return "stop requested";
    case LbfgsStatus::kLineSearchFailed:
      return "line search failed";
    case LbfgsStatus::kNonFinite:
      return "non-finite cost";
  }
  return "unknown";
}

LbfgsSolver::LbfgsSolver(LbfgsParams params) : params_(params) {}

void LbfgsSolver::resize(Eigen::Index n) {
  const int m = std::max(1, params_.memory);
  if (x_.size() != n || s_history_.cols() != m) {
    x_.resize(n);
    gradient_.resize(n);
    direction_.resize(n);
    trial_x_.resize(n);
    trial_gradient_.resize(n);
    best_x_.resize(n);
    best_gradient_.resize(n);
    s_history_.resize(n, m);
    y_history_.resize(n, m);
    rho_.resize(m);
    alpha_.resize(m);
  }
}

LbfgsSolver::LinePoint LbfgsSolver::probe(Objective& objective, double step, LbfgsResult& result) {
  trial_x_ = x_ + step * direction_;
  LinePoint point;
  point.step = step;
  point.cost = objective.evaluate(trial_x_, trial_gradient_);
  point.slope = trial_gradient_.dot(direction_);
  ++result.evaluations;
  --evaluation_budget_left_;
  if (!finite(point.slope)) point.cost = std::numeric_limits<double>::infinity();
  return point;
}

void LbfgsSolver::keep_trial_as_best(double cost) {
  best_x_ = trial_x_;
  best_gradient_ = trial_gradient_;
  best_cost_ = cost;
  have_best_ = true;
}

void LbfgsSolver::remember_if_best(const LinePoint& p, double cost0, double slope0) {
  if (finite(p.cost) && p.cost <= cost0 + params_.armijo * p.step * slope0 &&
      (!have_best_ || p.cost < best_cost_)) {
    keep_trial_as_best(p.cost);
  }
}

bool LbfgsSolver::line_search(Objective& objective, double initial_step, double cost0,
                              double slope0, LbfgsResult& result) {
  have_best_ = false;
  auto remember = [&](const LinePoint& p) { remember_if_best(p, cost0, slope0); };
  auto accept = [&](const LinePoint& p) {
    keep_trial_as_best(p.cost);
    return true;
  };

  LinePoint previous{0.0, cost0, slope0};
  double step = initial_step;
  for (int i = 0; i < params_.max_line_search_evaluations && evaluation_budget_left_ > 0; ++i) {
    const LinePoint current = probe(objective, step, result);
    remember(current);
    if (!finite(current.cost) || current.cost > cost0 + params_.armijo * step * slope0 ||
        (i > 0 && current.cost >= previous.cost)) {
      LinePoint accepted;
      if (zoom(objective, previous, current, cost0, slope0, result, accepted)) {
        return accept(accepted);
      }
      return have_best_;
    }
    if (std::abs(current.slope) <= -params_.curvature * slope0) return accept(current);
    if (current.slope >= 0.0) {
      LinePoint accepted;
      if (zoom(objective, current, previous, cost0, slope0, result, accepted)) {
        return accept(accepted);
      }
      return have_best_;
    }
    previous = current;
    step *= kStepExpansion;
  }
  return have_best_;
}

bool LbfgsSolver::zoom(Objective& objective, LinePoint lo, LinePoint hi, double cost0,
                       double slope0, LbfgsResult& result, LinePoint& accepted) {
  for (int j = 0; j < params_.max_line_search_evaluations && evaluation_budget_left_ > 0; ++j) {
    const double left = std::min(lo.step, hi.step);
    const double right = std::max(lo.step, hi.step);
    const double width = right - left;
    if (width <= std::numeric_limits<double>::epsilon() * std::max(1.0, right)) return false;
    // Cubic through (lo, hi) values and slopes; bisection when it is not
    // defined (infinite hi, complex root).
    double step = 0.5 * (left + right);
    if (finite(hi.cost)) {
      const double d1 = lo.slope + hi.slope - 3.0 * (lo.cost - hi.cost) / (lo.step - hi.step);
      const double discriminant = d1 * d1 - lo.slope * hi.slope;
      if (discriminant >= 0.0) {
        const double d2 = std::copysign(std::sqrt(discriminant), hi.step - lo.step);
        const double denominator = hi.slope - lo.slope + 2.0 * d2;
        if (denominator != 0.0) {
          const double candidate =
              hi.step - (hi.step - lo.step) * (hi.slope + d2 - d1) / denominator;
          if (finite(candidate)) step = candidate;
        }
      }
    }
    step = std::clamp(step, left + kBracketSafeguard * width, right - kBracketSafeguard * width);

    const LinePoint current = probe(objective, step, result);
    remember_if_best(current, cost0, slope0);
    if (!finite(current.cost) || current.cost > cost0 + params_.armijo * step * slope0 ||
        current.cost >= lo.cost) {
      hi = current;
    } else {
      if (std::abs(current.slope) <= -params_.curvature * slope0) {
        accepted = current;
        return true;
      }
      if (current.slope * (hi.step - lo.step) >= 0.0) hi = lo;
      lo = current;
    }
  }
  return false;
}

LbfgsResult LbfgsSolver::minimize(Objective& objective, Eigen::VectorXd& x,
                                  const std::function<bool(int, double)>& on_iteration) {
  LbfgsResult result;
  const Eigen::Index n = x.size();
  resize(n);
  const int memory = static_cast<int>(s_history_.cols());
  x_ = x;
  double cost = objective.evaluate(x_, gradient_);
  result.evaluations = 1;
  evaluation_budget_left_ = params_.max_evaluations - 1;
  result.initial_cost = cost;
  result.cost = cost;
  if (!finite(cost) || !gradient_.allFinite()) {
    result.status = LbfgsStatus::kNonFinite;
    return result;
  }

  int stored = 0;  // correction pairs held
  int newest = -1;
  result.status = LbfgsStatus::kMaxIterations;
  for (int iteration = 0; iteration < params_.max_iterations; ++iteration) {
    result.gradient_inf_norm = gradient_.lpNorm<Eigen::Infinity>();
    if (result.gradient_inf_norm <= params_.gradient_tolerance) {
      result.status = LbfgsStatus::kGradientConverged;
      break;
    }
    // Two-loop recursion: direction = -H g.
    direction_ = -gradient_;
    for (int k = 0; k < stored; ++k) {
      const int i = (newest - k + memory) % memory;
      alpha_(i) = rho_(i) * s_history_.col(i).dot(direction_);
      direction_ -= alpha_(i) * y_history_.col(i);
    }
    if (stored > 0) {
      const double gamma =
          s_history_.col(newest).dot(y_history_.col(newest)) / y_history_.col(newest).squaredNorm();
      direction_ *= gamma;
    }
    for (int k = stored - 1; k >= 0; --k) {
      const int i = (newest - k + memory) % memory;
      const double beta = rho_(i) * y_history_.col(i).dot(direction_);
      direction_ += (alpha_(i) - beta) * s_history_.col(i);
    }
    double slope0 = gradient_.dot(direction_);
    if (!(slope0 < 0.0)) {  // lost descent to round-off: restart from steepest descent
      stored = 0;
      direction_ = -gradient_;
      slope0 = -gradient_.squaredNorm();
    }
    // First step of unit length when there is no curvature information yet.
    const double initial_step = stored == 0 ? std::min(1.0, 1.0 / direction_.norm()) : 1.0;

    if (!line_search(objective, initial_step, cost, slope0, result)) {
      result.status = evaluation_budget_left_ <= 0 ? LbfgsStatus::kMaxEvaluations
                                                   : LbfgsStatus::kLineSearchFailed;
      break;
    }
    // Correction pair from the accepted step.
    // (trial_* are free after the line search: scratch for s and y, so a
    // rejected pair never overwrites one still in use.)
    trial_x_ = best_x_ - x_;
    trial_gradient_ = best_gradient_ - gradient_;
    const double sy = trial_x_.dot(trial_gradient_);
    if (sy > kCurvatureEpsilon * trial_gradient_.squaredNorm() && sy > 0.0) {
      const int slot = (newest + 1) % memory;
      s_history_.col(slot) = trial_x_;
      y_history_.col(slot) = trial_gradient_;
      rho_(slot) = 1.0 / sy;
      newest = slot;
      stored = std::min(stored + 1, memory);
    }
    const double previous_cost = cost;
    x_ = best_x_;
    gradient_ = best_gradient_;
    cost = best_cost_;
    ++result.iterations;
    result.gradient_inf_norm = gradient_.lpNorm<Eigen::Infinity>();
    if (on_iteration && !on_iteration(result.iterations, cost)) {
      result.status = LbfgsStatus::kStopRequested;
      break;
    }
    if (previous_cost - cost <=
        params_.relative_decrease_tolerance * std::max(1.0, std::abs(cost))) {
      result.status = LbfgsStatus::kDecreaseConverged;
      break;
    }
    if (evaluation_budget_left_ <= 0) {
      result.status = LbfgsStatus::kMaxEvaluations;
      break;
    }
  }
  x = x_;
  result.cost = cost;
  return result;
}

}  // namespace swarm::planner
