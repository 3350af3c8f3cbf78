// Goals: one 160x120 depth frame in the paper world <= 0.5 ms
// median; one UAV physics control tick <= 20 us.
#include <benchmark/benchmark.h>

#include "swarm/simworld/depth_renderer.hpp"
#include "swarm/simworld/simulation.hpp"

namespace swarm::simworld {
namespace {

const std::string kPaperWorld = std::string(SWARM_SOURCE_DIR) + "/config/worlds/paper_forest.yaml";

// Camera poses inside the forest at flight altitude, looking along and
// across it, as the swarm would.
struct Pose {
  Eigen::Vector3d position;
  double yaw;
};
const Pose kPoses[] = {{{2.0, 12.5, 2.0}, 0.0}, {{20.0, 10.0, 2.0}, 0.4}, {{35.0, 15.0, 2.5}, -2.5},
                       {{45.0, 5.0, 2.0}, 1.6}, {{30.0, 3.0, 2.0}, 0.0},  {{55.0, 20.0, 2.0}, 3.1}};

void BM_DepthFramePaperWorld(benchmark::State& state) {
  const world::WorldSpec world = world::WorldSpec::load_file(kPaperWorld);
  DepthRenderer renderer(CameraParams{}, world);
  SeededRandom noise(1);
  DepthImage frame;
  const Pose& pose = kPoses[state.range(0)];
  const Eigen::Quaterniond orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ())) *
      DepthRenderer::optical_to_body(0.0);
  const std::vector<Sphere> others = {{pose.position + Eigen::Vector3d(3.0, 1.0, 0.0), 0.3}};
  for (auto _ : state) {
    renderer.render(pose.position, orientation, others, noise, frame);
    benchmark::DoNotOptimize(frame.depth_mm.data());
  }
  int valid = 0;
  for (uint16_t d : frame.depth_mm) valid += d > 0 ? 1 : 0;
  state.counters["valid_px"] = valid;
}
BENCHMARK(BM_DepthFramePaperWorld)->DenseRange(0, 5)->Unit(benchmark::kMicrosecond);

void BM_DepthFramePaperWorldNoisy(benchmark::State& state) {
  const world::WorldSpec world = world::WorldSpec::load_file(kPaperWorld);
  CameraParams camera;
  camera.noise_enabled = true;
  DepthRenderer renderer(camera, world);
  SeededRandom noise(1);
  DepthImage frame;
  const Eigen::Quaterniond orientation = DepthRenderer::optical_to_body(0.0);
  for (auto _ : state) {
    renderer.render(kPoses[1].position, orientation, {}, noise, frame);
    benchmark::DoNotOptimize(frame.depth_mm.data());
  }
}
BENCHMARK(BM_DepthFramePaperWorldNoisy)->Unit(benchmark::kMicrosecond);

// One control tick (10 RK4 substeps at 1 kHz + collision checks) of one
// hovering UAV in the paper world.
void BM_PhysicsTickOneUav(benchmark::State& state) {
  Simulation sim({}, world::WorldSpec::load_file(kPaperWorld), {}, {{1, {20.0, 10.0, 2.0}, 0.0}});
  UavState hover;
  hover.position = {20.0, 10.0, 2.0};
  hover.rotor_speeds.assign(4, sim.vehicle().hover_rotor_speed_rad_s());
  sim.set_state(1, hover);
  const std::vector<double> command = hover.rotor_speeds;
  for (auto _ : state) {
    sim.set_rotor_speed_command(1, command);
    benchmark::DoNotOptimize(sim.step());
  }
}
BENCHMARK(BM_PhysicsTickOneUav)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace swarm::simworld
