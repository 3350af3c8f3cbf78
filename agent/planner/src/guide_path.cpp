#include "swarm/planner/guide_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace swarm::planner {
namespace {

// 8-connected moves on the grid: (dx, dy).
constexpr int kMoves[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
// How much closer than the start a leading-out path may pass [m]: the first
// cells around a UAV inside the clearance are only slightly clearer.
constexpr double kStartTolerance = 0.02;
// A UAV inside the clearance leaves through cells less clear than the
// clearance, but only near the start: the clearance asked of a cell grows
// from the start's by this much per metre from the start [m/m], up to the
// full clearance. Flying straight away from an obstacle gains 1 m per metre,
// a slanted way out about half that. Searching the whole grid at the
// start's clearance would admit gaps narrower than the clearance far from
// the start, which the optimizer cannot pass (docs/flight-quality.md).
constexpr double kClearanceRamp = 0.5;

struct Grid {
  Eigen::Vector2d origin;  // centre of cell (0, 0)
  double cell = 0.0;
  int nx = 0, ny = 0;
  int index(int ix, int iy) const { return iy * nx + ix; }
  Eigen::Vector2d center(int ix, int iy) const { return origin + cell * Eigen::Vector2d(ix, iy); }
  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx && iy < ny; }
  void cell_of(const Eigen::Vector2d& p, int& ix, int& iy) const {
    ix = static_cast<int>(std::lround((p.x() - origin.x()) / cell));
    iy = static_cast<int>(std::lround((p.y() - origin.y()) / cell));
  }
};

}  // namespace

void GuideParams::load(const ConfigNode& node) {
  node.read("enabled", enabled);
  node.read("resolution_m", resolution_m, Bounds<double>{0.02, 2.0});
  node.read("clearance_m", clearance_m, Bounds<double>{0.0, 10.0});
  node.read("margin_m", margin_m, Bounds<double>{0.0, 50.0});
  node.read("max_expansions", max_expansions, Bounds<int>{1, 10000000});
  node.read("min_progress_m", min_progress_m, Bounds<double>{0.0, 100.0});
  node.reject_unknown_keys();
}

bool segment_clear(const DistanceField& field, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double clearance_m, double step_m) {
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / step_m)));
  for (int k = 0; k <= steps; ++k) {
    if (field.query(a + (b - a) * (static_cast<double>(k) / steps)).distance < clearance_m) {
      return false;
    }
  }
  return true;
}

Eigen::Vector3d point_along(const std::vector<Eigen::Vector3d>& polyline, double s) {
  if (polyline.empty()) return Eigen::Vector3d::Zero();
  double remaining = std::clamp(s, 0.0, 1.0) * polyline_length(polyline);
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const double piece = (polyline[i] - polyline[i - 1]).norm();
    if (remaining <= piece && piece > 0.0) {
      return polyline[i - 1] + (polyline[i] - polyline[i - 1]) * (remaining / piece);
    }
    remaining -= piece;
  }
  return polyline.back();
}

double polyline_length(const std::vector<Eigen::Vector3d>& polyline) {
  double total = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) total += (polyline[i] - polyline[i - 1]).norm();
  return total;
}

