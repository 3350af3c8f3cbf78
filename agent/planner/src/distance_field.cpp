#include "swarm/planner/distance_field.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::planner {
namespace {

// Distance reported where there is no obstacle at all [m]: far beyond any
// planner clearance, finite so arithmetic stays safe.
constexpr double kNoObstacleDistance = 1e3;

// Signed distance of a 2D "box" q = (excess along a, excess along b), the
// standard composition: outside, the Euclidean norm of the positive part;
// inside, the largest (least negative) excess. Gradient in (a, b).
DistanceQuery compose(const Eigen::Vector3d& excess, const Eigen::Vector3d& direction) {
  DistanceQuery out;
  const Eigen::Vector3d positive = excess.cwiseMax(0.0);
  const double outside = positive.norm();
  if (outside > 0.0) {
    out.distance = outside;
    out.gradient = (positive / outside).cwiseProduct(direction);
  } else {
    Eigen::Index axis = 0;
    out.distance = excess.maxCoeff(&axis);
    out.gradient = Eigen::Vector3d::Zero();
    out.gradient(axis) = direction(axis);
  }
  return out;
}

DistanceQuery cylinder_distance(const CylinderObstacle& c, const Eigen::Vector3d& p) {
  const Eigen::Vector2d radial = p.head<2>() - c.center;
  const double r = radial.norm();
  // On the axis the radial direction is undefined; any unit vector is a
  // valid subgradient.
  const Eigen::Vector2d radial_unit = r > 0.0 ? Eigen::Vector2d(radial / r) : Eigen::Vector2d(1, 0);
  const double z_center = 0.5 * (c.z_min_m + c.z_max_m);
  const double z_half = 0.5 * (c.z_max_m - c.z_min_m);
  const double dz = p.z() - z_center;
  const Eigen::Vector3d excess(r - c.radius_m, std::abs(dz) - z_half, -1e30);
  // Work in (radial, vertical) and map back to xyz.
  const Eigen::Vector3d direction(1.0, dz >= 0.0 ? 1.0 : -1.0, 0.0);
  const DistanceQuery local = compose(excess, direction);
  DistanceQuery out;
  out.distance = local.distance;
  out.gradient << local.gradient(0) * radial_unit, local.gradient(1);
  return out;
}

DistanceQuery box_distance(const BoxObstacle& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d center = 0.5 * (b.min_corner + b.max_corner);
  const Eigen::Vector3d half = 0.5 * (b.max_corner - b.min_corner);
  const Eigen::Vector3d offset = p - center;
  const Eigen::Vector3d excess = offset.cwiseAbs() - half;
  const Eigen::Vector3d direction =
      offset.unaryExpr([](double v) { return v >= 0.0 ? 1.0 : -1.0; });
  return compose(excess, direction);
}

}  // namespace

AnalyticDistanceField::AnalyticDistanceField(std::vector<CylinderObstacle> cylinders,
                                             std::vector<BoxObstacle> boxes)
    : cylinders_(std::move(cylinders)), boxes_(std::move(boxes)) {}

DistanceQuery AnalyticDistanceField::query(const Eigen::Vector3d& position) const {
  DistanceQuery best;
  best.distance = kNoObstacleDistance;
  for (const auto& c : cylinders_) {
    const DistanceQuery q = cylinder_distance(c, position);
    if (q.distance < best.distance) best = q;
  }
  for (const auto& b : boxes_) {
    const DistanceQuery q = box_distance(b, position);
    if (q.distance < best.distance) best = q;
  }
  return best;
}

}  // namespace swarm::planner
