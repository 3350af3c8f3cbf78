#include "synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::perception::test {

DepthImage CameraModel::blank() const {
  DepthImage image;
  image.width = width;
  image.height = height;
  image.fx = 0.5 * width / std::tan(0.5 * horizontal_fov_rad);
  image.fy = image.fx;
  image.cx = 0.5 * (width - 1);
  image.cy = 0.5 * (height - 1);
  image.depth_mm.assign(static_cast<std::size_t>(width) * height, 0);
  return image;
}

Scene::Scene(std::vector<Cylinder> cylinders, bool ground)
    : cylinders_(std::move(cylinders)), ground_(ground) {}

Scene Scene::random(std::uint64_t seed, int count, const Eigen::Vector2d& lo,
                    const Eigen::Vector2d& hi, const std::vector<Eigen::Vector3d>& clear,
                    double keep_clear, bool ground) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), ur(0.5, 0.8);
  std::vector<Cylinder> cylinders;
  int attempts = 0;
  while (static_cast<int>(cylinders.size()) < count && attempts++ < 100000) {
    const Cylinder c{{ux(rng), uy(rng)}, ur(rng), 0.0, 6.0};
    bool ok = true;
    for (const Eigen::Vector3d& p : clear) {
      if ((p.head<2>() - c.center).norm() < c.radius + keep_clear) ok = false;
    }
    for (const Cylinder& other : cylinders) {
      if ((other.center - c.center).norm() < other.radius + c.radius + 0.5) ok = false;
    }
    if (ok) cylinders.push_back(c);
  }
  return Scene(std::move(cylinders), ground);
}

std::optional<double> Scene::first_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  double best = std::numeric_limits<double>::infinity();
  if (ground_ && d.z() < 0.0 && o.z() > 0.0) best = -o.z() / d.z();
  for (const Cylinder& c : cylinders_) {
    // Side: |o_xy + t d_xy - c|^2 = r^2.
    const Eigen::Vector2d m = o.head<2>() - c.center;
    const Eigen::Vector2d dxy = d.head<2>();
    const double a = dxy.squaredNorm();
    const double b = 2.0 * m.dot(dxy);
    const double cc = m.squaredNorm() - c.radius * c.radius;
    if (a > 0.0) {
      const double disc = b * b - 4 * a * cc;
      if (disc >= 0.0) {
        const double t = (-b - std::sqrt(disc)) / (2 * a);
        const double z = o.z() + t * d.z();
        if (t > 0.0 && t < best && z >= c.z_min && z <= c.z_max) best = t;
      }
    }
    // Caps.
    for (const double zc : {c.z_min, c.z_max}) {
      if (d.z() == 0.0) continue;
      const double t = (zc - o.z()) / d.z();
      if (t > 0.0 && t < best && (o.head<2>() + t * dxy - c.center).norm() <= c.radius) best = t;
    }
  }
  if (!std::isfinite(best)) return std::nullopt;
  return best;
}

Eigen::Vector3d Scene::nearest_surface_point(const Eigen::Vector3d& p) const {
  Eigen::Vector3d best_point(p.x(), p.y(), 0.0);
  double best = ground_ ? std::abs(p.z()) : std::numeric_limits<double>::infinity();
  for (const Cylinder& c : cylinders_) {
    const Eigen::Vector2d rel = p.head<2>() - c.center;
    const double rho = rel.norm();
    Eigen::Vector3d q;
    q.head<2>() = rho > c.radius ? Eigen::Vector2d(c.center + rel * (c.radius / rho)) : p.head<2>();
    q.z() = std::clamp(p.z(), c.z_min, c.z_max);
    const double d = (p - q).norm();
    if (d < best) {
      best = d;
      best_point = q;
    }
  }
  return best_point;
}

double Scene::distance(const Eigen::Vector3d& p) const {
  return (p - nearest_surface_point(p)).norm();
}

bool Scene::inside_obstacle(const Eigen::Vector3d& p) const {
  if (ground_ && p.z() < 0.0) return true;
  for (const Cylinder& c : cylinders_) {
    if ((p.head<2>() - c.center).norm() < c.radius && p.z() > c.z_min && p.z() < c.z_max)
      return true;
  }
  return false;
}

DepthImage Scene::render(const CameraModel& camera, const Eigen::Vector3d& position,
                         const Eigen::Quaterniond& orientation) const {
  DepthImage image = camera.blank();
  image.camera_position = position;
  image.camera_orientation = orientation;
  const Eigen::Matrix3d r = orientation.toRotationMatrix();
  // Only cylinders that can be within max depth along some pixel ray (a ray
  // is at most kMaxRayStretch times longer than its depth for FOVs < 120 deg).
  constexpr double kMaxRayStretch = 2.5;
  std::vector<Cylinder> near;
  for (const Cylinder& c : cylinders_) {
    if ((c.center - position.head<2>()).norm() < camera.max_depth_m * kMaxRayStretch + c.radius) {
      near.push_back(c);
    }
  }
  const Scene culled(std::move(near), ground_);
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      // Direction with unit optical z, so the hit parameter is the depth.
      const Eigen::Vector3d ray =
          r * Eigen::Vector3d((u - image.cx) / image.fx, (v - image.cy) / image.fy, 1.0);
      const std::optional<double> t = culled.first_hit(position, ray);
      if (!t || *t > camera.max_depth_m) continue;
      image.depth_mm[static_cast<std::size_t>(v) * image.width + u] =
          static_cast<std::uint16_t>(std::lround(*t / kMetresPerDepthUnit));
    }
  }
  return image;
}

Eigen::Quaterniond camera_orientation_for_yaw(double yaw_rad, double pitch_down_rad) {
  const Eigen::Quaterniond body(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(pitch_down_rad, Eigen::Vector3d::UnitY()));
  return body * optical_to_body_forward();
}

}  // namespace swarm::perception::test
