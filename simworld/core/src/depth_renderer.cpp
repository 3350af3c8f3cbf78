#include "swarm/simworld/depth_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::simworld {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Hits nearer than this along the ray are the camera's own surface.
constexpr double kMinHitDepth_m = 1e-6;
// Corners nearer than this to the camera plane cannot be projected: the
// object is then tested over the whole image.
constexpr double kProjectionNearPlane_m = 1e-3;
constexpr double kMillimetresPerMetre = 1000.0;
constexpr double kMaxDepth_mm = 65535.0;
// Division guard for rays parallel to a face or axis.
constexpr double kParallelEpsilon = 1e-12;

// Entry parameter of the ray o + t d into the slab lo <= x <= hi (one axis),
// narrowing [enter, exit]; false when the ray misses the slab.
inline bool clip_slab(double o, double d, double lo, double hi, double& enter, double& exit) {
  if (std::abs(d) < kParallelEpsilon) return o >= lo && o <= hi;
  double t0 = (lo - o) / d;
  double t1 = (hi - o) / d;
  if (t0 > t1) std::swap(t0, t1);
  enter = std::max(enter, t0);
  exit = std::min(exit, t1);
  return enter <= exit;
}

inline double cylinder_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                           const world::Cylinder& c) {
  const double ox = o.x() - c.x;
  const double oy = o.y() - c.y;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = ox * d.x() + oy * d.y();
  const double k = ox * ox + oy * oy - c.radius * c.radius;
  double enter = -kInfinity;
  double exit = kInfinity;
  if (a < kParallelEpsilon) {
    if (k > 0.0) return kInfinity;
  } else {
    const double disc = b * b - a * k;
    if (disc < 0.0) return kInfinity;
    const double root = std::sqrt(disc);
    enter = (-b - root) / a;
    exit = (-b + root) / a;
  }
  if (!clip_slab(o.z(), d.z(), c.base_z, c.top_z(), enter, exit)) return kInfinity;
  if (exit < kMinHitDepth_m) return kInfinity;
  return std::max(enter, kMinHitDepth_m);
}

// Camera beside a cylinder (outside its footprint, between its base and top
// planes): the first hit, if any, is on the side, and the line's two
// intersections lie on the same side of the camera.
inline double side_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                       const world::Cylinder& c) {
  const double ox = o.x() - c.x;
  const double oy = o.y() - c.y;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = ox * d.x() + oy * d.y();
  const double k = ox * ox + oy * oy - c.radius * c.radius;
  const double disc = b * b - a * k;
  if (disc < 0.0 || b >= 0.0) return kInfinity;  // b >= 0: moving away from the axis
  const double t = (-b - std::sqrt(disc)) / a;
  const double z = o.z() + t * d.z();
  return (z >= c.base_z && z <= c.top_z()) ? t : kInfinity;
}

inline double box_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const world::Box& b) {
  double enter = -kInfinity;
  double exit = kInfinity;
  for (int axis = 0; axis < 3; ++axis) {
    if (!clip_slab(o[axis], d[axis], b.min[axis], b.max[axis], enter, exit)) return kInfinity;
  }
  if (exit < kMinHitDepth_m) return kInfinity;
  return std::max(enter, kMinHitDepth_m);
}

inline double sphere_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Sphere& s) {
  const Eigen::Vector3d oc = o - s.center;
  const double a = d.squaredNorm();
  const double b = oc.dot(d);
  const double k = oc.squaredNorm() - s.radius * s.radius;
  const double disc = b * b - a * k;
  if (disc < 0.0) return kInfinity;
  const double root = std::sqrt(disc);
  const double exit = (-b + root) / a;
  if (exit < kMinHitDepth_m) return kInfinity;
  return std::max((-b - root) / a, kMinHitDepth_m);
}

// Pixel columns [u_lo, u_hi] of one image row whose rays can meet a vertical
// cylinder's infinite extension. The ray direction along a row is
// d(s) = row + s * axis_x with s = (u - cx) / fx; the discriminant of the
// ray-cylinder quadratic is then itself a quadratic in s, so the columns
// with a real intersection form at most two intervals. The intervals are
// padded by a pixel: the exact per-pixel test decides.
struct ColumnSpan {
  int lo;
  int hi;
};

