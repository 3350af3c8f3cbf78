// The simulated world: every UAV's 6-DOF physics, ground contact, collision
// detection, failsafe landings, depth cameras and measurement noise, advanced
// one control tick at a time. No DDS, no wall clock: given the same
// parameters, seed and command sequence the results are bit-identical.
//
//   Simulation sim(params, world, vehicle, spawns);
//   for (;;) {
//     for (id : sim.uav_ids()) { publish(sim.measured(id)); if (sim.depth_due(id))
//     publish(sim.render_depth(id)); }
//     ... sim.set_rotor_speed_command(id, speeds) for every answering agent ...
//     for (const SimEvent& e : sim.step()) publish(e);
//   }
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "swarm/simworld/depth_renderer.hpp"
#include "swarm/simworld/failsafe_controller.hpp"
#include "swarm/simworld/multirotor_model.hpp"
#include "swarm/simworld/obstacle_map.hpp"
#include "swarm/simworld/seeded_random.hpp"
#include "swarm/simworld/sim_types.hpp"
#include "swarm/simworld/simulation_params.hpp"
#include "swarm/vehicle/vehicle_params.hpp"
#include "swarm/world/world_spec.hpp"

namespace swarm::simworld {

using vehicle::VehicleParams;

class Simulation {
 public:
  // Validates everything (params, world, vehicle, unique finite spawns) and
  // throws ConfigError on a problem. Spawns at or below the vehicle's landed
  // height stand on the ground; higher ones start in free flight with the
  // rotors stopped.
  Simulation(SimulationParams params, world::WorldSpec world, VehicleParams vehicle,
             std::vector<Spawn> spawns);

  double control_dt() const { return 1.0 / params_.control_rate_hz; }
  double physics_dt() const { return 1.0 / params_.physics_rate_hz; }
  double time() const { return time_; }
  uint64_t tick() const { return tick_; }
  std::vector<uint16_t> uav_ids() const;  // ascending
  bool has_uav(uint16_t uav_id) const { return index_.count(uav_id) > 0; }

  // Holds the command until the next call. False for an unknown id, a wrong
  // rotor count or a non-finite value; never throws. Values are clamped to
  // [0, max rotor speed]. Ignored for crashed and failed UAVs.
  bool set_rotor_speed_command(uint16_t uav_id, std::span<const double> rad_per_s);
  // Hands the UAV to the built-in failsafe (descend, land, motors off). The
  // kFailed event comes with the next step(). Unknown ids are ignored.
  void declare_failed(uint16_t uav_id);
  // Hands a failed UAV back to its agent (a rejoin, docs/resilience.md) as
  // it lies: only once the failsafe has landed it and it has not crashed, so
  // the agent takes over a body at rest on the ground. The rotor command
  // is cleared (motors stay off until the agent's first command). False,
  // and nothing changes, otherwise or for an unknown id.
  bool readmit(uint16_t uav_id);

  // Advances one control tick (physics substeps inside) and returns the
  // events of the tick, in order.
  std::vector<SimEvent> step();

  // Ground truth at time(). Throws std::out_of_range for an unknown id.
  const UavState& truth(uint16_t uav_id) const;
  // Truth plus the configured GPS/IMU-like noise (== truth when disabled).
  // Draws from the UAV's own noise stream: call it once per tick per UAV
  // for reproducible runs. Throws std::out_of_range for an unknown id.
  UavState measured(uint16_t uav_id);

  bool depth_due(uint16_t uav_id) const;
  // Renders the UAV's camera now and schedules the next frame one camera
  // period later. Throws std::out_of_range for an unknown id.
  DepthImage render_depth(uint16_t uav_id);

  // Scenario/test hook: replaces position, velocity, orientation, angular
  // velocity, rotor speeds and the landed/crashed/failsafe flags. False for
  // an unknown id, a wrong rotor count or non-finite values.
  bool set_state(uint16_t uav_id, const UavState& state);

  const SimulationParams& params() const { return params_; }
  const world::WorldSpec& world() const { return world_; }
  const VehicleParams& vehicle() const { return model_.vehicle(); }
  const Eigen::Vector3d& wind() const { return wind_; }
  // Collision events (obstacle, UAV, ground) reported so far.
  int collision_count() const { return collision_count_; }

 private:
  struct Uav {
    uint16_t id = 0;
    FlightState flight;
    RotorVector command;
    bool landed = false;
    bool crashed = false;
    bool failsafe = false;
    std::vector<int> obstacle_contacts;  // obstacle indices in contact now
    UavState truth;
    SeededRandom state_noise;
    SeededRandom depth_noise;
    double next_depth_time = 0.0;  // s
  };

  Uav& uav(uint16_t uav_id);
  const Uav& uav(uint16_t uav_id) const;
  void update_wind();
  void integrate(Uav& u, double dt, std::vector<SimEvent>& events);
  void resolve_ground(Uav& u, std::vector<SimEvent>& events);
  void detect_obstacle_contacts(Uav& u, std::vector<SimEvent>& events);
  void detect_uav_contacts(std::vector<SimEvent>& events);
  void crash(Uav& u, const char* cause, std::vector<SimEvent>& events);
  SimEvent make_event(SimEvent::Kind kind, const Uav& u) const;
  void refresh_truth(Uav& u);
  double contact_height() const;

  SimulationParams params_;
  world::WorldSpec world_;
  MultirotorModel model_;
  FailsafeController failsafe_;
  ObstacleMap obstacles_;
  DepthRenderer renderer_;
  std::vector<Uav> uavs_;                  // ascending id
  std::map<uint16_t, std::size_t> index_;  // id -> position in uavs_
  std::vector<uint8_t> uav_contacts_;      // row-major pair matrix, 1 = in contact
  SeededRandom gust_random_;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();  // m/s, deviation from the mean wind
  Eigen::Vector3d wind_ = Eigen::Vector3d::Zero();  // m/s, current wind
  std::vector<SimEvent> pending_events_;
  uint64_t tick_ = 0;
  double time_ = 0.0;
  int collision_count_ = 0;
};

}  // namespace swarm::simworld
