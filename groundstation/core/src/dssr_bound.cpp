#include "swarm/groundstation/dssr_bound.hpp"

#include <algorithm>
#include <array>
#include <bitset>
#include <limits>
#include <optional>
#include <queue>
#include <utility>

#include "swarm/groundstation/tour_evaluation.hpp"

namespace swarm::groundstation {
namespace {

// Prize and time comparisons in dominance tolerate this round-off.
constexpr double kPrizeEpsilon = 1e-9;
constexpr double kTimeEpsilonS = 1e-9;
constexpr double kNoCompletion = -std::numeric_limits<double>::infinity();
// Label insertion attempts between two reads of the clock when a deadline
// is set: about a millisecond of work, so the deadline is kept to that [-].
constexpr std::size_t kAttemptsPerClockRead = 4096;

// What one node's surviving labels say about paths ending there: sorted by
// service start, with the best prize among labels starting no later.
struct NodeFront {
  std::vector<double> time_s;
  std::vector<double> best_prize;
};
using Fronts = std::vector<NodeFront>;

struct PassResult {
  bool complete = false;
  bool timed_out = false;  // stopped at the deadline (then incomplete)
  double best_prize = 0.0;
  std::vector<int> best_path;  // may repeat non-critical nodes; direction of the pass
  Fronts fronts;               // per node, when complete
  std::size_t labels = 0;
  std::size_t work = 0;  // label comparisons and insertions
};

// The time-reversed problem: a path home -> v_m -> ... -> v_1 -> home in it
// is the tour v_1 ... v_m of the original, read backwards. With the horizon
// H = start + deadline, a service start T_i of the original maps to
// T'_i = H - T_i - s_i, so the leg i -> j (T_j >= T_i + s_i + t_ij) becomes
// j -> i with T'_i >= T'_j + s_j + t_ij and the window [o, c] becomes
// [H - c - s, H - o - s]. Start time and deadline stay the same.
PlanningProblem reversed_problem(const PlanningProblem& p) {
  PlanningProblem r = p;
  const double horizon = p.start_time_s + p.deadline_s;
  r.travel_s = p.travel_s.transpose();
  for (int i = 1; i < p.node_count(); ++i) {
    r.open_s[i] = horizon - p.close_s[i] - p.service_s[i];
    r.close_s[i] = horizon - p.open_s[i] - p.service_s[i];
  }
  return r;
}

// What a pass needs besides its critical set.
struct PassSettings {
  double incumbent = 0.0;  // prune labels that cannot beat this prize
  std::size_t max_labels = 0;
  std::size_t max_work = 0;
  const Fronts* other = nullptr;  // completion bounds; null: reachable prizes
  // 0: exact dominance only; else at most this many labels per node, the
  // lowest-prize one evicted (a heuristic: such a pass proves nothing).
  std::size_t beam_width = 0;
  std::optional<DssrClock::time_point> deadline;
};

// One label-setting pass of the relaxation on `p` (the original or the
// reversed problem). `critical_index[v]` is node v's bit in the labels'
// visited sets, -1 for nodes outside the critical set; Bits must exceed the
// largest index. Labels that cannot beat the incumbent are pruned, with
// completion bounds from the other direction's fronts when given (the
// bounded bidirectional scheme of Righini & Salani) and from the prizes
// still reachable in time otherwise.
template <std::size_t Bits>
class LabelingPass {
 public:
  using Set = std::bitset<Bits>;
  struct Label {
    double time_s = 0.0;  // start of service at `node`
    double prize = 0.0;   // collected so far, `node` included
    Set visited;          // critical nodes on the path
    int node = 0;
    int parent = -1;  // index into the label store
    bool dominated = false;
  };
  struct Entry {
    double time_s;
    double prize;
    Set visited;
    int index;  // into store_
  };

