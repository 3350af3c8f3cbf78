# The same mission as example_mission.csv, in YAML.
home: [0, 0, 2]
start_time_s: 0
area: {min: [-5, -5, 0], max: [65, 30, 30]}
pois:
  - {id: 1, name: bridge, position: [10, 5, 3], prize: 10, window_open_s: 0, window_close_s: 120, service_s: 5}
  - {id: 2, name: school, position: [20, 20, 3], prize: 10, window_open_s: 20, window_close_s: 160, service_s: 5}
  - {id: 3, name: hospital, position: [35, 8, 4], prize: 20, window_open_s: 30, window_close_s: 200, service_s: 8}
  - {id: 4, name: substation, position: [45, 22, 3], prize: 20, window_open_s: 60, window_close_s: 240, service_s: 5}
  - {id: 5, name: warehouse, position: [55, 12, 3], prize: 5, window_open_s: 80, window_close_s: 300, service_s: 5}
  - {id: 6, name: water-tower, position: [28, 15, 5], prize: 10, window_open_s: 40, window_close_s: 260, service_s: 5}
