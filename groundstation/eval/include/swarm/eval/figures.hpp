// Figures of one run, PNG via OpenCV (top-down, x east to the right, y north
// up):
// - map (paper Fig. 5): obstacles, the straight route and the central UAV's
//   global reference, each UAV's flown path, formation snapshots with edges
//   every snapshot_period_s, the covered area shaded;
// - tour (paper Fig. 4): every POI with prize and window, the planned tour
//   in order, planned and actual arrival when the report has them;
// - formation deviation e_i(t) over time, one curve per non-central UAV.
#pragma once

#include <string>

#include "swarm/eval/run_coverage.hpp"
#include "swarm/eval/run_data.hpp"

namespace swarm::eval {

struct FigureOptions {
  double pixels_per_m = 20.0;       // px per metre of the map figures
  int max_image_side_px = 2400;     // px; the scale shrinks to fit
  int min_image_side_px = 1000;     // px; small areas are magnified so that labels fit
  double snapshot_period_s = 10.0;  // s simulated between formation snapshots
  int plot_width_px = 1200;         // px, formation deviation plot
  int plot_height_px = 500;         // px
};

struct FigureFiles {
  std::string map_png;
  std::string tour_png;
  std::string formation_png;
};

// Writes <out_dir>/<prefix>map.png, <prefix>tour.png and
// <prefix>formation_deviation.png. Throws std::runtime_error when a file
// cannot be written.
FigureFiles render_figures(const RunData& run, const RunCoverage& coverage,
                           const FigureOptions& options, const std::string& out_dir,
                           const std::string& prefix);

}  // namespace swarm::eval