  LabelingPass(const PlanningProblem& p, const Reachability& r,
               const std::vector<int>& critical_index, const PassSettings& settings)
      : p_(p),
        r_(r),
        critical_index_(critical_index),
        incumbent_(settings.incumbent),
        max_labels_(settings.max_labels),
        max_work_(settings.max_work),
        other_(settings.other),
        horizon_s_(p.start_time_s + p.deadline_s),
        beam_width_(settings.beam_width),
        deadline_(settings.deadline) {
    if (other_ == nullptr) prepare_reach_bounds();
  }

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
      // Only a label that can fly home directly is a complete tour.
      if (label.prize > out.best_prize + kPrizeEpsilon && label.node != 0 &&
          label.time_s + Reachability::leg_cost(p_, label.node, 0) <=
              p_.deadline_s + kScheduleToleranceS) {
        out.best_prize = label.prize;
        best_label = index;
      }
      for (int j = 1; j < n; ++j) {
        if (!r_.arc[label.node][j]) continue;
        const int bit = critical_index_[j];
        if (bit >= 0 && label.visited[static_cast<std::size_t>(bit)]) continue;
        const double start =
            std::max(p_.open_s[j], label.time_s + Reachability::leg_cost(p_, label.node, j));
        if (start > r_.latest_s[j] + kScheduleToleranceS) continue;
        const double prize = label.prize + p_.prize[j];
        if (prize + completion_bound(j, start) <= incumbent_ + kPrizeEpsilon) continue;
        Label next;
        next.time_s = start;
        next.prize = prize;
        next.visited = label.visited;
        if (bit >= 0) next.visited.set(static_cast<std::size_t>(bit));
        next.node = j;
        next.parent = index;
        const bool added = insert(next);
        const bool timed_out = deadline_.has_value() && ++attempts_ % kAttemptsPerClockRead == 0 &&
                               DssrClock::now() >= *deadline_;
        if (timed_out || (added && (store_.size() > max_labels_ || work_ > max_work_))) {
          out.timed_out = timed_out;
          out.labels = store_.size();
          out.work = work_;
          return out;  // incomplete: no valid bound
        }
      }
    }
    out.complete = true;
    out.labels = store_.size();
    out.work = work_;
    for (int l = best_label; l > 0; l = store_[l].parent) out.best_path.push_back(store_[l].node);
    std::reverse(out.best_path.begin(), out.best_path.end());
    out.fronts = fronts();
    return out;
  }

 private:
  // Optimistic prize still collectable after starting service at j at time
  // t (j's own prize excluded).
  double completion_bound(int j, double t) const {
    if (other_ != nullptr) {
      // A path of the other direction ending at j with reversed start T'
      // continues this one iff T' <= H - t - s_j; both count p_j.
      const NodeFront& f = (*other_)[j];
      const double limit = horizon_s_ - t - p_.service_s[j] + kScheduleToleranceS;
      const auto it = std::upper_bound(f.time_s.begin(), f.time_s.end(), limit);
      if (it == f.time_s.begin()) return kNoCompletion;
      return f.best_prize[static_cast<std::size_t>(it - f.time_s.begin()) - 1] - p_.prize[j];
    }
    // Every node that could still be reached in time, once: the nodes whose
    // threshold is at least t.
    const std::vector<double>& thresholds = reach_thresholds_[static_cast<std::size_t>(j)];
    const auto it = std::lower_bound(thresholds.begin(), thresholds.end(), t);
    return reach_prize_after_[static_cast<std::size_t>(j)]
                             [static_cast<std::size_t>(it - thresholds.begin())];
  }

