# An empty world: ground plane only (tests, tuning, free flight).
name: empty
ground_height_m: 0.0
bounds: {min: [-100.0, -100.0, 0.0], max: [100.0, 100.0, 50.0]}
home: [0.0, 0.0, 0.0]
keep_out: []
cylinders: []
boxes: []
