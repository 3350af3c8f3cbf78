# One trunk beside the start of map_share_flight.yaml's route: 2.5 m ahead
# and 1.5 m north of home, in view of UAV 2 (north) and the central UAV 1
# when the route starts; UAV 3, 3 m south of home and facing +x, has its
# nearest side 58 deg off the camera axis (outside the 45 deg half field of
# view) and flies away from it until the route turns back.
name: map_share_world
ground_height_m: 0.0
bounds: {min: [-30.0, -30.0, 0.0], max: [30.0, 30.0, 20.0]}
home: [0.0, 0.0, 0.0]
keep_out: []
cylinders:
  - {x: 2.5, y: 1.5, radius: 0.25, height: 8}
boxes: []