inline int cylinder_row_spans(const Eigen::Vector3d& origin, const Eigen::Vector3d& row,
                              const Eigen::Vector3d& axis_x, const world::Cylinder& c, double fx,
                              double cx, int u0, int u1, ColumnSpan spans[2]) {
  const double ox = origin.x() - c.x;
  const double oy = origin.y() - c.y;
  const double k = ox * ox + oy * oy - c.radius * c.radius;
  if (k <= 0.0) {  // the camera is inside the footprint: every column may hit
    spans[0] = {u0, u1};
    return 1;
  }
  const double b_axis = ox * axis_x.x() + oy * axis_x.y();
  const double b_row = ox * row.x() + oy * row.y();
  const double a_axis = axis_x.x() * axis_x.x() + axis_x.y() * axis_x.y();
  const double a_cross = 2.0 * (row.x() * axis_x.x() + row.y() * axis_x.y());
  const double a_row = row.x() * row.x() + row.y() * row.y();
  // disc(s) = q2 s^2 + q1 s + q0 >= 0 where the ray line meets the cylinder.
  const double q2 = b_axis * b_axis - k * a_axis;
  const double q1 = 2.0 * b_axis * b_row - k * a_cross;
  const double q0 = b_row * b_row - k * a_row;
  auto to_column = [&](double s) { return s * fx + cx; };
  auto clamp_span = [&](double lo, double hi, ColumnSpan& out) {
    const double l = std::max(static_cast<double>(u0), std::floor(lo) - 1.0);
    const double h = std::min(static_cast<double>(u1), std::ceil(hi) + 1.0);
    if (l > h) return false;
    out = {static_cast<int>(l), static_cast<int>(h)};
    return true;
  };
  const double scale = std::abs(q2) + std::abs(q1) + std::abs(q0);
  if (std::abs(q2) <= kParallelEpsilon * scale) {
    // Linear (or constant) in s: one half-line of columns.
    if (std::abs(q1) <= kParallelEpsilon * scale) {
      if (q0 < 0.0) return 0;
      spans[0] = {u0, u1};
      return 1;
    }
    const double root = to_column(-q0 / q1);
    return q1 > 0.0 ? (clamp_span(root, u1, spans[0]) ? 1 : 0)
                    : (clamp_span(u0, root, spans[0]) ? 1 : 0);
  }
  const double disc = q1 * q1 - 4.0 * q2 * q0;
  if (disc < 0.0) {
    if (q2 < 0.0) return 0;  // negative everywhere
    spans[0] = {u0, u1};     // positive everywhere
    return 1;
  }
  const double root = std::sqrt(disc);
  double s_a = (-q1 - root) / (2.0 * q2);
  double s_b = (-q1 + root) / (2.0 * q2);
  if (s_a > s_b) std::swap(s_a, s_b);
  const double col_a = to_column(s_a);
  const double col_b = to_column(s_b);
  if (q2 < 0.0) return clamp_span(col_a, col_b, spans[0]) ? 1 : 0;
  int n = 0;
  if (clamp_span(u0, col_a, spans[n])) ++n;
  if (clamp_span(col_b, u1, spans[n])) ++n;
  if (n == 2 && spans[0].hi >= spans[1].lo) {  // padding made them touch
    spans[0].hi = spans[1].hi;
    n = 1;
  }
  return n;
}

// Depth-tests one span of a row against one object.
template <class Hit>
inline void fill_span(double* row, ColumnSpan span, double nearest_depth,
                      const Eigen::Vector3d& row_dir, const Eigen::Vector3d& axis_x, Hit hit,
                      const std::vector<double>& column_x) {
  for (int u = span.lo; u <= span.hi; ++u) {
    if (row[u] <= nearest_depth) continue;
    const double t = hit(row_dir + column_x[static_cast<std::size_t>(u)] * axis_x);
    row[u] = std::min(row[u], t);
  }
}

}  // namespace

