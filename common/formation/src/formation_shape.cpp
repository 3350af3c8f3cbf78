#include "swarm/formation/formation_shape.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace swarm::formation {
namespace {

// Relative tolerance of the centroid rule for custom offsets and of the
// coincident-slot check (in units of the edge length).
constexpr double kCentroidTolerance = 1e-6;
constexpr double kMinSlotSeparation = 1e-3;

void require(bool condition, const std::string& message) {
  if (!condition) throw ConfigError("formation: " + message);
}

// Vertices of a regular m-gon of edge e in the x-y plane at height z, rotated
// so that one edge faces the heading (+x) squarely.
void add_polygon(Eigen::Matrix3Xd& out, int first_column, int m, double edge, double z) {
  const double radius = edge / (2.0 * std::sin(std::numbers::pi / m));
  for (int k = 0; k < m; ++k) {
    const double angle = std::numbers::pi / m + 2.0 * std::numbers::pi * k / m;
    out.col(first_column + k) =
        Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), z);
  }
}

}  // namespace

void FormationSpec::load(const ConfigNode& node) {
  node.read_enum(
      "shape", shape,
      std::map<std::string, FormationShape>{{"polygon", FormationShape::kPolygon},
                                            {"line", FormationShape::kLine},
                                            {"wedge", FormationShape::kWedge},
                                            {"tetrahedron", FormationShape::kTetrahedron},
                                            {"prism", FormationShape::kPrism},
                                            {"custom", FormationShape::kCustom}});
  node.read("uav_count", uav_count, Bounds<int>{2, 64});
  node.read("edge_length_m", edge_length_m, Bounds<double>{0.1, 1000.0});
  node.read("wedge_half_angle_rad", wedge_half_angle_rad, Bounds<double>{0.05, 1.52});
  if (node.has("custom_offsets")) {
    custom_offsets.clear();
    for (const ConfigNode& slot : node.child_list("custom_offsets")) {
      Eigen::Vector3d offset = Eigen::Vector3d::Zero();
      slot.require("offset", offset, Bounds<double>{-1000.0, 1000.0});
      slot.reject_unknown_keys();
      custom_offsets.push_back(offset);
    }
  }
  node.reject_unknown_keys();
  validate();
}

void FormationSpec::validate() const {
  const int n = uav_count;
  require(n >= 2 && n <= 64, "uav_count must be in [2, 64], got " + std::to_string(n));
  require(edge_length_m > 0.0, "edge_length_m must be > 0");
  switch (shape) {
    case FormationShape::kPolygon:
      require(n >= 4, "a polygon around the central UAV needs at least 4 UAVs (3 vertices), got " +
                          std::to_string(n));
      break;
    case FormationShape::kLine:
      require(n % 2 == 1,
              "a line needs an odd uav_count so that the central UAV is its middle slot, got " +
                  std::to_string(n));
      break;
    case FormationShape::kWedge:
      require(n >= 3, "a wedge needs at least 3 UAVs");
      require(wedge_half_angle_rad > 0.0 && wedge_half_angle_rad < std::numbers::pi / 2.0,
              "wedge_half_angle_rad must be in (0, pi/2)");
      break;
    case FormationShape::kTetrahedron:
      require(n == 5,
              "a tetrahedron has 4 vertices plus the central UAV: uav_count must be 5, got " +
                  std::to_string(n));
      break;
    case FormationShape::kPrism:
      require(n % 2 == 1 && n >= 7,
              "a prism has two m-gons (m >= 3) plus the central UAV: uav_count must be odd "
              "and >= 7, got " +
                  std::to_string(n));
      break;
    case FormationShape::kCustom: {
      require(static_cast<int>(custom_offsets.size()) == n,
              "custom_offsets has " + std::to_string(custom_offsets.size()) +
                  " entries but uav_count is " + std::to_string(n));
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const auto& o : custom_offsets) centroid += o;
      centroid /= n;
      require((centroid - custom_offsets[0]).norm() <=
                  kCentroidTolerance * (1.0 + custom_offsets[0].norm()),
              "custom offset of slot 0 (the central UAV) must be the centroid of all offsets (the "
              "paper puts the "
              "central UAV at the geometric centre)");
      for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
          require(
              (custom_offsets[i] - custom_offsets[j]).norm() >= kMinSlotSeparation,
              "custom offsets " + std::to_string(i) + " and " + std::to_string(j) + " coincide");
        }
      }
      break;
    }
  }
}

