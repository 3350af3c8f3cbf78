# Unit tests of common/metrics (swarm_metrics) on synthetic logs with
# hand-computed answers.
swarm_add_test(NAME test_metrics
  SOURCES test_deviation.cpp test_central_timeline.cpp test_coverage_raster.cpp test_clearance.cpp test_mission_events.cpp
          test_replan_log.cpp test_poi_arrivals.cpp test_polyline_distance.cpp
  LIBS swarm_metrics LABELS unit)
