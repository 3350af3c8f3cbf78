// Perception core timing: one 160x120 depth frame integrated and the ESDF
// brought up to date (10 x 10 x 4 m window at 0.1 m, a UAV flying through a
// cylinder field at 3 m/s with a 30 Hz camera), and single distance queries.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "swarm/perception/local_map.hpp"
#include "synthetic_scene.hpp"

namespace swarm::perception {
namespace {

// Flight: 3 m/s with a 30 Hz camera -> 0.1 m between frames; the slow case
// uses simworld's 15 Hz camera at 3 m/s -> 0.2 m between frames.
constexpr double kStepPerFrame = 0.1;                       // [m]
constexpr double kLongStepPerFrame = 0.2;                   // [m]
constexpr int kFrames = 300;                                // 30 m of flight at 0.1 m per frame
constexpr double kAltitude = 1.5;                           // [m]
constexpr double kCylinderDensity = 110.0 / (60.0 * 25.0);  // paper's world [1/m^2]
constexpr std::uint64_t kSceneSeed = 42;

struct Flight {
  test::Scene scene;
  std::vector<DepthImage> frames;
};

Flight make_flight_uncached(double step) {
  // The same 30 m track whatever the step: fewer frames for longer steps.
  const int frames = static_cast<int>(kFrames * kStepPerFrame / step);
  std::vector<Eigen::Vector3d> path;
  for (int k = 0; k < frames; ++k) {
    const double s = k * step / kStepPerFrame;  // index along the 0.1 m track
    path.emplace_back(-15.0 + k * step, 1.0 * std::sin(0.02 * s), kAltitude);
  }
  const Eigen::Vector2d lo(-22, -12), hi(22, 12);
  const int count = static_cast<int>(kCylinderDensity * (hi - lo).prod());
  Flight flight{test::Scene::random(kSceneSeed, count, lo, hi, path, 1.0, true), {}};
  test::CameraModel camera;
  camera.max_depth_m = 10.0;
  for (int k = 0; k < frames; ++k) {
    const double yaw = 0.4 * std::sin(0.05 * k * step / kStepPerFrame);
    flight.frames.push_back(
        flight.scene.render(camera, path[k], test::camera_orientation_for_yaw(yaw)));
  }
  return flight;
}

// Rendering the flight takes seconds; every benchmark reads the same frames.
const Flight& flight_frames(bool long_steps = false) {
  static const Flight flight = make_flight_uncached(kStepPerFrame);
  static const Flight long_step_flight = make_flight_uncached(kLongStepPerFrame);
  return long_steps ? long_step_flight : flight;
}

void report_quantiles(benchmark::State& state, const std::string& prefix, std::vector<double> ms) {
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  state.counters[prefix + "median_ms"] = ms[ms.size() / 2];
  state.counters[prefix + "p90_ms"] = ms[ms.size() * 9 / 10];
  state.counters[prefix + "max_ms"] = ms.back();
}

// CPU time of this thread [ms]: on a machine shared with other builds the
// wall time of a frame includes time the thread was not running at all.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double elapsed_ms(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Arg: 0 = 0.1 m between frames, 1 = 0.2 m.
void BM_FrameIntegrateAndEsdfUpdate(benchmark::State& state) {
  const Flight& flight = flight_frames(state.range(0) == 1);
  LocalMapParams params;  // defaults: 10 x 10 x 4 m at 0.1 m, stride 1, range 5 m
  std::vector<double> frame_ms, frame_cpu_ms, integrate_ms, esdf_ms, recenter_frame_ms,
      steady_frame_ms;
  std::size_t k = 0;
  auto map = std::make_unique<LocalMap>(params, flight.frames[0].camera_position);
  for (auto _ : state) {
    if (k == flight.frames.size()) {
      state.PauseTiming();
      map = std::make_unique<LocalMap>(params, flight.frames[0].camera_position);
      k = 0;
      state.ResumeTiming();
    }
    // The same steps as LocalMap::integrate_frame, timed separately.
    const DepthImage& frame = flight.frames[k++];
    const double cpu_start = thread_cpu_ms();
    const auto start = std::chrono::steady_clock::now();
    const bool moved = map->recenter_if_needed(frame.camera_position);
    const IntegrationStats integration = map->integrate_depth(frame);
    const auto integrated = std::chrono::steady_clock::now();
    const EsdfUpdateStats esdf = map->update_esdf();
    const double total = elapsed_ms(start);
    frame_cpu_ms.push_back(thread_cpu_ms() - cpu_start);
    benchmark::DoNotOptimize(integration);
    benchmark::DoNotOptimize(esdf);
    frame_ms.push_back(total);
    integrate_ms.push_back(std::chrono::duration<double, std::milli>(integrated - start).count());
    esdf_ms.push_back(elapsed_ms(integrated));
    (moved ? recenter_frame_ms : steady_frame_ms).push_back(total);
  }
  report_quantiles(state, "", frame_ms);
  report_quantiles(state, "cpu_", frame_cpu_ms);
  report_quantiles(state, "integrate_", integrate_ms);
  report_quantiles(state, "esdf_", esdf_ms);
  report_quantiles(state, "recentre_frame_", recenter_frame_ms);
  report_quantiles(state, "other_frame_", steady_frame_ms);
}
BENCHMARK(BM_FrameIntegrateAndEsdfUpdate)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(600);

// From-scratch ESDF over the whole window (what every recentre would cost
// without the incremental passes).
void BM_EsdfFullRebuild(benchmark::State& state) {
  const Flight& flight = flight_frames();
  LocalMap map(LocalMapParams{}, flight.frames[0].camera_position);
  for (int k = 0; k < 10; ++k) map.integrate_frame(flight.frames[k]);
  Esdf esdf = map.esdf();
  for (auto _ : state) benchmark::DoNotOptimize(esdf.rebuild());
}
BENCHMARK(BM_EsdfFullRebuild)->Unit(benchmark::kMillisecond);

struct QueryFixture {
  std::unique_ptr<LocalMap> map;
  std::vector<Eigen::Vector3d> points;
};

QueryFixture make_query_fixture() {
  const Flight& flight = flight_frames();
  QueryFixture f{std::make_unique<LocalMap>(LocalMapParams{}, flight.frames[0].camera_position),
                 {}};
  for (int k = 0; k < 20; ++k) f.map->integrate_frame(flight.frames[k]);
  std::mt19937_64 rng(7);
  const Eigen::Vector3d lo = f.map->window().min_corner(), hi = f.map->window().max_corner();
  for (int i = 0; i < 4096; ++i) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
    f.points.push_back(p);
  }
  return f;
}

void BM_DistanceQuery(benchmark::State& state) {
  const QueryFixture f = make_query_fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.map->distance(f.points[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_DistanceQuery);

void BM_DistanceAndGradientQuery(benchmark::State& state) {
  const QueryFixture f = make_query_fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.map->distance_and_gradient(f.points[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_DistanceAndGradientQuery);

}  // namespace
}  // namespace swarm::perception
