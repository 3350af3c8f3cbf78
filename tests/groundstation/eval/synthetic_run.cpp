#include "synthetic_run.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "swarm/truthlog/truth_log.hpp"

namespace swarm::eval::testing {
namespace {

constexpr double kTick_s = 0.01;
constexpr double kLegDuration_s = 10.0;  // s per 10 m leg (1 m/s)
constexpr int kUavs = 5;

}  // namespace

Eigen::Vector3d synthetic_slot(int id) {
  // add_polygon: vertex k at angle pi/4 + k pi/2, radius 4 / (2 sin(pi/4)) = 2.83.
  const double a = std::numbers::pi / 4.0 + (id - 2) * std::numbers::pi / 2.0;
  const double r = 4.0 / (2.0 * std::sin(std::numbers::pi / 4.0));
  return {r * std::cos(a), r * std::sin(a), 0.0};
}

SyntheticRun write_synthetic_run(const std::string& dir, const std::string& source_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  SyntheticRun run;
  run.dir = dir;
  run.scenario = (fs::path(dir) / "scenario.yaml").string();
  std::ofstream(fs::path(dir) / "world.yaml") << "name: synthetic\n"
                                                 "bounds: {min: [-20, -20, 0], max: [30, 20, 20]}\n"
                                                 "home: [0, 0, 0]\n"
                                                 "cylinders:\n"
                                                 "  - {x: 5.0, y: 5.0, radius: 0.5, height: 8.0}\n";
  std::ofstream(run.scenario)
      << "name: synthetic\n"
         "world: world.yaml\n"
         "vehicle: "
      << (fs::path(source_dir) / "config/vehicles/hummingbird.yaml").string()
      << "\n"
         "swarm: {count: 5, central_id: 1}\n"
         "mission:\n"
         "  cruise_altitude_m: 2.0\n"
         "  formation: {shape: polygon, edge_length_m: 4.0}\n"
         "  waypoints:\n"
         "    - {position: [10.0, 0.0, 2.0], service_time_s: 0.0}\n";
  truthlog::TruthLogWriter truth((fs::path(dir) / "truth").string());
  std::ofstream refs[kUavs];
  for (int id = 1; id <= kUavs; ++id) {
    refs[id - 1].open(fs::path(dir) / ("reference-" + std::to_string(id) + ".csv"));
    refs[id - 1] << "time,uav_id,state,ref_x,ref_y,ref_z,est_x,est_y,est_z,global_valid,global_x,"
                    "global_y,global_z\n";
  }
  const int ticks_per_leg = static_cast<int>(std::lround(kLegDuration_s / kTick_s));
  for (int k = 0; k <= 2 * ticks_per_leg; ++k) {
    const double t = k * kTick_s;
    // Leg 1 heads +x (yaw 0), leg 2 back (yaw pi); the last tick of leg 1
    // is (10, 0) with yaw 0, the first of leg 2 the same point with yaw pi.
    const bool back = k > ticks_per_leg;
    const double s = back ? 10.0 - (t - kLegDuration_s) : t;
    const Eigen::Vector3d centre(s, 0.0, 2.0);
    const double yaw = back ? std::numbers::pi : 0.0;
    for (int id = 1; id <= kUavs; ++id) {
      Eigen::Vector3d p = centre;
      if (id != 1) {
        const Eigen::Vector3d o = synthetic_slot(id);
        p += Eigen::Vector3d(std::cos(yaw) * o.x() - std::sin(yaw) * o.y(),
                             std::sin(yaw) * o.x() + std::cos(yaw) * o.y(), 0.0);
      }
      truthlog::StateRecord st;
      st.time = t;
      st.uav_id = static_cast<uint16_t>(id);
      st.position = p;
      truth.write_state(st);
      char row[256];
      std::snprintf(row, sizeof(row),
                    "%.4f,%d,EXECUTING,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,1,%.4f,%.4f,%.4f\n", t, id,
                    p.x(), p.y(), p.z(), p.x(), p.y(), p.z(), p.x(), p.y(), p.z());
      refs[id - 1] << row;
    }
  }
  truth.flush();
  run.route_end_s = 2.0 * kLegDuration_s;
  std::ofstream(fs::path(dir) / "report.md")
      << "# Mission 1 report\n\n- scenario: x\n- outcome: completed\n- simulated time at the end: "
         "20 s\n"
         "- collisions reported by simworld: 0\n\n"
         "## POIs (mission time, s; arrival of the central UAV within 1 m)\n\n"
         "| POI | name | prize | window | planned | arrival | in window "
         "|\n|---|---|---|---|---|---|---|\n"
         "| 1 |  | 0 | 0-1e+06 | 10 | 9.1 | yes |\n\n- POIs visited in their window: 1 of 1\n";
  std::ofstream(fs::path(dir) / "planner-1.csv") << "time,solve_ms,status,iterations,trigger\n"
                                                    "1.0,2.0,optimized,10,periodic\n"
                                                    "2.0,4.0,fallback brake,60,obstacle\n"
                                                    "4.5,6.0,optimized,14,periodic\n";
  return run;
}

}  // namespace swarm::eval::testing
