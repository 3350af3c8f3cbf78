#include "swarm/exploredmap/merge.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::exploredmap {

std::unique_ptr<octomap::OcTree> merge_explored_maps(
    const std::vector<const octomap::OcTree*>& maps, const ExploredMapParams& params,
    MergeStats* stats) {
  params.validate();
  auto merged = std::make_unique<octomap::OcTree>(params.resolution_m);
  apply_sensor_model(params, *merged);
  const double out_res = merged->getResolution();
  MergeStats local;
  // Inner nodes are updated once at the end; search() descends to the
  // leaves meanwhile, so it sees what was set.
  constexpr bool kLazyEval = true;
  for (const octomap::OcTree* map : maps) {
    if (map == nullptr) continue;
    ++local.input_maps;
    for (auto it = map->begin_leafs(), end = map->end_leafs(); it != end; ++it) {
      ++local.input_leaves;
      const float log_odds = it->getLogOdds();
      const double size = it.getSize();
      const octomap::point3d center = it.getCoordinate();
      // Output leaves covered by this leaf, along each axis (at least one).
      const int n = std::max(1, static_cast<int>(std::lround(size / out_res)));
      const double first = -0.5 * size + 0.5 * size / n;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          for (int k = 0; k < n; ++k) {
            const double step = size / n;
            const octomap::point3d p(center.x() + first + i * step, center.y() + first + j * step,
                                     center.z() + first + k * step);
            // The most occupied evidence wins, whatever the order of the
            // maps: summing clamped values would let two free maps read
            // before an occupied one keep it occupied, and after it erase it.
            const octomap::OcTreeNode* known = merged->search(p);
            const float value = known ? std::max(known->getLogOdds(), log_odds) : log_odds;
            merged->setNodeValue(p, value, kLazyEval);
          }
        }
      }
    }
  }
  merged->updateInnerOccupancy();
  merged->prune();
  local.output_leaves = merged->getNumLeafNodes();
  if (stats != nullptr) *stats = local;
  return merged;
}

MergeStats merge_explored_map_files(const std::vector<std::string>& input_paths,
                                    const std::string& output_path,
                                    const ExploredMapParams& params) {
  std::vector<std::unique_ptr<octomap::OcTree>> trees;
  std::vector<const octomap::OcTree*> views;
  for (const std::string& path : input_paths) {
    trees.push_back(read_explored_map(path));
    views.push_back(trees.back().get());
  }
  MergeStats stats;
  std::unique_ptr<octomap::OcTree> merged = merge_explored_maps(views, params, &stats);
  std::string error;
  if (!write_explored_map(*merged, output_path, &error)) throw std::runtime_error(error);
  return stats;
}

}  // namespace swarm::exploredmap
