# Unit tests of common/vehicle (swarm_vehicle).
swarm_add_test(NAME test_vehicle_params SOURCES test_vehicle_params.cpp
  LIBS swarm_vehicle LABELS unit)
