// A synthetic run directory in the launcher's format (docs/logs.md) with an
// exactly known flight, for the swarm_eval_core tests: 5 UAVs in the
// paper's square (4 m edge) fly home (0, 0, 2) -> (10, 0, 2) -> home along
// straight legs, every UAV exactly on its slot (formation frame along the
// leg), one cylinder of radius 0.5 m at (5, 5), 100 Hz for 2 x 10 s.
#pragma once

#include <Eigen/Core>
#include <string>

namespace swarm::eval::testing {

struct SyntheticRun {
  std::string dir;       // the run directory
  std::string scenario;  // its scenario.yaml
  double route_end_s = 0.0;
};

// Writes everything below `dir` (created). `source_dir` is the source tree
// (for config/vehicles/hummingbird.yaml).
SyntheticRun write_synthetic_run(const std::string& dir, const std::string& source_dir);

// Slot offset of UAV id (2..5) in the formation frame: the square's corners
// at (+-2, +-2), slots in id order as the ground station assigns them.
Eigen::Vector3d synthetic_slot(int id);

}  // namespace swarm::eval::testing
