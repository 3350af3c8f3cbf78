// Space-time clustering of POIs for the hierarchical planner: seeded
// k-medoids with a capacity per cluster, so that each cluster is a
// sub-problem small enough for the exact MILP.
//
// Dissimilarity of POIs i and j (in seconds):
//   d(i, j) = (t_ij + t_ji) / 2 + w * |c_i - c_j|
// where t is the flight time and c the centre of the tightened service
// window [earliest, latest] (Reachability). With w = 0 the clusters are
// purely spatial; with w > 0 POIs that are close but open at very different
// times fall into different clusters, which is what a tour through the
// clusters in time order needs.
#pragma once

#include <cstdint>
#include <vector>

#include "swarm/groundstation/planning_problem.hpp"
#include "swarm/groundstation/reachability.hpp"

namespace swarm::groundstation {

struct ClusteringParams {
  int max_cluster_pois = 25;   // capacity of a cluster (sub-problem size) [-]
  double window_weight = 1.0;  // w: weight of the window-centre distance [-]
  int max_iterations = 50;     // k-medoids assignment/update rounds [-]
  std::uint64_t seed = 1;      // seeds the k-medoids++ initialisation
};

// d(i, j) above.
double space_time_distance(const PlanningProblem& problem, const Reachability& reach, int i, int j,
                           double window_weight);

// Partitions the POIs that can be on a feasible tour and carry a positive
// prize into ceil(m / max_cluster_pois) clusters of at most max_cluster_pois
// node indices each (no cluster is empty; every such POI is in exactly one).
// Deterministic for a given seed.
std::vector<std::vector<int>> cluster_pois(const PlanningProblem& problem,
                                           const Reachability& reach,
                                           const ClusteringParams& params);

}  // namespace swarm::groundstation
