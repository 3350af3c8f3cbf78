// Compact limited-memory BFGS (Nocedal & Wright, "Numerical Optimization",
// 2nd ed., Alg. 7.4 two-loop recursion) with a strong-Wolfe line search
// (Alg. 3.5 bracketing + Alg. 3.6 zoom with safeguarded cubic interpolation).
//
// Every accepted step satisfies the sufficient-decrease (Armijo) condition, so
// the cost decreases monotonically over iterations. All work vectors are sized
// once per problem size; an iteration does not allocate. No clock is read
// here: the caller enforces a deadline through the iteration callback.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace swarm::planner {

class Objective {
 public:
  virtual ~Objective() = default;
  // Cost at x; writes d cost / dx into `gradient` (already sized like x).
  virtual double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) = 0;
};

struct LbfgsParams {
  int memory = 8;  // correction pairs kept
  int max_iterations = 100;
  int max_evaluations = 400;                   // cost evaluations, line searches included
  double gradient_tolerance = 1e-6;            // |g|_inf below this: converged
  double relative_decrease_tolerance = 1e-10;  // (f_prev - f) / max(1, |f|) below: converged
  double armijo = 1e-4;                        // c1 (sufficient decrease)
  double curvature = 0.9;                      // c2 (strong Wolfe; 0.9 is the quasi-Newton choice)
  int max_line_search_evaluations = 20;
};

enum class LbfgsStatus {
  kGradientConverged,
  kDecreaseConverged,
  kMaxIterations,
  kMaxEvaluations,
  kStopRequested,     // the iteration callback returned false
  kLineSearchFailed,  // no step decreased the cost (x is the best point found)
  kNonFinite,         // the cost or gradient at the start was not finite
};

const char* to_string(LbfgsStatus status);

struct LbfgsResult {
  LbfgsStatus status = LbfgsStatus::kNonFinite;
  int iterations = 0;
  int evaluations = 0;
  double initial_cost = 0.0;
  double cost = 0.0;
  double gradient_inf_norm = 0.0;
};

class LbfgsSolver {
 public:
  explicit LbfgsSolver(LbfgsParams params = {});

  const LbfgsParams& params() const { return params_; }
  void set_params(const LbfgsParams& params) { params_ = params; }

  // Minimizes from x (in/out: the best point found). `on_iteration(k, cost)`
  // runs after each accepted iteration; returning false stops the solver
  // (the caller's wall-clock deadline lives there, never in the cost).
  LbfgsResult minimize(Objective& objective, Eigen::VectorXd& x,
                       const std::function<bool(int, double)>& on_iteration = {});

 private:
  struct LinePoint {
    double step = 0.0;
    double cost = 0.0;
    double slope = 0.0;  // d cost / d step = g . direction
  };
  // Evaluates at x_ + step * direction_ into trial_x_ / trial_gradient_.
  LinePoint probe(Objective& objective, double step, LbfgsResult& result);
  // Returns true with trial_* holding an accepted point.
  bool line_search(Objective& objective, double initial_step, double cost0, double slope0,
                   LbfgsResult& result);
  bool zoom(Objective& objective, LinePoint lo, LinePoint hi, double cost0, double slope0,
            LbfgsResult& result, LinePoint& accepted);
  // The line search keeps the lowest-cost probe that satisfies sufficient
  // decrease, so a search that runs out of probes still returns a
  // decreasing step; an accepted strong-Wolfe point replaces it.
  void remember_if_best(const LinePoint& p, double cost0, double slope0);
  void keep_trial_as_best(double cost);
  void resize(Eigen::Index n);

  LbfgsParams params_;
  Eigen::VectorXd x_, gradient_, direction_, trial_x_, trial_gradient_, best_x_, best_gradient_;
  Eigen::MatrixXd s_history_, y_history_;
  Eigen::VectorXd rho_, alpha_;
  double best_cost_ = 0.0;
  bool have_best_ = false;
  int evaluation_budget_left_ = 0;
};

}  // namespace swarm::planner
