// swarm_eval_core on a synthetic run directory with a known flight
// (synthetic_run.hpp): evaluation, coverage, results files, figures, the
// report parser, the per-run scenario copy and the shipped size variants.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "swarm/common/scenario.hpp"
#include "swarm/eval/figures.hpp"
#include "swarm/eval/mission_report.hpp"
#include "swarm/eval/results_io.hpp"
#include "swarm/eval/run_coverage.hpp"
#include "swarm/eval/run_data.hpp"
#include "swarm/eval/run_result.hpp"
#include "swarm/eval/run_scenario.hpp"
#include "swarm/eval/summary.hpp"
#include "swarm/formation/formation_shape.hpp"
#include "swarm/world/world_spec.hpp"
#include "synthetic_run.hpp"

namespace swarm::eval {
namespace {

namespace fs = std::filesystem;

class EvalCoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("eval-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    run_ = testing::write_synthetic_run((dir_ / "run-000").string(), SWARM_SOURCE_DIR);
  }
  void TearDown() override { fs::remove_all(dir_); }
  RunResult evaluate() const {
    LaunchOutcome launch;
    launch.started = true;
    launch.exit_code = 0;
    launch.wall_s = 10.0;
    EvaluationParams params;
    params.raster_resolution_m = 0.05;
    return evaluate_run(0, 42, run_.dir, run_.scenario, launch, params);
  }
  fs::path dir_;
  testing::SyntheticRun run_;
};

TEST_F(EvalCoreTest, PerfectFlightMetrics) {
  const RunResult r = evaluate();
  ASSERT_TRUE(r.evaluated) << r.failure;
  EXPECT_TRUE(r.completed) << r.failure;
  EXPECT_EQ(r.collisions, 0);
  // Members at y = +-2 pass the cylinder (5, 5, r 0.5) 3 m from its axis:
  // 3 - 0.5 - 0.3 = 2.2 m; the closest UAV pair is centre-corner,
  // 2 sqrt(2) - 0.6 = 2.228 m.
  EXPECT_NEAR(r.min_obstacle_clearance_m, 2.2, 1e-3);
  EXPECT_NEAR(r.min_uav_clearance_m, 2.0 * std::sqrt(2.0) - 0.6, 1e-3);
  EXPECT_NEAR(r.min_clearance_m, 2.2, 1e-3);
  // Every UAV flew its straight legs exactly; only a sliver at the turn is
  // missed (the first sample of the way back is 1 cm past the turning point).
  EXPECT_NEAR(r.coverage_efficiency, 1.0, 1e-3);
  EXPECT_GE(r.coverage_area_ratio, 1.0);
  EXPECT_DOUBLE_EQ(r.real_time_factor, 20.0 / 10.0);
  EXPECT_EQ(r.pois_in_window, 1);
  EXPECT_EQ(r.pois_planned, 1);
  EXPECT_EQ(r.replan.count, 3u);
  EXPECT_DOUBLE_EQ(r.replan.median_ms, 4.0);
  ASSERT_EQ(r.uavs.size(), 5u);
  for (const UavResult& u : r.uavs) {
    EXPECT_NEAR(u.deviation.traj_dev_max_m, 0.0, 1e-3) << u.deviation.uav_id;
    EXPECT_NEAR(u.deviation.plan_dev_max_m, 0.0, 1e-3) << u.deviation.uav_id;
    EXPECT_NEAR(u.deviation.cross_track_max_m, 0.0, 1e-3) << u.deviation.uav_id;
    EXPECT_NEAR(u.deviation.formation_dev_max_m, 0.0, 1e-3) << u.deviation.uav_id;
    if (!u.deviation.central) {
      EXPECT_NEAR(u.deviation.desired_distance_m, 2.0 * std::sqrt(2.0), 1e-3);
    }
  }
  // The central UAV flies 10 m out and 10 m back.
  EXPECT_NEAR(r.uavs[0].deviation.path_length_m, 20.0, 1e-6);
  // Only UAV 1 has a replan log: a fallback at 2.0 s, optimized again at 4.5 s.
  EXPECT_DOUBLE_EQ(r.uavs[0].longest_without_optimized_s, 2.5);
  EXPECT_TRUE(std::isnan(r.uavs[1].longest_without_optimized_s));
}

TEST_F(EvalCoreTest, ShiftedFlightLosesCoverageAndHitsTheObstacle) {
  // Move every UAV 3 m north: the member at y = 2 + 3 = 5 flies through the
  // cylinder at (5, 5) and the coverage band loses a 3 m strip on one side.
  const fs::path states = fs::path(run_.dir) / "truth" / "states.csv";
  std::ifstream in(states);
  std::stringstream out;
  std::string line;
  std::getline(in, line);
  out << line << "\n";
  std::getline(in, line);
  out << line << "\n";
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    f[3] = std::to_string(std::stod(f[3]) + 3.0);
    for (std::size_t i = 0; i < f.size(); ++i) out << (i ? "," : "") << f[i];
    out << "\n";
  }
  in.close();
  std::ofstream(states) << out.str();
  const RunResult r = evaluate();
  ASSERT_TRUE(r.evaluated) << r.failure;
  EXPECT_LT(r.min_obstacle_clearance_m, 0.0);
  // Trajectory deviation is exactly the shift; the formation is intact.
  for (const UavResult& u : r.uavs) {
    EXPECT_NEAR(u.deviation.traj_dev_mean_m, 3.0, 1e-3);
    EXPECT_NEAR(u.deviation.formation_dev_max_m, 0.0, 1e-3);
    EXPECT_NEAR(u.deviation.plan_dev_max_m, 0.0, 1e-3);  // the plans were not moved
    // Cross-track has no time index: the central UAV's path is the x axis
    // both ways, 3 m from every shifted sample; a member's slot turns with
    // the formation, so its way back runs on the other side of the axis and
    // parts of the shifted flight lie nearer to its outbound leg.
    if (u.deviation.central) {
      EXPECT_NEAR(u.deviation.cross_track_mean_m, 3.0, 1e-3);
    } else {
      EXPECT_GT(u.deviation.cross_track_mean_m, 1.0);
      EXPECT_LT(u.deviation.cross_track_mean_m, 3.0);
    }
  }
  // Reference band: y in [-4, 4] (corners at +-2 plus the 2 m footprint)
  // with round ends; the flown band [-1, 7] keeps 5/8 of the straight part.
  // Counted independently by point sampling the same swept discs on a 0.1 m
  // grid (outside this code): 0.601.
  EXPECT_NEAR(r.coverage_efficiency, 0.601, 0.015);
}

