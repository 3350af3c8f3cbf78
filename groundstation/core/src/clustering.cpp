#include "swarm/groundstation/clustering.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

namespace swarm::groundstation {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Candidate {
  double distance = 0.0;
  int member = 0;   // index into the candidate list
  int cluster = 0;  // index into the medoid list
};

// Capacity-constrained assignment: pairs are taken in increasing distance,
// each member goes to the nearest medoid that still has room. A medoid is
// at distance 0 from itself, so it always lands in its own cluster.
std::vector<int> assign(const std::vector<std::vector<double>>& d, const std::vector<int>& medoids,
                        int capacity) {
  const int m = static_cast<int>(d.size());
  std::vector<Candidate> pairs;
  pairs.reserve(static_cast<std::size_t>(m) * medoids.size());
  for (int a = 0; a < m; ++a) {
    for (int c = 0; c < static_cast<int>(medoids.size()); ++c) {
      pairs.push_back({d[a][medoids[c]], a, c});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.distance, x.member, x.cluster) < std::tie(y.distance, y.member, y.cluster);
  });
  // Medoids first, whatever ties at distance 0 say.
  std::vector<int> owner(m, -1);
  std::vector<int> size(medoids.size(), 0);
  for (int c = 0; c < static_cast<int>(medoids.size()); ++c) {
    owner[medoids[c]] = c;
    ++size[c];
  }
  for (const Candidate& pair : pairs) {
    if (owner[pair.member] >= 0 || size[pair.cluster] >= capacity) continue;
    owner[pair.member] = pair.cluster;
    ++size[pair.cluster];
  }
  return owner;
}

}  // namespace

double space_time_distance(const PlanningProblem& p, const Reachability& r, int i, int j,
                           double window_weight) {
  const double centre_i = 0.5 * (r.earliest_s[i] + r.latest_s[i]);
  const double centre_j = 0.5 * (r.earliest_s[j] + r.latest_s[j]);
  return 0.5 * (p.travel_s(i, j) + p.travel_s(j, i)) +
         window_weight * std::abs(centre_i - centre_j);
}

std::vector<std::vector<int>> cluster_pois(const PlanningProblem& p, const Reachability& r,
                                           const ClusteringParams& params) {
  std::vector<int> nodes;
  for (int i = 1; i < p.node_count(); ++i) {
    if (r.reachable[i] && p.prize[i] > 0.0) nodes.push_back(i);
  }
  const int m = static_cast<int>(nodes.size());
  if (m == 0) return {};
  const int capacity = std::max(1, params.max_cluster_pois);
  const int k = (m + capacity - 1) / capacity;
  std::vector<std::vector<double>> d(m, std::vector<double>(m, 0.0));
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) {
      d[a][b] = space_time_distance(p, r, nodes[a], nodes[b], params.window_weight);
    }
  }

  // k-medoids++ (Arthur & Vassilvitskii 2007): spread initial medoids by
  // sampling proportional to the squared distance to the nearest one.
  std::mt19937_64 rng(params.seed);
  std::vector<int> medoids{std::uniform_int_distribution<int>(0, m - 1)(rng)};
  std::vector<double> nearest(m, kInfinity);
  while (static_cast<int>(medoids.size()) < k) {
    double total = 0.0;
    for (int a = 0; a < m; ++a) {
      nearest[a] = std::min(nearest[a], d[a][medoids.back()]);
      total += nearest[a] * nearest[a];
    }
    int pick = -1;
    if (total > 0.0) {
      double target = std::uniform_real_distribution<double>(0.0, total)(rng);
      for (int a = 0; a < m && pick < 0; ++a) {
        target -= nearest[a] * nearest[a];
        if (target <= 0.0 && nearest[a] > 0.0) pick = a;
      }
    }
    if (pick < 0) {
      // All remaining points coincide with medoids: take any non-medoid.
      for (int a = 0; a < m && pick < 0; ++a) {
        if (std::find(medoids.begin(), medoids.end(), a) == medoids.end()) pick = a;
      }
    }
    medoids.push_back(pick);
  }

  std::vector<int> owner = assign(d, medoids, capacity);
  for (int round = 0; round < params.max_iterations; ++round) {
    // Each cluster's new medoid: the member with the least summed distance.
    std::vector<int> updated = medoids;
    for (int c = 0; c < k; ++c) {
      double best = kInfinity;
      for (int a = 0; a < m; ++a) {
        if (owner[a] != c) continue;
        double sum = 0.0;
        for (int b = 0; b < m; ++b) sum += owner[b] == c ? d[a][b] : 0.0;
        if (sum < best) {
          best = sum;
          updated[c] = a;
        }
      }
    }
    if (updated == medoids) break;
    medoids = updated;
    owner = assign(d, medoids, capacity);
  }

  std::vector<std::vector<int>> clusters(k);
  for (int a = 0; a < m; ++a) clusters[owner[a]].push_back(nodes[a]);
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                [](const std::vector<int>& c) { return c.empty(); }),
                 clusters.end());
  return clusters;
}

}  // namespace swarm::groundstation
