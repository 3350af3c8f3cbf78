# The console test's world (console_mission.yaml): five thin trunks beside
# the swarm's leg from home (0, 0) to POI 1 at (6, 0), each at least 1.7 m
# from every formation slot on the leg, the hover and the way home (the
# formation's members fly 2.83 m from the central UAV). The agents' cameras
# see the two at x = 5 first, the three beyond POI 1 when the swarm gets
# there, so that the console's explored layer grows during the flight.
name: console_world
ground_height_m: 0.0
bounds: {min: [-100.0, -100.0, 0.0], max: [100.0, 100.0, 50.0]}
home: [0.0, 0.0, 0.0]
keep_out: []
cylinders:
  - {x: 5.0, y: 5.0, radius: 0.3, height: 6.0}
  - {x: 5.0, y: -5.0, radius: 0.3, height: 6.0}
  - {x: 10.5, y: 3.5, radius: 0.3, height: 6.0}
  - {x: 11.0, y: -1.0, radius: 0.3, height: 6.0}
  - {x: 10.5, y: -4.0, radius: 0.3, height: 6.0}
boxes: []
