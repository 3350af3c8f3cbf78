# Generator input of paper_forest.yaml (the paper's Sec. V world): 110
# vertical cylinders of radius 0.5-0.8 m in a 60 m x 25 m area, at least
# min_gap_m apart (surface to surface) so a 0.3 m-radius UAV passes between
# any two, none inside the keep-out discs around home and the POIs.
# Regenerate:
#   swarm-worldgen --config config/worlds/paper_forest.gen.yaml \
#                  --output config/worlds/paper_forest.yaml
# The POI keep-out centres below must match the mission's POI file.
name: paper_forest
seed: 20250101
area_min: [0.0, 0.0]
area_max: [60.0, 25.0]
cylinder_count: 110
radius_min_m: 0.5
radius_max_m: 0.8
height_m: 8.0
uav_radius_m: 0.3
min_gap_m: 0.8
# Home outside the forest's west edge; the disc leaves room for the 4 m
# square formation (corners 2.83 m from the centre) plus margin.
home: [-3.0, 12.5, 0.0]
home_keep_out_radius_m: 5.0
# A UAV hovering at a POI in formation sits up to 2.83 m from its centre.
poi_keep_out:
  - {label: poi_1, x: 10.0, y: 5.0, radius: 3.5}
  - {label: poi_2, x: 20.0, y: 19.0, radius: 3.5}
  - {label: poi_3, x: 30.0, y: 7.0, radius: 3.5}
  - {label: poi_4, x: 40.0, y: 18.0, radius: 3.5}
  - {label: poi_5, x: 50.0, y: 6.0, radius: 3.5}
  - {label: poi_6, x: 56.0, y: 20.0, radius: 3.5}
bounds_margin_m: 10.0
ceiling_m: 20.0
coordinate_resolution_m: 0.0001
