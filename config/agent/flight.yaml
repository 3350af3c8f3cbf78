# Flight math of every agent (agent_core, swarm::agent::AgentFlightParams).
# Every key is optional (the defaults are in the headers, with units); an
# unknown or out-of-range key stops the agent with a message naming it.

# SE(3) geometric tracking controller (Lee, Leok & McClamroch 2010) with the
# RotorS hummingbird gains (rotors_gazebo/resource/lee_controller_hummingbird.yaml).
controller:
  position_gain: [6.0, 6.0, 6.0]          # N/m,        each in [0, 100], > 0
  velocity_gain: [4.7, 4.7, 4.7]          # N s/m,      each in [0, 100], > 0
  attitude_gain: [3.0, 3.0, 0.035]        # N m/rad,    each in [0, 100], > 0
  angular_rate_gain: [0.52, 0.52, 0.025]  # N m s/rad,  each in [0, 100], > 0
  position_integral_gain: [0.0, 0.0, 0.0] # N/(m s),    [0, 100]; 0 = off
  max_integral_force_n: 1.0               # N,          [0, 100]
  max_tilt_rad: 0.7                       # rad,        [0.05, 1.4]
  min_thrust_fraction: 0.05               # of max thrust, [0, 0.5]
  max_thrust_fraction: 0.95               # of max thrust, [0.5, 1]
  rotor_drag_compensation: true

# Global reference: min-snap (Richter, Bry & Roy 2016) with Ipopt segment times.
time_allocation:
  max_speed_mps: 2.0                      # m/s,   [0.1, 30]   (the mission's cruise speed)
  max_acceleration_mps2: 2.0              # m/s^2, [0.1, 30]
  limit_margin: 0.02                      # [0, 0.5] of the limits kept free in the NLP
  window_margin_s: 0.01                   # s, [0, 10] aim inside each time window
  snap_weight: 0.1                        # [0, 100] smoothness vs. total time
  samples_per_segment: 32                 # [8, 4096] constraint samples per segment
  verification_samples_per_segment: 512   # [8, 65536] final dense check
  min_segment_time_s: 0.2                 # s, [0.01, 100]
  max_segment_time_s: 10000.0             # s, [1, 1e6]
  max_iterations: 300                     # [1, 100000] Ipopt iterations
  tolerance: 1.0e-4                       # [1e-12, 0.1] Ipopt tol

# Formation frame: smoothed heading of the central reference.
formation_frame:
  heading_time_constant_s: 1.5            # s,   [0.01, 100]
  min_heading_speed_mps: 0.3              # m/s, [0, 10]
  sample_period_s: 0.01                   # s,   [1e-4, 0.1], <= time constant / 10

# GPS + IMU error-state EKF (used when simworld's sensor noise is on).
# Noise values match simworld's StateNoiseParams defaults (IMU densities =
# per-sample std * sqrt(0.01 s) at the 100 Hz control rate).
estimator:
  accelerometer_noise_density: 0.005      # m/s^2/sqrt(Hz)
  gyro_noise_density: 0.0005              # rad/s/sqrt(Hz)
  gps_position_std_m: 0.02                # m
  gps_velocity_std_mps: 0.02              # m/s
  attitude_std_rad: 0.005                 # rad
  initial_position_std_m: 0.1             # m
  initial_velocity_std_mps: 0.1           # m/s
  initial_attitude_std_rad: 0.05          # rad
  innovation_gate: 16.27                  # chi-square(3) 99.9 %
  max_predict_dt_s: 0.1                   # s
