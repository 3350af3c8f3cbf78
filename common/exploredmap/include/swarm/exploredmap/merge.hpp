// Merging the swarm's explored-area maps into one (groundstation merge-maps).
//
// Each output leaf takes the largest log-odds any input gives it (clamped
// to the output's sensor model): a voxel one UAV saw occupied and others saw
// free ends up occupied, in any order of the inputs, so an obstacle seen by
// anyone stays in the merged map, and a voxel seen only free stays free.
// Inputs may
// have other resolutions than the output: a coarser (or pruned) leaf updates
// every output leaf it covers, a finer one the output leaf containing its
// centre.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "swarm/exploredmap/explored_map.hpp"

namespace swarm::exploredmap {

struct MergeStats {
  std::size_t input_maps = 0;
  std::size_t input_leaves = 0;
  std::size_t output_leaves = 0;
};

// Merges in-memory trees into a new tree with the resolution and sensor
// model of `params`.
std::unique_ptr<octomap::OcTree> merge_explored_maps(
    const std::vector<const octomap::OcTree*>& maps, const ExploredMapParams& params,
    MergeStats* stats = nullptr);

// Reads every input .bt, merges, writes `output_path` (.bt). Throws
// std::runtime_error naming the file on any read or write failure.
MergeStats merge_explored_map_files(const std::vector<std::string>& input_paths,
                                    const std::string& output_path,
                                    const ExploredMapParams& params);

}  // namespace swarm::exploredmap