  // For the reachable-prize completion bound: per node j, the latest
  // service starts at j from which each other node k can still be reached
  // (latest_k - min_delay(j, k)), sorted, and the prize of the nodes from
  // each position on, so that a bound costs a binary search, not a scan.
  void prepare_reach_bounds() {
    const int n = p_.node_count();
    reach_thresholds_.assign(static_cast<std::size_t>(n), {});
    reach_prize_after_.assign(static_cast<std::size_t>(n), {});
    std::vector<std::pair<double, double>> entries;
    for (int j = 1; j < n; ++j) {
      entries.clear();
      for (int k = 1; k < n; ++k) {
        if (k == j) continue;
        const double threshold = r_.latest_s[k] + kScheduleToleranceS - r_.min_delay_s(j, k);
        if (threshold > -std::numeric_limits<double>::infinity()) {
          entries.emplace_back(threshold, p_.prize[k]);
        }
      }
      std::sort(entries.begin(), entries.end());
      std::vector<double>& thresholds = reach_thresholds_[static_cast<std::size_t>(j)];
      std::vector<double>& after = reach_prize_after_[static_cast<std::size_t>(j)];
      after.assign(entries.size() + 1, 0.0);
      for (std::size_t e = entries.size(); e-- > 0;) after[e] = after[e + 1] + entries[e].second;
      for (const auto& entry : entries) thresholds.push_back(entry.first);
    }
  }

  // Adds `next` unless an existing label at its node dominates it; marks the
  // labels it dominates. Returns whether it was added. The buckets hold
  // copies of the compared fields, contiguous, because this scan is where
  // the pass spends its time.
  bool insert(const Label& next) {
    std::vector<Entry>& bucket = at_node_[next.node];
    work_ += 2 * bucket.size() + 1;
    for (const Entry& old : bucket) {
      if (old.time_s <= next.time_s + kTimeEpsilonS && old.prize >= next.prize - kPrizeEpsilon &&
          (old.visited & ~next.visited).none()) {
        return false;
      }
    }
    const int index = static_cast<int>(store_.size());
    std::size_t kept = 0;
    for (std::size_t e = 0; e < bucket.size(); ++e) {
      const Entry& old = bucket[e];
      if (next.time_s <= old.time_s + kTimeEpsilonS && next.prize >= old.prize - kPrizeEpsilon &&
          (next.visited & ~old.visited).none()) {
        store_[old.index].dominated = true;
      } else {
        bucket[kept++] = old;
      }
    }
    bucket.resize(kept);
    if (beam_width_ > 0 && bucket.size() >= beam_width_) {
      std::size_t worst = 0;
      for (std::size_t e = 1; e < bucket.size(); ++e) {
        if (bucket[e].prize < bucket[worst].prize) worst = e;
      }
      if (bucket[worst].prize >= next.prize) return false;
      store_[bucket[worst].index].dominated = true;
      bucket.erase(bucket.begin() + static_cast<std::ptrdiff_t>(worst));
    }
    store_.push_back(next);
    bucket.push_back({next.time_s, next.prize, next.visited, index});
    queue_.push({next.time_s, index});
    return true;
  }

  // The surviving labels per node as (start, best prize so far) fronts.
  // Pruned labels are missing, which keeps the fronts valid as completion
  // bounds against any incumbent at least as good as this pass's.
  Fronts fronts() const {
    Fronts out(p_.node_count());
    std::vector<std::pair<double, double>> entries;
    for (int v = 1; v < p_.node_count(); ++v) {
      entries.clear();
      for (const Entry& e : at_node_[v]) entries.emplace_back(e.time_s, e.prize);
      std::sort(entries.begin(), entries.end());
      double best = kNoCompletion;
      for (const auto& [time, prize] : entries) {
        best = std::max(best, prize);
        out[v].time_s.push_back(time);
        out[v].best_prize.push_back(best);
      }
    }
    return out;
  }

  const PlanningProblem& p_;
  const Reachability& r_;
  const std::vector<int>& critical_index_;
  const double incumbent_;
  const std::size_t max_labels_;
  const std::size_t max_work_;
  const Fronts* other_;
  const double horizon_s_;
  const std::size_t beam_width_;
  const std::optional<DssrClock::time_point> deadline_;
  std::vector<Label> store_;
  std::vector<std::vector<Entry>> at_node_;  // non-dominated labels per node
  using QueueEntry = std::pair<double, int>;
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<>> queue_;
  std::size_t work_ = 0;
  std::size_t attempts_ = 0;                            // insertion attempts, for the clock reads
  std::vector<std::vector<double>> reach_thresholds_;   // per node, ascending [s]
  std::vector<std::vector<double>> reach_prize_after_;  // per node and position [-]
};

