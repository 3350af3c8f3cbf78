# AscTec Hummingbird quadrotor as modelled by RotorS (Furrer, Burri, Achtelik,
# Siegwart, "RotorS - A Modular Gazebo MAV Simulator Framework", 2016).
# Source: ethz-asl/rotors_simulator, rotors_description/urdf/hummingbird.xacro
# (mass, inertia, arm length, motor/moment constants, time constants, max
# rotor velocity, rotor drag and rolling moment coefficients) and
# rotors_control/resource/hummingbird.yaml (rotor angles and directions).
# body_radius_m is the paper's UAV radius; landed_height_m is ours (half the
# 0.12 m body height plus landing gear). Conventions:
# common/vehicle/include/swarm/vehicle/vehicle_params.hpp.
name: hummingbird
mass_kg: 0.68
inertia_diag_kg_m2: [0.007, 0.007, 0.012]
motor_constant_n_s2: 8.54858e-06
moment_constant_m: 0.016
time_constant_up_s: 0.0125
time_constant_down_s: 0.025
max_rotor_speed_rad_s: 838.0
rotor_drag_coefficient_n_s_m: 8.06428e-05
rolling_moment_coefficient_n_s: 1.0e-06
body_drag_coefficient_kg_m: 0.0
body_radius_m: 0.3
landed_height_m: 0.07
# direction: +1 counter-clockwise, -1 clockwise, seen from above.
rotors:
  - {angle_rad: 0.0, arm_length_m: 0.17, direction: -1}             # front
  - {angle_rad: 1.5707963267948966, arm_length_m: 0.17, direction: 1}   # left
  - {angle_rad: 3.141592653589793, arm_length_m: 0.17, direction: -1}   # back
  - {angle_rad: -1.5707963267948966, arm_length_m: 0.17, direction: 1}  # right