DepthRenderer::DepthRenderer(const CameraParams& camera, const world::WorldSpec& world)
    : camera_(camera),
      cylinders_(world.cylinders),
      boxes_(world.boxes),
      ground_z_(world.ground_height_m) {
  fx_ = camera.fx_px();
  fy_ = fx_;  // square pixels
  cx_ = 0.5 * (camera.width_px - 1);
  cy_ = 0.5 * (camera.height_px - 1);
  for (int u = 0; u < camera.width_px; ++u) column_x_.push_back((u - cx_) / fx_);
  for (int v = 0; v < camera.height_px; ++v) row_y_.push_back((v - cy_) / fy_);
  depth_.resize(static_cast<std::size_t>(camera.width_px) * camera.height_px);
}

Eigen::Quaterniond DepthRenderer::optical_to_body(double pitch_rad) {
  Eigen::Matrix3d optical_axes_in_body;
  // optical x = body -y (right), optical y = body -z (down), optical z = body x.
  optical_axes_in_body << 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::Quaterniond(optical_axes_in_body));
}

bool DepthRenderer::project(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                            Candidate& out) const {
  double min_depth = kInfinity;
  double max_depth = -kInfinity;
  double u_min = kInfinity, u_max = -kInfinity, v_min = kInfinity, v_max = -kInfinity;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                            (corner & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d c = rotation_.transpose() * (p - origin_);
    min_depth = std::min(min_depth, c.z());
    max_depth = std::max(max_depth, c.z());
    if (c.z() > kProjectionNearPlane_m) {
      const double u = fx_ * c.x() / c.z() + cx_;
      const double v = fy_ * c.y() / c.z() + cy_;
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
    }
  }
  // Depth along the optical axis is linear, so the box's depths lie between
  // its corners' depths.
  if (max_depth < kMinHitDepth_m || min_depth > camera_.max_range_m) return false;
  out.nearest_depth = std::max(min_depth, 0.0);
  const int last_u = camera_.width_px - 1;
  const int last_v = camera_.height_px - 1;
  if (min_depth <= kProjectionNearPlane_m) {
    out.u0 = 0, out.u1 = last_u, out.v0 = 0, out.v1 = last_v;
    return true;
  }
  // The projection of a convex body lies inside the hull of its corners'.
  out.u0 = std::max(0, static_cast<int>(std::floor(u_min)));
  out.u1 = std::min(last_u, static_cast<int>(std::ceil(u_max)));
  out.v0 = std::max(0, static_cast<int>(std::floor(v_min)));
  out.v1 = std::min(last_v, static_cast<int>(std::ceil(v_max)));
  return out.u0 <= out.u1 && out.v0 <= out.v1;
}