std::optional<std::vector<Eigen::Vector3d>> find_guide_path(const DistanceField& field,
                                                            const Eigen::Vector3d& start,
                                                            const Eigen::Vector3d& goal,
                                                            const GuideParams& params) {
  const double z = start.z();  // the search plane
  const double start_distance = field.query(start).distance;
  const double start_clearance = std::min(params.clearance_m, start_distance - kStartTolerance);
  auto clearance_at = [&](const Eigen::Vector2d& p) {
    return std::min(params.clearance_m,
                    start_clearance + kClearanceRamp * (p - start.head<2>()).norm());
  };
  // Line of sight at the clearance each point asks for (half-cell steps).
  auto segment_free = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const double step = 0.5 * params.resolution_m;
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(k) / steps);
      if (field.query(p).distance < clearance_at(p.head<2>())) return false;
    }
    return true;
  };

  Grid grid;
  grid.cell = params.resolution_m;
  const Eigen::Vector2d lo = start.head<2>().cwiseMin(goal.head<2>()).array() - params.margin_m;
  const Eigen::Vector2d hi = start.head<2>().cwiseMax(goal.head<2>()).array() + params.margin_m;
  grid.origin = lo;
  grid.nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / grid.cell)) + 1;
  grid.ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / grid.cell)) + 1;
  const int cells = grid.nx * grid.ny;

  // Free-cell cache: -1 unknown, 0 blocked, 1 free (each cell queried once).
  std::vector<signed char> free_cell(cells, -1);
  auto is_free = [&](int ix, int iy) {
    signed char& f = free_cell[grid.index(ix, iy)];
    if (f < 0) {
      const Eigen::Vector2d c = grid.center(ix, iy);
      f = field.query(Eigen::Vector3d(c.x(), c.y(), z)).distance >= clearance_at(c) ? 1 : 0;
    }
    return f == 1;
  };

  int sx = 0, sy = 0, gx = 0, gy = 0;
  grid.cell_of(start.head<2>(), sx, sy);
  grid.cell_of(goal.head<2>(), gx, gy);
  const int start_index = grid.index(sx, sy);
  const int goal_index = grid.index(gx, gy);

  std::vector<double> cost(cells, std::numeric_limits<double>::infinity());
  std::vector<int> parent(cells, -1);
  std::vector<char> closed(cells, 0);
  using Entry = std::pair<double, int>;  // f = g + h, cell index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto heuristic = [&](int ix, int iy) { return std::hypot(ix - gx, iy - gy) * grid.cell; };
  cost[start_index] = 0.0;
  open.emplace(heuristic(sx, sy), start_index);
  int expansions = 0;
  bool found = false;
  // The expanded cell nearest the goal: where the path ends when the goal
  // itself is blocked or cannot be reached.
  int nearest_index = start_index;
  double nearest_distance = heuristic(sx, sy);
  while (!open.empty() && expansions < params.max_expansions) {
    const int current = open.top().second;
    open.pop();
    if (closed[current]) continue;
    closed[current] = 1;
    ++expansions;
    if (current == goal_index) {
      found = true;
      break;
    }
    const int cx = current % grid.nx, cy = current / grid.nx;
    if (const double h = heuristic(cx, cy); h < nearest_distance) {
      nearest_distance = h;
      nearest_index = current;
    }
    for (const auto& m : kMoves) {
      const int nx = cx + m[0], ny = cy + m[1];
      if (!grid.contains(nx, ny)) continue;
      const int next = grid.index(nx, ny);
      if (closed[next] || !is_free(nx, ny)) continue;
      const double g = cost[current] + std::hypot(m[0], m[1]) * grid.cell;
      if (g < cost[next]) {
        cost[next] = g;
        parent[next] = current;
        open.emplace(g + heuristic(nx, ny), next);
      }
    }
  }
  const int end_index = found ? goal_index : nearest_index;
  if (!found && heuristic(sx, sy) - nearest_distance < params.min_progress_m) return std::nullopt;

  // Cells from start to the end; the end points are the exact start and goal
  // (or the end cell when the goal was not reached).
  std::vector<Eigen::Vector3d> cells_path;
  for (int c = end_index; c >= 0; c = parent[c]) {
    const Eigen::Vector2d p = grid.center(c % grid.nx, c / grid.nx);
    cells_path.emplace_back(p.x(), p.y(), z);
    if (c == start_index) break;
  }
  std::reverse(cells_path.begin(), cells_path.end());
  cells_path.front() = start;
  if (found) cells_path.back() = Eigen::Vector3d(goal.x(), goal.y(), z);

  // Line-of-sight shortcuts: from each kept point, jump to the farthest
  // visible one (checked at half-cell steps, at the cells' clearance).
  std::vector<Eigen::Vector3d> path{cells_path.front()};
  std::size_t i = 0;
  while (i + 1 < cells_path.size()) {
    std::size_t j = cells_path.size() - 1;
    while (j > i + 1 && !segment_free(cells_path[i], cells_path[j])) --j;
    path.push_back(cells_path[j]);
    i = j;
  }
  // The goal's own altitude at the end (the search ran at the start's).
  if (found) {
    path.back() = goal;
  } else {
    path.back().z() = goal.z();
  }
  return path;
}

}  // namespace swarm::planner
