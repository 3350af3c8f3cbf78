// One replan of a 5-UAV formation scene with ESDF collision (goal:
// <= 1 ms median, <= 5 ms p99 on this machine).
//
// Scene: the 4 m square + central UAV flying at 2 m/s through a seeded
// cylinder field (paper-like density, radius 0.5-0.8 m), the obstacles given
// to the planner through the perception ESDF (0.1 m voxels). The closed loop
// is run once at set-up (ideal tracking, as in tests/agent/planner) and every
// replan of a corner UAV is recorded; the benchmark then replays those
// replans (its own state, the peers' broadcasts of that tick) cyclically and
// times each one, so the median and p99 cover free flight, obstacle
// avoidance and formation reshaping.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "scenario_harness.hpp"
#include "swarm/perception/esdf.hpp"
#include "swarm/planner/esdf_distance_field.hpp"

namespace swarm::planner {
namespace {

constexpr double kResolution = 0.1;  // m, config/perception/local_map.yaml
constexpr double kAltitude = 1.5;    // m

struct ReplanCase {
  double now = 0.0;
  bspline::UniformBSpline current;
  std::vector<PeerTrajectory> peers;
};

class Scene {
 public:
  Scene() : esdf_(make_geometry(), false, 2.0), field_(esdf_) {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> x(4.0, 30.0), y(-7.0, 7.0), r(0.5, 0.8);
    std::vector<CylinderObstacle> cylinders;
    // 110 cylinders in 60 m x 25 m (paper): 0.073 per m^2 -> ~27 in 26 m x 14 m.
    for (int attempt = 0; attempt < 2000 && cylinders.size() < 27; ++attempt) {
      CylinderObstacle c{Eigen::Vector2d(x(rng), y(rng)), r(rng), 0.0, 6.0};
      bool fits = true;
      for (const auto& o : cylinders) {
        fits = fits && (o.center - c.center).norm() - o.radius_m - c.radius_m > 1.6;
      }
      if (fits) cylinders.push_back(c);
    }
    const auto& g = esdf_.geometry();
    for (int ix = 0; ix < g.size().x(); ++ix) {
      for (int iy = 0; iy < g.size().y(); ++iy) {
        for (int iz = 0; iz < g.size().z(); ++iz) {
          const Eigen::Vector3i global = g.origin() + Eigen::Vector3i(ix, iy, iz);
          const Eigen::Vector3d c = g.voxel_center(global);
          bool occupied = c.z() < 0.0;  // ground
          for (const auto& cyl : cylinders) {
            occupied = occupied || (c.head<2>() - cyl.center).norm() < cyl.radius_m;
          }
          if (occupied) esdf_.set_occupied(g.index(global), true);
        }
      }
    }
    esdf_.update();

    offsets_.resize(3, 5);
    offsets_ << 0, 2, -2, -2, 2, 0, 2, 2, -2, -2, 0, 0, 0, 0, 0;
    central_ = std::make_unique<testing::LineReference>(
        Eigen::Vector3d(0, 0, kAltitude), Eigen::Vector3d(32, 0, kAltitude), 2.0, 1.0);
    const std::vector<std::uint16_t> ids{1, 2, 3, 4, 5};
    params_ = load_planner_params(std::string(SWARM_PLANNER_CONFIG_DIR) + "/local_planner.yaml");
    std::vector<testing::ScenarioAgent> agents(5);
    for (int i = 0; i < 5; ++i) {
      refs_.push_back(std::make_unique<testing::OffsetReference>(*central_, offsets_.col(i)));
      agents[i].id = ids[i];
      agents[i].reference = refs_.back().get();
      agents[i].planner =
          std::make_unique<LocalPlanner>(params_, FormationSpec{ids[i], ids, offsets_});
    }
    // Record the replans of UAV 2 (a front corner) along the closed loop.
    const double period = 0.1;
    for (int tick = 0; tick < 150; ++tick) {
      const double now = tick * period;
      std::vector<PeerTrajectory> broadcasts;
      for (const auto& a : agents) {
        if (!a.executing.empty()) broadcasts.push_back({a.id, a.executing, true});
      }
      std::vector<bspline::UniformBSpline> next(agents.size());
      for (std::size_t i = 0; i < agents.size(); ++i) {
        std::vector<PeerTrajectory> peers;
        for (const auto& b : broadcasts) {
          if (b.uav_id != agents[i].id) peers.push_back(b);
        }
        if (i == 1 && !agents[i].executing.empty()) {
          cases_.push_back({now, agents[i].executing, peers});
        }
        PlannerInputs in;
        in.now_s = now;
        in.current = &agents[i].executing;
        in.state.position = agents[i].reference->sample(0.0).position;
        in.reference = agents[i].reference;
        in.field = &field_;
        in.peers = peers;
        const PlanResult r = agents[i].planner->replan(in);
        fallbacks_ += r.status == PlanStatus::kFallbackBrake;
        next[i] = r.trajectory;
      }
      for (std::size_t i = 0; i < agents.size(); ++i) agents[i].executing = next[i];
    }
    planner_ = std::make_unique<LocalPlanner>(params_, FormationSpec{2, ids, offsets_});
  }