void DepthRenderer::render(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                           std::span<const Sphere> spheres, SeededRandom& noise,
                           DepthImage& frame) {
  origin_ = position;
  rotation_ = orientation.normalized().toRotationMatrix();
  const int width = camera_.width_px;
  const int height = camera_.height_px;
  const Eigen::Vector3d axis_x = rotation_.col(0);
  const Eigen::Vector3d axis_y = rotation_.col(1);
  const Eigen::Vector3d axis_z = rotation_.col(2);

  // Ground plane first: it needs no culling.
  const double ground_offset = ground_z_ - origin_.z();
  for (int v = 0; v < height; ++v) {
    const double row_dz = row_y_[static_cast<std::size_t>(v)] * axis_y.z() + axis_z.z();
    double* row = depth_.data() + static_cast<std::size_t>(v) * width;
    for (int u = 0; u < width; ++u) {
      const double dz = column_x_[static_cast<std::size_t>(u)] * axis_x.z() + row_dz;
      const double t = ground_offset / dz;
      row[u] = (dz < 0.0 && t > 0.0) ? t : kInfinity;
    }
  }

  candidates_.clear();
  Candidate c{};
  for (int i = 0; i < static_cast<int>(cylinders_.size()); ++i) {
    const world::Cylinder& cyl = cylinders_[static_cast<std::size_t>(i)];
    const Eigen::Vector3d lo(cyl.x - cyl.radius, cyl.y - cyl.radius, cyl.base_z);
    const Eigen::Vector3d hi(cyl.x + cyl.radius, cyl.y + cyl.radius, cyl.top_z());
    c.shape = Shape::kCylinder;
    c.index = i;
    if (project(lo, hi, c)) candidates_.push_back(c);
  }
  for (int i = 0; i < static_cast<int>(boxes_.size()); ++i) {
    c.shape = Shape::kBox;
    c.index = i;
    if (project(boxes_[static_cast<std::size_t>(i)].min, boxes_[static_cast<std::size_t>(i)].max,
                c)) {
      candidates_.push_back(c);
    }
  }
  for (int i = 0; i < static_cast<int>(spheres.size()); ++i) {
    const Sphere& s = spheres[static_cast<std::size_t>(i)];
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(s.radius);
    c.shape = Shape::kSphere;
    c.index = i;
    if (project(s.center - r, s.center + r, c)) candidates_.push_back(c);
  }
  // Front to back: pixels already nearer than an object's nearest possible
  // depth skip its intersection test.
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
    return a.nearest_depth < b.nearest_depth;
  });

  for (const Candidate& cand : candidates_) {
    for (int v = cand.v0; v <= cand.v1; ++v) {
      const Eigen::Vector3d row_dir = row_y_[static_cast<std::size_t>(v)] * axis_y + axis_z;
      double* row = depth_.data() + static_cast<std::size_t>(v) * width;
      ColumnSpan spans[2] = {{cand.u0, cand.u1}, {0, -1}};
      int span_count = 1;
      if (cand.shape == Shape::kCylinder) {
        span_count = cylinder_row_spans(origin_, row_dir, axis_x,
                                        cylinders_[static_cast<std::size_t>(cand.index)], fx_, cx_,
                                        cand.u0, cand.u1, spans);
      }
      for (int span = 0; span < span_count; ++span) {
        switch (cand.shape) {
          case Shape::kCylinder: {
            const world::Cylinder& cyl = cylinders_[static_cast<std::size_t>(cand.index)];
            const bool beside = origin_.z() >= cyl.base_z && origin_.z() <= cyl.top_z() &&
                                (origin_.x() - cyl.x) * (origin_.x() - cyl.x) +
                                        (origin_.y() - cyl.y) * (origin_.y() - cyl.y) >
                                    cyl.radius * cyl.radius;
            if (beside) {
              fill_span(
                  row, spans[span], cand.nearest_depth, row_dir, axis_x,
                  [&](const Eigen::Vector3d& d) { return side_hit(origin_, d, cyl); }, column_x_);
            } else {
              fill_span(
                  row, spans[span], cand.nearest_depth, row_dir, axis_x,
                  [&](const Eigen::Vector3d& d) { return cylinder_hit(origin_, d, cyl); },
                  column_x_);
            }
            break;
          }
          case Shape::kBox: {
            const world::Box& box = boxes_[static_cast<std::size_t>(cand.index)];
            fill_span(
                row, spans[span], cand.nearest_depth, row_dir, axis_x,
                [&](const Eigen::Vector3d& d) { return box_hit(origin_, d, box); }, column_x_);
            break;
          }
          case Shape::kSphere: {
            const Sphere& sphere = spheres[static_cast<std::size_t>(cand.index)];
            fill_span(
                row, spans[span], cand.nearest_depth, row_dir, axis_x,
                [&](const Eigen::Vector3d& d) { return sphere_hit(origin_, d, sphere); },
                column_x_);
            break;
          }
        }
      }
    }
  }

  frame.width = width;
  frame.height = height;
  frame.fx = fx_;
  frame.fy = fy_;
  frame.cx = cx_;
  frame.cy = cy_;
  frame.camera_position = origin_;
  frame.camera_orientation = orientation.normalized();
  frame.depth_mm.resize(depth_.size());
  for (std::size_t i = 0; i < depth_.size(); ++i) {
    // A stereo matcher finds no disparity for surfaces outside its range, so
    // those stay invalid whatever the noise; noise can still push an in-range
    // value out of range (then invalid too).
    double z = depth_[i];
    bool valid = z >= camera_.min_range_m && z <= camera_.max_range_m;
    if (valid && camera_.noise_enabled) {
      z += camera_.sigma_m(z) * noise.gaussian();
      valid = z >= camera_.min_range_m && z <= camera_.max_range_m;
    }
    // z > 0 here, so adding one half and truncating rounds to nearest.
    frame.depth_mm[i] =
        valid ? static_cast<uint16_t>(std::min(kMaxDepth_mm, z * kMillimetresPerMetre + 0.5))
              : uint16_t{0};
  }
}

}  // namespace swarm::simworld
