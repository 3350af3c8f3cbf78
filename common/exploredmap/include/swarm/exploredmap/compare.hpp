// Leaf-by-leaf comparison of two explored maps of the same leaf size
// (groundstation map-diff): how many leaves each class pair holds, and how
// many occupied leaves of one map have an occupied leaf of the other within
// a few leaves. Pruned leaves count as the finest leaves they cover.
#pragma once

#include <octomap/OcTree.h>

#include <cstddef>
#include <limits>

namespace swarm::exploredmap {

struct MapComparison {
  double resolution_m = 0.0;
  // Finest leaves by (class in a, class in b); "unknown": not in the map.
  std::size_t occupied_both = 0;
  std::size_t occupied_a_free_b = 0;
  std::size_t occupied_a_unknown_b = 0;
  std::size_t free_a_occupied_b = 0;
  std::size_t unknown_a_occupied_b = 0;
  std::size_t free_both = 0;
  std::size_t free_a_unknown_b = 0;
  std::size_t unknown_a_free_b = 0;
  // Occupied leaves of a with an occupied leaf of b at most `near_leaves`
  // leaves away along every axis (0: the same leaf), and the other way.
  int near_leaves = 0;
  std::size_t occupied_a_near_b = 0;
  std::size_t occupied_b_near_a = 0;

  std::size_t occupied_a() const {
    return occupied_both + occupied_a_free_b + occupied_a_unknown_b;
  }
  std::size_t occupied_b() const {
    return occupied_both + free_a_occupied_b + unknown_a_occupied_b;
  }
};

struct CompareOptions {
  // Leaves along every axis within which an occupied leaf of the other map
  // counts as near (MapComparison::occupied_a_near_b).
  int near_leaves = 1;
  // m: only leaves whose centre lies above this height are counted (e.g.
  // above the ground's leaf layer); the near search sees every leaf.
  double min_z_m = -std::numeric_limits<double>::infinity();
};

// Throws std::invalid_argument when the leaf sizes differ or near_leaves < 0.
MapComparison compare_explored_maps(const octomap::OcTree& a, const octomap::OcTree& b,
                                    const CompareOptions& options);

}  // namespace swarm::exploredmap
