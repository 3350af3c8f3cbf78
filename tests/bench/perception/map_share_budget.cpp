// Figures of collective perception's link budget: bytes per second of
// swarm/map_update per UAV at the paper's speeds. A camera (simworld's:
// 160 x 120, 90 deg, 15 Hz, 10 m) flies 60 m through a seeded forest of the
// paper world's density at 2.5 m altitude; every period the own changes
// become one update (perception/map_share.hpp). Prints, per speed, the mean
// and largest sample and the rate, with the default budget and without one.
//
//   map_share_budget [period_s] [max_bytes]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "swarm/mapshare/share_params.hpp"
#include "swarm/perception/map_share.hpp"
#include "synthetic_scene.hpp"

namespace {

using swarm::perception::LocalMap;
using swarm::perception::LocalMapParams;
namespace test = swarm::perception::test;

constexpr double kCameraRateHz = 15.0;  // simworld CameraParams::rate_hz
constexpr double kCameraRangeM = 10.0;  // simworld CameraParams::max_range_m
constexpr double kAltitudeM = 2.5;      // config/scenarios/paper.yaml cruise_altitude_m
constexpr double kTrackLengthM = 60.0;  // the paper world's long side
constexpr double kCylinderDensity = 110.0 / (60.0 * 25.0);  // paper world [1/m^2]
constexpr std::uint64_t kSceneSeed = 20250101;
using swarm::mapshare::kFixedSampleBytes;

struct Figures {
  std::size_t updates = 0;
  double mean_bytes = 0.0;
  std::size_t max_bytes = 0;
  double bytes_per_s = 0.0;
  std::size_t deferred_at_end = 0;
};

Figures fly(const test::Scene& scene, double speed, double period_s, std::size_t budget) {
  LocalMap map(LocalMapParams{}, Eigen::Vector3d(-kTrackLengthM / 2, 0, kAltitudeM));
  map.set_change_log(true);
  test::CameraModel camera;
  camera.max_depth_m = kCameraRangeM;
  const double duration = kTrackLengthM / speed;
  const int frames = static_cast<int>(duration * kCameraRateHz);
  Figures f;
  std::size_t total = 0;
  double next_update = period_s;
  for (int k = 0; k < frames; ++k) {
    const double t = k / kCameraRateHz;
    const Eigen::Vector3d p(-kTrackLengthM / 2 + speed * t, 1.5 * std::sin(0.2 * speed * t),
                            kAltitudeM);
    const double yaw = 0.5 * std::sin(0.3 * t);
    map.integrate_frame(scene.render(camera, p, test::camera_orientation_for_yaw(yaw)));
    if (t >= next_update) {
      next_update += period_s;
      const swarm::mapshare::MapUpdate u = swarm::perception::take_own_changes(map, budget);
      const std::size_t bytes = kFixedSampleBytes + u.encoded_bytes();
      total += bytes;
      f.max_bytes = std::max(f.max_bytes, bytes);
      ++f.updates;
    }
  }
  f.mean_bytes = f.updates ? double(total) / f.updates : 0.0;
  f.bytes_per_s = total / duration;
  f.deferred_at_end = map.change_log().size();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  swarm::mapshare::MapShareParams defaults;
  const double period_s = argc > 1 ? std::atof(argv[1]) : defaults.period_s;
  const std::size_t budget = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : defaults.max_bytes;
  if (!(period_s > 0.0) || budget == 0) {
    std::fprintf(stderr, "usage: map_share_budget [period_s > 0] [max_bytes > 0]\n");
    return 2;
  }
  const double half_width = 12.5;
  const Eigen::Vector2d lo(-kTrackLengthM / 2 - 5, -half_width),
      hi(kTrackLengthM / 2 + 5, half_width);
  std::vector<Eigen::Vector3d> track;
  for (double x = lo.x(); x <= hi.x(); x += 0.5) track.emplace_back(x, 0.0, kAltitudeM);
  const int count = static_cast<int>(kCylinderDensity * (hi - lo).prod());
  // Track kept 1.6 m clear of trunks (the lateral weave is within 1.5 m).
  const test::Scene scene = test::Scene::random(kSceneSeed, count, lo, hi, track, 1.6, true);
  std::printf("period %.2f s, budget %zu B (streams), %d trunks, seed %llu\n", period_s, budget,
              count, static_cast<unsigned long long>(kSceneSeed));
  std::printf("%8s %10s %8s %10s %10s %10s | %10s %10s\n", "speed", "updates", "mean B", "max B",
              "B/s", "pending", "unbudg B/s", "unbudg max");
  for (const double speed : {1.0, 2.0, 4.0}) {
    const Figures f = fly(scene, speed, period_s, budget);
    const Figures u = fly(scene, speed, period_s, SIZE_MAX);
    std::printf("%6.1f m/s %10zu %8.0f %10zu %10.0f %10zu | %10.0f %10zu\n", speed, f.updates,
                f.mean_bytes, f.max_bytes, f.bytes_per_s, f.deferred_at_end, u.bytes_per_s,
                u.max_bytes);
  }
  return 0;
}
