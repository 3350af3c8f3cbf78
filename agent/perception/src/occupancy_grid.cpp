#include "swarm/perception/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::perception {
namespace {

float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

}  // namespace

LogOddsModel LogOddsModel::from(const IntegrationParams& params) {
  return LogOddsModel{logit(params.prob_hit), logit(params.prob_miss), logit(params.clamp_min),
                      logit(params.clamp_max), logit(params.occupied_threshold)};
}

OccupancyGrid::OccupancyGrid(const WindowGeometry& geometry, const LogOddsModel& model)
    : geometry_(geometry),
      model_(model),
      log_odds_(geometry.voxel_count(), 0.0f),
      flags_(geometry.voxel_count(), static_cast<std::uint8_t>(VoxelClass::kUnknown)) {}

bool OccupancyGrid::observe(std::size_t index, float delta) {
  const float value = std::clamp(log_odds_[index] + delta, model_.min, model_.max);
  log_odds_[index] = value;
  const auto new_class =
      value > model_.occupied_threshold ? VoxelClass::kOccupied : VoxelClass::kFree;
  const std::uint8_t old_flags = flags_[index];
  if ((old_flags & kClassMask) == static_cast<std::uint8_t>(new_class)) return false;
  flags_[index] =
      static_cast<std::uint8_t>((old_flags & ~kClassMask) | static_cast<std::uint8_t>(new_class));
  return true;
}

bool OccupancyGrid::set_class(std::size_t index, VoxelClass voxel_class) {
  const VoxelClass old = this->voxel_class(index);
  switch (voxel_class) {
    case VoxelClass::kUnknown:
      log_odds_[index] = 0.0f;
      break;
    case VoxelClass::kFree:
      log_odds_[index] = model_.min;
      break;
    case VoxelClass::kOccupied:
      log_odds_[index] = model_.max;
      break;
  }
  flags_[index] = static_cast<std::uint8_t>((flags_[index] & ~kClassMask) |
                                            static_cast<std::uint8_t>(voxel_class));
  return old != voxel_class;
}

void OccupancyGrid::shift_to(const Eigen::Vector3i& new_origin) {
  geometry_.for_each_entering(geometry_.origin(), new_origin, [this](std::size_t index) {
    log_odds_[index] = 0.0f;
    flags_[index] = static_cast<std::uint8_t>(VoxelClass::kUnknown);
  });
  geometry_.set_origin(new_origin);
}

}  // namespace swarm::perception
