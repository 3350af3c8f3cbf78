// What the planner needs from a map: signed distance to the nearest obstacle
// surface and its gradient at a point. The planner never sees the map class;
// the agent passes the perception ESDF through EsdfDistanceField
// (esdf_distance_field.hpp), tests pass an AnalyticDistanceField.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace swarm::planner {

struct DistanceQuery {
  double distance = 0.0;                               // signed, > 0 in free space [m]
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();  // d distance / d position [-]
};

class DistanceField {
 public:
  virtual ~DistanceField() = default;
  // Must be cheap, deterministic and free of side effects: the cost function
  // calls it thousands of times per replan.
  virtual DistanceQuery query(const Eigen::Vector3d& position) const = 0;
};

// Vertical capped cylinder [m].
struct CylinderObstacle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // x, y
  double radius_m = 0.5;
  double z_min_m = 0.0;
  double z_max_m = 10.0;
};

// Axis-aligned box [m].
struct BoxObstacle {
  Eigen::Vector3d min_corner = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_corner = Eigen::Vector3d::Ones();
};

// Exact signed distance to the union of cylinders and boxes (the minimum of
// the shapes' signed distances; exact outside the obstacles, which is where
// the planner operates). With no obstacles: a large constant distance.
class AnalyticDistanceField final : public DistanceField {
 public:
  AnalyticDistanceField() = default;
  AnalyticDistanceField(std::vector<CylinderObstacle> cylinders, std::vector<BoxObstacle> boxes);

  DistanceQuery query(const Eigen::Vector3d& position) const override;

  const std::vector<CylinderObstacle>& cylinders() const { return cylinders_; }
  const std::vector<BoxObstacle>& boxes() const { return boxes_; }

 private:
  std::vector<CylinderObstacle> cylinders_;
  std::vector<BoxObstacle> boxes_;
};

}  // namespace swarm::planner