TEST_F(EvalCoreTest, MissingLogsAreAFailedRunNotACrash) {
  fs::remove_all(fs::path(run_.dir) / "truth");
  LaunchOutcome launch;
  launch.started = true;
  launch.timed_out = true;
  launch.wall_s = 99.0;
  const RunResult r = evaluate_run(3, 7, run_.dir, run_.scenario, launch, EvaluationParams{});
  EXPECT_FALSE(r.completed);
  EXPECT_FALSE(r.evaluated);
  EXPECT_NE(r.failure.find("timed out"), std::string::npos) << r.failure;
  const nlohmann::json j = run_to_json(r);
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_TRUE(j["collisions"].is_null());
  EXPECT_TRUE(j["uavs"].empty());
}

TEST_F(EvalCoreTest, ResultsFilesHoldTheRequiredKeys) {
  std::vector<RunResult> runs{evaluate()};
  LaunchOutcome not_started;
  not_started.error = "no launcher";
  runs.push_back(evaluate_run(1, 43, (dir_ / "missing").string(), run_.scenario, not_started,
                              EvaluationParams{}));
  EvaluationInfo info;
  info.scenario_name = "synthetic";
  ASSERT_TRUE(write_results(dir_.string(), info, runs));
  std::ifstream in(dir_ / "results.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["runs"].size(), 2u);
  const nlohmann::json& r0 = j["runs"][0];
  for (const char* key : {"seed", "completed", "collisions", "min_clearance_m",
                          "coverage_efficiency", "real_time_factor", "replan_ms", "uavs"}) {
    EXPECT_TRUE(r0.contains(key)) << key;
  }
  EXPECT_EQ(r0["seed"].get<unsigned>(), 42u);
  EXPECT_TRUE(r0["completed"].get<bool>());
  EXPECT_EQ(r0["collisions"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(r0["replan_ms"]["median"].get<double>(), 4.0);
  EXPECT_TRUE(r0["replan_ms"].contains("p99"));
  ASSERT_EQ(r0["uavs"].size(), 5u);
  for (const auto& u : r0["uavs"]) {
    for (const char* key :
         {"id", "formation_dev_mean_m", "formation_dev_mean_pct", "formation_dev_max_m",
          "traj_dev_mean_m", "traj_dev_max_m", "plan_dev_mean_m", "plan_dev_max_m",
          "cross_track_mean_m", "cross_track_max_m", "path_length_m"}) {
      EXPECT_TRUE(u[key].is_number()) << key;
    }
  }
  EXPECT_FALSE(j["runs"][1]["completed"].get<bool>());
  EXPECT_EQ(j["summary"]["completed"].get<int>(), 1);
  // CSV: header + 5 UAV rows of run 0 + 1 row for the failed run.
  std::ifstream csv(dir_ / "results.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 1 + 5 + 1);
  std::ifstream md(dir_ / "report.md");
  std::stringstream report;
  report << md.rdbuf();
  EXPECT_NE(report.str().find("Table I"), std::string::npos);
  EXPECT_NE(report.str().find("Paper mean (m)"),
            std::string::npos);  // 5 UAVs: the paper's values beside
  EXPECT_NE(report.str().find("Cross-track, mean (m)"), std::string::npos);
  EXPECT_NE(report.str().find("Longest without an optimized plan (s)"), std::string::npos);
}

TEST_F(EvalCoreTest, FiguresShowThePaths) {
  const RunData data = load_run(run_.dir, run_.scenario);
  const RunCoverage coverage = compute_coverage(data, 2.0, 0.1);
  FigureOptions o;
  o.min_image_side_px = 0;  // exactly pixels_per_m
  const FigureFiles files = render_figures(data, coverage, o, dir_.string(), "run-000-");
  const cv::Mat map = cv::imread(files.map_png);
  ASSERT_FALSE(map.empty());
  // Drawn extent: the flown paths span x in [-2, 12], y in [-2, 2]; the
  // cylinder reaches y = 5.5; plus 3 m margins, at 20 px/m.
  const double lo_x = -2.0 - 3.0, hi_x = 12.0 + 3.0, lo_y = -2.0 - 3.0, hi_y = 5.5 + 3.0;
  EXPECT_EQ(map.cols, static_cast<int>(std::ceil((hi_x - lo_x) * o.pixels_per_m)));
  EXPECT_EQ(map.rows, static_cast<int>(std::ceil((hi_y - lo_y) * o.pixels_per_m)));
  auto pixel = [&](double x, double y) {
    const int u = static_cast<int>(std::lround((x - lo_x) * o.pixels_per_m));
    const int v = static_cast<int>(std::lround((hi_y - y) * o.pixels_per_m));
    return map.at<cv::Vec3b>(v, u);
  };
  const cv::Vec3b white(255, 255, 255);
  // On the central UAV's path (x = 7, y = 0), on a member's (x = 7, y = 2)
  // and inside the cylinder: drawn. Far south-east of everything: background.
  EXPECT_NE(pixel(7.0, 0.0), white);
  EXPECT_NE(pixel(7.0, 2.0), white);
  EXPECT_NE(pixel(5.0, 5.0), white);
  EXPECT_EQ(pixel(hi_x - 0.2, lo_y + 0.2), white);
  const cv::Mat tour = cv::imread(files.tour_png);
  EXPECT_EQ(tour.cols, map.cols);
  const cv::Mat plot = cv::imread(files.formation_png);
  EXPECT_EQ(plot.cols, o.plot_width_px);
  EXPECT_EQ(plot.rows, o.plot_height_px);
}

TEST(MissionReport, ParsesOutcomeAndPoiTable) {
  const MissionReport r = parse_mission_report(
      "# Mission 1 report\n\n- outcome: completed\n- simulated time at the end: 181.5 s\n"
      "- collisions reported by simworld: 2\n\n| POI | name | prize | window | planned | arrival | "
      "in window |\n"
      "|---|---|---|---|---|---|---|\n| 3 | triage-point | 20 | 20-300 | 61.2 | 63.9 | yes |\n"
      "| 1 | fire-front-west | 10 | 0-200 | 90 | 250.5 | NO |\n| 6 | water | 10 | 50-450 | 140 | - "
      "| not visited |\n",
      "report.md");
  EXPECT_EQ(r.outcome, "completed");
  EXPECT_DOUBLE_EQ(r.sim_time_s, 181.5);
  EXPECT_EQ(r.collisions, 2);
  ASSERT_EQ(r.pois.size(), 3u);
  EXPECT_EQ(r.pois[0].poi_id, 3u);
  EXPECT_EQ(r.pois[0].name, "triage-point");
  EXPECT_DOUBLE_EQ(r.pois[0].window_close_s, 300.0);
  EXPECT_DOUBLE_EQ(*r.pois[1].arrival_s, 250.5);
  EXPECT_FALSE(r.pois[1].in_window);
  EXPECT_FALSE(r.pois[2].arrival_s.has_value());
  EXPECT_EQ(r.pois_in_window(), 1);
  EXPECT_DOUBLE_EQ(r.prize_collected(), 20.0);
  EXPECT_DOUBLE_EQ(r.prize_planned(), 40.0);
  EXPECT_THROW(parse_mission_report("| POI |\n| x | y | z | 1-2 | 3 | 4 | yes |\n", "bad"),
               std::runtime_error);
}

// The schedule's largest |flown - planned| over the POIs reached, and the
// swarm selection section kept as written (up to the next heading).
TEST(MissionReport, LargestArrivalDifferenceAndTheSelection) {
  const MissionReport r = parse_mission_report(
      "- outcome: completed\n\n## Swarm selection (fleet f.csv)\n\n| UAV | role | why |\n"
      "|---|---|---|\n| 1 | central | central: no payload |\n| 6 | member | fills a slot |\n"
      "| 4 | standby | not selected |\n\n- cruise speed: 2.000 m/s\n\n"
      "## POIs (mission time)\n\n| POI | name | prize | window | planned | arrival | in window |\n"
      "|---|---|---|---|---|---|---|\n| 3 | a | 20 | 20-300 | 61.2 | 63.9 | yes |\n"
      "| 1 | b | 10 | 0-200 | 90 | 70.5 | yes |\n| 6 | c | 10 | 50-450 | 140 | - | not visited |\n",
      "report.md");
  ASSERT_TRUE(r.max_arrival_difference_s());
  EXPECT_DOUBLE_EQ(*r.max_arrival_difference_s(), 19.5);
  ASSERT_EQ(r.selection.size(), 7u);
  EXPECT_EQ(r.selection.front(), "## Swarm selection (fleet f.csv)");
  EXPECT_EQ(r.members, (std::vector<uint16_t>{1, 6}));  // the formation: not UAV 4
  EXPECT_EQ(r.selection.back(), "- cruise speed: 2.000 m/s");
  EXPECT_EQ(r.pois.size(), 3u);
  EXPECT_FALSE(parse_mission_report("- outcome: completed\n", "r.md").max_arrival_difference_s());
}

TEST(RunScenario, CopyPointsAtTheRunWorldAndSeed) {
  const fs::path dir = fs::path(::testing::TempDir()) / "eval-run-scenario";
  fs::create_directories(dir);
  const std::string source = std::string(SWARM_SOURCE_DIR) + "/config/scenarios/paper.yaml";
  const std::string world = std::string(SWARM_SOURCE_DIR) + "/config/worlds/empty.yaml";
  const std::string copy = (dir / "scenario.yaml").string();
  write_run_scenario(source, world, 1234, copy);
  const Scenario s = Scenario::load(copy);
  EXPECT_EQ(s.name(), "paper");
  EXPECT_EQ(fs::path(s.world_file()), fs::path(world));
  EXPECT_EQ(s.swarm().count, 5);
  unsigned seed = 0;
  s.section("simworld").child("simulation").read("seed", seed);
  EXPECT_EQ(seed, 1234u);
  std::string poi_file;
  s.section("mission").read("poi_file", poi_file);
  EXPECT_TRUE(fs::path(poi_file).is_absolute());
  EXPECT_TRUE(fs::exists(poi_file));
  std::string fleet_file;
  s.section("mission").child("fleet").read("file", fleet_file);
  EXPECT_TRUE(fs::path(fleet_file).is_absolute());
  EXPECT_TRUE(fs::exists(fleet_file));
  // The paper scenario names no generator: its world's sibling .gen.yaml is found.
  const EvaluationParams p = EvaluationParams::from_scenario(Scenario::load(source));
  EXPECT_EQ(fs::path(p.world_generator).filename(), "paper_forest.gen.yaml");
  EXPECT_TRUE(EvaluationParams::from_scenario(
                  Scenario::load(std::string(SWARM_SOURCE_DIR) + "/config/scenarios/default.yaml"))
                  .world_generator.empty());
  fs::remove_all(dir);
}

TEST(EvalRunScenario, MapShareOverrideSetsTheAgentKey) {
  const fs::path dir = fs::path(::testing::TempDir()) / "eval-run-scenario-map-share";
  fs::create_directories(dir);
  const std::string source = std::string(SWARM_SOURCE_DIR) + "/config/scenarios/paper.yaml";
  for (const bool on : {true, false}) {
    const std::string copy = (dir / (on ? "on.yaml" : "off.yaml")).string();
    write_run_scenario(source, "", 7, copy, on);
    const Scenario s = Scenario::load(copy);
    bool enabled = !on;
    s.section("agent").child("map_share").read("enabled", enabled);
    EXPECT_EQ(enabled, on);
  }
  // Without an override the copy keeps the scenario's (no map_share section).
  const std::string keep = (dir / "keep.yaml").string();
  write_run_scenario(source, "", 7, keep);
  EXPECT_FALSE(Scenario::load(keep).section("agent").has("map_share"));
  fs::remove_all(dir);
}

// The size variants load, their formation fits the swarm, and every UAV
// spawns inside the home keep-out disc, clear of the shipped forest.
class ScenarioVariant : public ::testing::TestWithParam<int> {};

TEST_P(ScenarioVariant, LoadsAndSpawnsClearOfTheForest) {
  const int n = GetParam();
  const std::string path =
      std::string(SWARM_SOURCE_DIR) + "/config/scenarios/paper-" + std::to_string(n) + ".yaml";
  const Scenario s = Scenario::load(path);
  EXPECT_EQ(s.swarm().count, n);
  formation::FormationSpec formation;
  formation.uav_count = n;
  formation.load(s.section("mission").child("formation"));
  EXPECT_EQ(formation.uav_count, n);
  const Eigen::Matrix3Xd offsets = formation::formation_offsets(formation);
  double cruise = 0.0;
  s.section("mission").read("cruise_altitude_m", cruise);
  EXPECT_GT(cruise + offsets.row(2).minCoeff(), 1.0) << "a slot flies lower than 1 m";
  // The agents land straight down from their slots: slots stacked above
  // each other would land on each other. Ground projections must keep two
  // UAV bodies (2 x 0.3 m) plus a margin apart.
  constexpr double kMinLandingSeparation_m = 2.0 * 0.3 + 0.3;
  for (int i = 0; i < offsets.cols(); ++i) {
    for (int j = i + 1; j < offsets.cols(); ++j) {
      EXPECT_GE((offsets.col(i) - offsets.col(j)).head<2>().norm(), kMinLandingSeparation_m)
          << "slots " << i << " and " << j;
    }
  }
  const world::WorldSpec world = world::WorldSpec::load_file(s.world_file());
  double home_radius = 0.0;
  for (const auto& k : world.keep_out) {
    if (k.label == "home") home_radius = k.radius;
  }
  const std::map<uint16_t, Eigen::Vector3d> slots =
      formation::assign_formation_slots(s.swarm().ids(), s.swarm().central_id, offsets);
  const std::vector<SpawnPose> spawns = ring_spawn_layout(s.swarm(), s.home(), slots);
  for (const SpawnPose& pose : spawns) {
    EXPECT_LE((pose.position - s.home()).head<2>().norm(), home_radius) << "UAV " << pose.uav_id;
  }
  // Take-off: every UAV flies the same rest-to-rest quintic in the same
  // time from its spawn to its slot at cruise altitude, turned by the
  // formation's first heading (the paper's first legs head within 45 deg of
  // +x). Positions at one instant are then the same fraction h of each
  // straight move; no two may come closer than two bodies plus the
  // controller's tracking margin. (With the ring in id order the two
  // layers of the 15- and 25-UAV shapes crossed: 0.07 m and 0.015 m.)
  constexpr double kTakeoffSeparation_m = 2.0 * 0.3 + 0.4;
  constexpr double kPi = 3.14159265358979323846;
  double closest = 1e9;
  for (double heading = -kPi / 4; heading <= kPi / 4 + 1e-9; heading += kPi / 12) {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).matrix();
    for (double h = 0.0; h <= 1.0 + 1e-9; h += 0.01) {
      std::vector<Eigen::Vector3d> at;
      for (const SpawnPose& pose : spawns) {
        const Eigen::Vector3d slot =
            s.home() + turn * slots.at(pose.uav_id) + Eigen::Vector3d(0, 0, cruise);
        at.push_back(pose.position + h * (slot - pose.position));
      }
      for (std::size_t i = 0; i < at.size(); ++i) {
        for (std::size_t j = i + 1; j < at.size(); ++j) {
          closest = std::min(closest, (at[i] - at[j]).norm());
        }
      }
    }
  }
  EXPECT_GE(closest, kTakeoffSeparation_m);
  EXPECT_TRUE(EvaluationParams::from_scenario(s).world_generator.size() > 0);
}

INSTANTIATE_TEST_SUITE_P(PaperSizes, ScenarioVariant, ::testing::Values(3, 4, 7, 9, 15, 25),
                         [](const auto& info) { return "paper_" + std::to_string(info.param); });

}  // namespace
}  // namespace swarm::eval

namespace swarm::eval {
namespace {

RunResult summary_run(bool completed, int collisions, double formation_mean, double clearance) {
  RunResult r;
  r.completed = completed;
  r.evaluated = true;
  r.collisions = collisions;
  r.min_clearance_m = clearance;
  UavResult u;
  u.deviation.uav_id = 2;
  u.deviation.formation_dev_mean_m = formation_mean;
  r.uavs.push_back(u);
  return r;
}

TEST(Summary, MeansOverCompletedRunsCollisionsOverAll) {
  const std::vector<RunResult> runs{summary_run(true, 0, 0.2, 0.5), summary_run(true, 1, 0.4, 0.1),
                                    summary_run(false, 3, 9.0, -0.3)};
  const EvaluationSummary s = summarize(runs);
  EXPECT_EQ(s.runs, 3);
  EXPECT_EQ(s.completed, 2);
  EXPECT_EQ(s.collisions_total, 4);
  EXPECT_EQ(s.runs_with_collisions, 2);
  EXPECT_DOUBLE_EQ(s.worst_min_clearance_m, -0.3);
  ASSERT_EQ(s.uavs.size(), 1u);
  EXPECT_DOUBLE_EQ(s.uavs[0].formation_dev_mean_m.mean, 0.3);
  EXPECT_NEAR(s.uavs[0].formation_dev_mean_m.stddev, std::sqrt(0.02),
              1e-12);  // (0.1^2 + 0.1^2) / 1
  EXPECT_EQ(s.uavs[0].formation_dev_mean_m.n, 2u);
  EXPECT_EQ(format_mean_std(s.uavs[0].formation_dev_mean_m, 3), "0.300 ± 0.141");
}

TEST(Summary, ProcessLoadsPerSimulatedSecondAndPerTick) {
  RunResult r = summary_run(true, 0, 0.2, 0.5);
  r.ticks_per_sim_s = 100.0;
  // cpu, samples in, samples out, bytes in, bytes out per simulated s
  r.processes = {{"simworld", 0.10, 600.0, 1100.0, 6.0e4, 1.2e6, {}},
                 {"groundstation", 0.05, 700.0, 0.0, 7.0e4, 0.0, {}},
                 {"agent-1", 0.30, 300.0, 200.0, 2.0e5, 2.0e4, {}},
                 {"agent-2", 0.50, 500.0, 200.0, 4.0e5, 2.0e4, {}}};
  // Wall s per simulated s: at 100 ticks per s, 0.2 -> 2 ms per tick.
  r.processes[0].stages = {{"wait", 0.2}, {"render", 0.1}};
  r.processes[2].stages = {{"wait", 0.1}, {"perception", 0.3}};
  r.processes[3].stages = {{"wait", 0.3}, {"perception", 0.1}};
  RunResult without = summary_run(true, 0, 0.2, 0.5);  // no usage files: no samples
  const EvaluationSummary s = summarize({r, without});
  EXPECT_EQ(s.cpu_total.n, 1u);
  EXPECT_DOUBLE_EQ(s.cpu_total.mean, 0.95);
  EXPECT_DOUBLE_EQ(s.cpu_simworld.mean, 0.10);
  EXPECT_DOUBLE_EQ(s.cpu_groundstation.mean, 0.05);
  EXPECT_DOUBLE_EQ(s.cpu_agent_mean.mean, 0.40);
  EXPECT_DOUBLE_EQ(s.cpu_agent_max.mean, 0.50);
  EXPECT_DOUBLE_EQ(s.agent_samples_in.mean, 400.0);
  EXPECT_DOUBLE_EQ(s.agent_kbytes_in.mean, 300.0);
  EXPECT_DOUBLE_EQ(s.samples_out_per_tick.mean, 15.0);  // 1500 / 100
  EXPECT_DOUBLE_EQ(s.samples_in_per_tick.mean, 21.0);   // 2100 / 100
  const std::string report = render_report("test", s, {r, without});
  EXPECT_NE(report.find("| CPU s per simulated s: all processes | 0.950 |"), std::string::npos)
      << report;
  EXPECT_NE(report.find("| DDS samples per tick, all processes (written; received) | 15.0; 21.0 |"),
            std::string::npos)
      << report;
  ASSERT_EQ(s.simworld_stage_ms.size(), 2u);
  EXPECT_DOUBLE_EQ(s.simworld_stage_ms[0].second.mean, 2.0);
  ASSERT_EQ(s.agent_stage_ms.size(), 2u);
  EXPECT_EQ(s.agent_stage_ms[1].first, "perception");
  EXPECT_DOUBLE_EQ(s.agent_stage_ms[1].second.mean, 2.0);  // (3 + 1) / 2 ms
  EXPECT_NE(report.find("| render | 1.000 | 33.3 |"), std::string::npos) << report;
}

}  // namespace
}  // namespace swarm::eval
