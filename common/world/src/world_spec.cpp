#include "swarm/world/world_spec.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace swarm::world {
namespace {

// Obstacles and bounds must be reasonable for a UAV scenario; these bound
// typos (a radius in millimetres), not physics.
constexpr double kMaxCoordinate_m = 1e5;
constexpr double kMaxObstacleSize_m = 1e4;
constexpr std::size_t kNumberBufferSize = 32;

std::string number(double value) {
  std::array<char, kNumberBufferSize> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string vector_text(const Eigen::Vector3d& v) {
  return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]";
}

}  // namespace

void WorldSpec::load(const ConfigNode& node) {
  const Bounds<double> coordinate{-kMaxCoordinate_m, kMaxCoordinate_m};
  node.read("name", name);
  node.read("ground_height_m", ground_height_m, coordinate);
  if (auto bounds = node.optional_child("bounds")) {
    bounds->require("min", bounds_min, coordinate);
    bounds->require("max", bounds_max, coordinate);
    bounds->reject_unknown_keys();
  }
  node.read("home", home, coordinate);
  cylinders.clear();
  for (const ConfigNode& item : node.child_list("cylinders")) {
    Cylinder c;
    c.base_z = ground_height_m;
    item.require("x", c.x, coordinate);
    item.require("y", c.y, coordinate);
    item.require("radius", c.radius, Bounds<double>{1e-3, kMaxObstacleSize_m});
    item.require("height", c.height, Bounds<double>{1e-3, kMaxObstacleSize_m});
    item.read("base_z", c.base_z, coordinate);
    item.reject_unknown_keys();
    cylinders.push_back(c);
  }
  boxes.clear();
  for (const ConfigNode& item : node.child_list("boxes")) {
    Box b;
    item.require("min", b.min, coordinate);
    item.require("max", b.max, coordinate);
    if ((b.max - b.min).minCoeff() <= 0.0) item.fail("max", "must exceed 'min' in x, y and z");
    item.reject_unknown_keys();
    boxes.push_back(b);
  }
  keep_out.clear();
  for (const ConfigNode& item : node.child_list("keep_out")) {
    KeepOutDisc d;
    item.read("label", d.label);
    item.require("x", d.x, coordinate);
    item.require("y", d.y, coordinate);
    item.require("radius", d.radius, Bounds<double>{1e-3, kMaxObstacleSize_m});
    item.reject_unknown_keys();
    keep_out.push_back(d);
  }
  node.reject_unknown_keys();
}

void WorldSpec::validate() const {
  if ((bounds_max - bounds_min).minCoeff() <= 0.0) {
    throw ConfigError("world '" + name + "': bounds.max must exceed bounds.min in x, y and z");
  }
  if ((home - bounds_min).minCoeff() < 0.0 || (bounds_max - home).minCoeff() < 0.0) {
    throw ConfigError("world '" + name + "': home " + vector_text(home) + " is outside the bounds");
  }
  if (ground_height_m < bounds_min.z() || ground_height_m > bounds_max.z()) {
    throw ConfigError("world '" + name + "': ground_height_m is outside the vertical bounds");
  }
}

WorldSpec WorldSpec::load_file(const std::string& path) {
  WorldSpec world;
  world.load(ConfigNode::load_file(path));
  try {
    world.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
  return world;
}

std::string WorldSpec::to_yaml(const std::vector<std::string>& header_comment) const {
  std::string out;
  for (const std::string& line : header_comment) out += "# " + line + "\n";
  out += "name: " + name + "\n";
  out += "ground_height_m: " + number(ground_height_m) + "\n";
  out += "bounds: {min: " + vector_text(bounds_min) + ", max: " + vector_text(bounds_max) + "}\n";
  out += "home: " + vector_text(home) + "\n";
  out += "keep_out:" + std::string(keep_out.empty() ? " []" : "") + "\n";
  for (const KeepOutDisc& d : keep_out) {
    out += "  - {label: " + d.label + ", x: " + number(d.x) + ", y: " + number(d.y) +
           ", radius: " + number(d.radius) + "}\n";
  }
  out += "cylinders:" + std::string(cylinders.empty() ? " []" : "") + "\n";
  for (const Cylinder& c : cylinders) {
    out += "  - {x: " + number(c.x) + ", y: " + number(c.y) + ", radius: " + number(c.radius) +
           ", height: " + number(c.height);
    if (c.base_z != ground_height_m) out += ", base_z: " + number(c.base_z);
    out += "}\n";
  }
  out += "boxes:" + std::string(boxes.empty() ? " []" : "") + "\n";
  for (const Box& b : boxes) {
    out += "  - {min: " + vector_text(b.min) + ", max: " + vector_text(b.max) + "}\n";
  }
  return out;
}

}  // namespace swarm::world
