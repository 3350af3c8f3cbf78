#include "swarm/groundstation/dssr_bound.hpp"

#include <algorithm>
#include <bitset>
#include <queue>

#include "swarm/groundstation/tour_evaluation.hpp"

namespace swarm::groundstation {
namespace {

using NodeSet = std::bitset<kDssrMaxNodes>;
// Prize and time comparisons in dominance tolerate this round-off.
constexpr double kPrizeEpsilon = 1e-9;
constexpr double kTimeEpsilonS = 1e-9;

struct Label {
  double time_s = 0.0;  // start of service at `node`
  double prize = 0.0;
  NodeSet visited;  // critical nodes on the path
  int node = 0;
  int parent = -1;  // index into the label store
  bool dominated = false;
};

struct PassResult {
  bool complete = false;
  double best_prize = 0.0;
  std::vector<int> best_path;  // may repeat non-critical nodes
};

class LabelingPass {
 public:
  LabelingPass(const PlanningProblem& p, const Reachability& r, const NodeSet& critical,
               double incumbent, std::size_t max_labels)
      : p_(p), r_(r), critical_(critical), incumbent_(incumbent), max_labels_(max_labels) {}

  PassResult run() {
    const int n = p_.node_count();
    at_node_.assign(n, {});
    Label root;
    root.time_s = p_.start_time_s;
    store_.push_back(root);
    queue_.push({root.time_s, 0});
    PassResult out;
    int best_label = 0;
    while (!queue_.empty()) {
      const int index = queue_.top().second;
      queue_.pop();
      if (store_[index].dominated) continue;
      const Label label = store_[index];
      if (label.prize > out.best_prize + kPrizeEpsilon) {
        out.best_prize = label.prize;
        best_label = index;
      }
      for (int j = 1; j < n; ++j) {
        if (!r_.arc[label.node][j]) continue;
        if (critical_[j] && label.visited[j]) continue;
        const double start =
            std::max(p_.open_s[j], label.time_s + Reachability::leg_cost(p_, label.node, j));
        if (start > r_.latest_s[j] + kScheduleToleranceS) continue;
        const double prize = label.prize + p_.prize[j];
        if (prize + completion_bound(j, start) <= incumbent_ + kPrizeEpsilon) continue;
        Label next;
        next.time_s = start;
        next.prize = prize;
        next.visited = label.visited;
        if (critical_[j]) next.visited.set(j);
        next.node = j;
        next.parent = index;
        if (!insert(next)) continue;
        if (store_.size() > max_labels_) return out;  // incomplete: no valid bound
      }
    }
    out.complete = true;
    for (int l = best_label; l > 0; l = store_[l].parent) out.best_path.push_back(store_[l].node);
    std::reverse(out.best_path.begin(), out.best_path.end());
    return out;
  }

 private:
  // Optimistic prize still collectable after starting service at j at time
  // t: every node that could still be reached in time, once.
  double completion_bound(int j, double t) const {
    double sum = 0.0;
    for (int k = 1; k < p_.node_count(); ++k) {
      if (k != j && t + r_.min_delay_s(j, k) <= r_.latest_s[k] + kScheduleToleranceS) {
        sum += p_.prize[k];
      }
    }
    return sum;
  }

  // Adds `next` unless an existing label at its node dominates it; marks the
  // labels it dominates. Returns whether it was added.
  bool insert(const Label& next) {
    std::vector<int>& bucket = at_node_[next.node];
    for (int e : bucket) {
      const Label& old = store_[e];
      if (old.dominated) continue;
      if (old.time_s <= next.time_s + kTimeEpsilonS && old.prize >= next.prize - kPrizeEpsilon &&
          (old.visited & ~next.visited).none()) {
        return false;
      }
    }
    std::size_t kept = 0;
    for (int e : bucket) {
      Label& old = store_[e];
      if (old.dominated) continue;
      if (next.time_s <= old.time_s + kTimeEpsilonS && next.prize >= old.prize - kPrizeEpsilon &&
          (next.visited & ~old.visited).none()) {
        old.dominated = true;
      } else {
        bucket[kept++] = e;
      }
    }
    bucket.resize(kept);
    const int index = static_cast<int>(store_.size());
    store_.push_back(next);
    bucket.push_back(index);
    queue_.push({next.time_s, index});
    return true;
  }

  const PlanningProblem& p_;
  const Reachability& r_;
  const NodeSet critical_;
  const double incumbent_;
  const std::size_t max_labels_;
  std::vector<Label> store_;
  std::vector<std::vector<int>> at_node_;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
};

}  // namespace

DssrOutcome dssr_upper_bound(const PlanningProblem& p, const Reachability& r,
                             const std::vector<int>& incumbent, const DssrParams& params) {
  DssrOutcome out;
  if (p.node_count() > kDssrMaxNodes) return out;
  out.ran = true;
  const TourEvaluation inc = evaluate_tour(p, incumbent);
  out.best_tour = inc.feasible ? incumbent : std::vector<int>{};
  out.best_prize = inc.feasible ? inc.prize : 0.0;
  double total_prize = 0.0;
  for (int i = 1; i < p.node_count(); ++i) total_prize += r.reachable[i] ? p.prize[i] : 0.0;
  out.upper_bound = total_prize;
  NodeSet critical;
  for (int pass = 0; pass < params.max_passes; ++pass) {
    LabelingPass labeling(p, r, critical, out.best_prize, params.max_labels_per_pass);
    const PassResult result = labeling.run();
    out.passes = pass + 1;
    if (!result.complete) break;
    out.upper_bound = std::min(out.upper_bound, std::max(out.best_prize, result.best_prize));
    std::vector<int> count(p.node_count(), 0);
    bool elementary = true;
    for (int v : result.best_path) elementary = (++count[v] == 1) && elementary;
    if (result.best_prize <= out.best_prize + kPrizeEpsilon) {
      // Nothing beats the incumbent: it is optimal.
      out.proven_optimal = true;
      out.upper_bound = out.best_prize;
      break;
    }
    if (elementary) {
      const TourEvaluation eval = evaluate_tour(p, result.best_path);
      if (eval.feasible) {
        out.best_tour = result.best_path;
        out.best_prize = eval.prize;
        out.proven_optimal = true;
        out.upper_bound = eval.prize;
        break;
      }
    }
    for (int v = 1; v < p.node_count(); ++v) {
      if (count[v] > 1) critical.set(v);
    }
    out.critical_set_size = critical.count();
  }
  return out;
}

}  // namespace swarm::groundstation