Eigen::Matrix3Xd formation_offsets(const FormationSpec& spec) {
  spec.validate();
  const int n = spec.uav_count;
  const double e = spec.edge_length_m;
  Eigen::Matrix3Xd out = Eigen::Matrix3Xd::Zero(3, n);
  switch (spec.shape) {
    case FormationShape::kPolygon:
      add_polygon(out, 1, n - 1, e, 0.0);
      break;
    case FormationShape::kLine:
      // Slots 1, 2 at +-e, slots 3, 4 at +-2e, ...: symmetric about the centre.
      for (int i = 1; i < n; ++i) {
        const int rank = (i + 1) / 2;
        out.col(i) = Eigen::Vector3d(0.0, (i % 2 == 1 ? 1.0 : -1.0) * rank * e, 0.0);
      }
      break;
    case FormationShape::kWedge: {
      // The other UAVs on a V whose apex leads (an apex UAV if their number is
      // odd), k * e along each arm; then shifted so that their centroid, and
      // hence the centroid of all slots, is the central UAV at the origin.
      const int others = n - 1;
      const bool apex = others % 2 == 1;
      int column = 1;
      if (apex) out.col(column++) = Eigen::Vector3d::Zero();
      const Eigen::Vector2d left(-std::cos(spec.wedge_half_angle_rad),
                                 std::sin(spec.wedge_half_angle_rad));
      for (int k = 1; column < n; ++k) {
        out.col(column++) = Eigen::Vector3d(k * e * left.x(), k * e * left.y(), 0.0);
        out.col(column++) = Eigen::Vector3d(k * e * left.x(), -k * e * left.y(), 0.0);
      }
      const Eigen::Vector3d centroid = out.rightCols(others).rowwise().mean();
      out.rightCols(others).colwise() -= centroid;
      break;
    }
    case FormationShape::kTetrahedron: {
      // Circumradius R = e sqrt(6)/4; apex at +R, base triangle (circumradius
      // e/sqrt(3)) at -R/3, so the centroid is the origin.
      const double circumradius = e * std::sqrt(6.0) / 4.0;
      out.col(1) = Eigen::Vector3d(0.0, 0.0, circumradius);
      const double base_radius = e / std::sqrt(3.0);
      for (int k = 0; k < 3; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / 3.0;
        out.col(2 + k) = Eigen::Vector3d(base_radius * std::cos(angle),
                                         base_radius * std::sin(angle), -circumradius / 3.0);
      }
      break;
    }
    case FormationShape::kPrism: {
      const int m = (n - 1) / 2;
      add_polygon(out, 1, m, e, 0.5 * e);
      add_polygon(out, 1 + m, m, e, -0.5 * e);
      break;
    }
    case FormationShape::kCustom:
      for (int i = 0; i < n; ++i)
        out.col(i) = e * (spec.custom_offsets[i] - spec.custom_offsets[0]);
      break;
  }
  return out;
}

std::map<uint16_t, Eigen::Vector3d> assign_formation_slots(const std::vector<uint16_t>& ids,
                                                           uint16_t central_id,
                                                           const Eigen::Matrix3Xd& offsets) {
  require(static_cast<Eigen::Index>(ids.size()) == offsets.cols(),
          std::to_string(ids.size()) + " UAVs for " + std::to_string(offsets.cols()) + " slots");
  require(std::find(ids.begin(), ids.end(), central_id) != ids.end(),
          "the central UAV " + std::to_string(central_id) + " is not in the swarm");
  std::vector<uint16_t> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  std::map<uint16_t, Eigen::Vector3d> out;
  out[central_id] = offsets.col(0);
  Eigen::Index slot = 1;
  for (uint16_t id : sorted) {
    if (id != central_id) out[id] = offsets.col(slot++);
  }
  return out;
}

}  // namespace swarm::formation