  const std::vector<ReplanCase>& cases() const { return cases_; }
  LocalPlanner& planner() { return *planner_; }
  const ReferenceSource& reference() const { return *refs_[1]; }
  const DistanceField& field() const { return field_; }
  int fallbacks() const { return fallbacks_; }

 private:
  static perception::WindowGeometry make_geometry() {
    perception::WindowGeometry g(kResolution, Eigen::Vector3i(360, 200, 40));
    g.set_origin(Eigen::Vector3i(-20, -100, -5));
    return g;
  }
  perception::Esdf esdf_;
  EsdfDistanceField field_;
  Eigen::Matrix3Xd offsets_;
  PlannerParams params_;
  std::unique_ptr<testing::LineReference> central_;
  std::vector<std::unique_ptr<testing::OffsetReference>> refs_;
  std::vector<ReplanCase> cases_;
  std::unique_ptr<LocalPlanner> planner_;
  int fallbacks_ = 0;
};

void BM_FormationReplanWithEsdf(benchmark::State& state) {
  Scene scene;
  std::vector<double> durations_ms;
  std::size_t k = 0;
  int fallbacks = 0;
  double evaluations = 0.0, second_attempts = 0.0;
  for (auto _ : state) {
    const ReplanCase& c = scene.cases()[k++ % scene.cases().size()];
    PlannerInputs in;
    in.now_s = c.now;
    in.current = &c.current;
    in.reference = &scene.reference();
    in.field = &scene.field();
    in.peers = c.peers;
    const auto start = std::chrono::steady_clock::now();
    const PlanResult r = scene.planner().replan(in);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.trajectory.control_points().data());
    fallbacks += r.status == PlanStatus::kFallbackBrake;
    evaluations += r.optimizer.evaluations;
    second_attempts += r.attempts > 1;
    durations_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  std::sort(durations_ms.begin(), durations_ms.end());
  auto quantile = [&](double q) {
    return durations_ms[std::min(durations_ms.size() - 1,
                                 static_cast<std::size_t>(q * durations_ms.size()))];
  };
  state.counters["median_ms"] = quantile(0.5);
  state.counters["p99_ms"] = quantile(0.99);
  state.counters["max_ms"] = durations_ms.back();
  state.counters["cases"] = static_cast<double>(scene.cases().size());
  state.counters["fallbacks"] = fallbacks;
  // Cost evaluations of the last attempt and share of replans that needed
  // the cold-start attempt (deterministic work, independent of CPU load).
  state.counters["mean_evaluations"] = evaluations / durations_ms.size();
  state.counters["cold_restarts"] = second_attempts / durations_ms.size();
  state.counters["closed_loop_fallbacks"] = scene.fallbacks();
}
BENCHMARK(BM_FormationReplanWithEsdf)->Unit(benchmark::kMicrosecond)->Iterations(3000);

}  // namespace
}  // namespace swarm::planner
