// Adapter: the perception ESDF (trilinear distance and gradient) as the
// planner's DistanceField. Holds a reference: the ESDF must outlive it and
// must not be updated while a replan runs.
#pragma once

#include "swarm/perception/esdf.hpp"
#include "swarm/planner/distance_field.hpp"

namespace swarm::planner {

class EsdfDistanceField final : public DistanceField {
 public:
  explicit EsdfDistanceField(const perception::Esdf& esdf) : esdf_(esdf) {}

  // Outside the ESDF window the field is the value at the nearest point of
  // the window (esdf.hpp), so the gradient's clamped components are zero:
  // the planner neither attracts nor repels along them.
  DistanceQuery query(const Eigen::Vector3d& position) const override {
    const perception::DistanceSample s = esdf_.distance_and_gradient(position);
    return {s.distance, s.gradient};
  }

 private:
  const perception::Esdf& esdf_;
};

}  // namespace swarm::planner