// One pass with the narrowest bit set that holds `critical_count` nodes
// (the caller keeps it at most kDssrMaxCritical); narrow sets keep the
// dominance checks, where a pass spends its time, cheap.
PassResult run_pass(const PlanningProblem& p, const Reachability& r,
                    const std::vector<int>& critical_index, std::size_t critical_count,
                    const PassSettings& settings) {
  if (critical_count <= 64) return LabelingPass<64>(p, r, critical_index, settings).run();
  if (critical_count <= 128) return LabelingPass<128>(p, r, critical_index, settings).run();
  if (critical_count <= 256) return LabelingPass<256>(p, r, critical_index, settings).run();
  if (critical_count <= 512) return LabelingPass<512>(p, r, critical_index, settings).run();
  return LabelingPass<kDssrMaxCritical>(p, r, critical_index, settings).run();
}

// An elementary tour from a relaxed path that repeats nodes: each node kept
// at its first (or, failing that, its last) occurrence. The relaxed optimum
// is often a few repeats away from a very good tour, and a better incumbent
// prunes the following passes harder. Empty when neither is feasible.
std::vector<int> repaired_tour(const PlanningProblem& p, const std::vector<int>& path) {
  for (bool keep_first : {true, false}) {
    std::vector<char> seen(p.node_count(), 0);
    std::vector<int> tour;
    const auto keep = [&](int v) {
      if (!seen[v]) tour.push_back(v);
      seen[v] = 1;
    };
    if (keep_first) {
      for (int v : path) keep(v);
    } else {
      for (auto it = path.rbegin(); it != path.rend(); ++it) keep(*it);
      std::reverse(tour.begin(), tour.end());
    }
    if (evaluate_tour(p, tour).feasible) return tour;
  }
  return {};
}

}  // namespace

DssrOutcome dssr_upper_bound(const PlanningProblem& p, const Reachability& r,
                             const std::vector<int>& incumbent, const DssrParams& params,
                             std::optional<DssrClock::time_point> deadline) {
  DssrOutcome out;
  out.ran = true;
  const TourEvaluation inc = evaluate_tour(p, incumbent);
  out.best_tour = inc.feasible ? incumbent : std::vector<int>{};
  out.best_prize = inc.feasible ? inc.prize : 0.0;
  double total_prize = 0.0;
  for (int i = 1; i < p.node_count(); ++i) total_prize += r.reachable[i] ? p.prize[i] : 0.0;
  out.upper_bound = total_prize;
  if (out.best_prize >= total_prize - kPrizeEpsilon) {
    out.proven_optimal = true;
    out.upper_bound = out.best_prize;
    return out;
  }
  // Direction 0 is the original problem, 1 the reversed one; each pass
  // bounds its completions with the fronts of the last pass in the other
  // direction (every front is a relaxation of the elementary problem, so
  // one from a smaller critical set stays valid).
  const PlanningProblem reversed = reversed_problem(p);
  const Reachability reversed_reach = analyse_reachability(reversed);
  const std::array<const PlanningProblem*, 2> problems{&p, &reversed};
  const std::array<const Reachability*, 2> reaches{&r, &reversed_reach};
  std::array<Fronts, 2> fronts;
  std::array<bool, 2> have_fronts{false, false};
  // Critical node v has bit critical_index[v] in the labels (-1: not
  // critical), in the order the nodes joined.
  std::vector<int> critical_index(p.node_count(), -1);
  std::size_t critical_count = 0;
  std::size_t labels_used = 0;
  std::size_t work_done = 0;
  int direction = 0;
  for (int pass = 0; pass < params.max_passes; ++pass) {
    if (labels_used >= params.max_total_labels || work_done >= params.max_work) break;
    const int other = 1 - direction;
    const bool bidirectional = params.bidirectional && have_fronts[other];
    PassSettings settings;
    settings.incumbent = out.best_prize;
    settings.max_labels =
        std::min(params.max_labels_per_pass, params.max_total_labels - labels_used);
    settings.max_work = params.max_work - work_done;
    settings.other = bidirectional ? &fronts[other] : nullptr;
    settings.deadline = deadline;
    PassResult result = run_pass(*problems[direction], *reaches[direction], critical_index,
                                 critical_count, settings);
    labels_used += result.labels;
    work_done += result.work;
    out.passes = pass + 1;
    out.labels = labels_used;
    out.work = work_done;
    if (result.timed_out) out.timed_out = true;
    if (!result.complete) break;
    out.upper_bound = std::min(out.upper_bound, std::max(out.best_prize, result.best_prize));
    if (result.best_prize <= out.best_prize + kPrizeEpsilon) {
      // Nothing beats the incumbent: it is optimal.
      out.proven_optimal = true;
      out.upper_bound = out.best_prize;
      break;
    }
    std::vector<int> count(p.node_count(), 0);
    bool elementary = true;
    for (int v : result.best_path) elementary = (++count[v] == 1) && elementary;
    if (elementary) {
      std::vector<int> tour = result.best_path;
      if (direction == 1) std::reverse(tour.begin(), tour.end());
      const TourEvaluation eval = evaluate_tour(p, tour);
      if (eval.feasible) {
        out.best_tour = tour;
        out.best_prize = eval.prize;
        out.proven_optimal = true;
        out.upper_bound = eval.prize;
        break;
      }
      // Round-off between the two schedules; no node to add, so stop.
      break;
    }
    std::vector<int> path = result.best_path;
    if (direction == 1) std::reverse(path.begin(), path.end());
    const std::vector<int> repaired = repaired_tour(p, path);
    const TourEvaluation repaired_eval = evaluate_tour(p, repaired);
    if (repaired_eval.feasible && repaired_eval.prize > out.best_prize + kPrizeEpsilon) {
      out.best_tour = repaired;
      out.best_prize = repaired_eval.prize;
    }
    std::size_t repeated = 0;
    for (int v = 1; v < p.node_count(); ++v) repeated += count[v] > 1 ? 1 : 0;
    if (critical_count + repeated > kDssrMaxCritical) {
      // The labels cannot hold the grown set: the last bound stands.
      out.critical_set_full = true;
      break;
    }
    for (int v = 1; v < p.node_count(); ++v) {
      if (count[v] > 1) critical_index[v] = static_cast<int>(critical_count++);
    }
    out.critical_set_size = critical_count;
    fronts[direction] = std::move(result.fronts);
    have_fronts[direction] = true;
    if (params.bidirectional) direction = other;
  }
  const bool beam_fits = static_cast<std::size_t>(p.node_count() - 1) <= kDssrMaxCritical;
  if (!out.proven_optimal && params.beam_width > 0 && beam_fits && !out.timed_out) {
    // Elementary labels (every node critical), at most beam_width per node,
    // bounded by the last reversed fronts when there are any: a tour, not a
    // bound.
    std::vector<int> all(p.node_count(), -1);
    for (int v = 1; v < p.node_count(); ++v) all[v] = v - 1;
    PassSettings settings;
    settings.incumbent = out.best_prize;
    settings.max_labels = params.max_labels_per_pass;
    settings.max_work = params.max_work;
    settings.other = have_fronts[1] ? &fronts[1] : nullptr;
    settings.beam_width = params.beam_width;
    settings.deadline = deadline;
    const PassResult result =
        run_pass(p, r, all, static_cast<std::size_t>(p.node_count() - 1), settings);
    out.labels += result.labels;
    out.work += result.work;
    if (result.timed_out) out.timed_out = true;
    const TourEvaluation eval = evaluate_tour(p, result.best_path);
    if (result.complete && eval.feasible && eval.prize > out.best_prize + kPrizeEpsilon) {
      out.best_tour = result.best_path;
      out.best_prize = eval.prize;
    }
  }
  return out;
}

}  // namespace swarm::groundstation
