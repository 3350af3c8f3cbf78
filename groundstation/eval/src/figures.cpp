#include "swarm/eval/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "swarm/metrics/deviation_series.hpp"

namespace swarm::eval {
namespace {

// Colours (OpenCV BGR), after the paper's Fig. 5.
const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kObstacle(190, 110, 30);        // blue tiles
const cv::Scalar kCovered(170, 245, 255);        // yellow coverage
const cv::Scalar kGlobalPath(180, 105, 255);     // pink global path
const cv::Scalar kStraightRoute(150, 150, 150);  // grey straight legs
const cv::Scalar kFormation(0, 110, 0);          // dark green formation edges
const cv::Scalar kPoi(40, 40, 220);              // red POIs
const cv::Scalar kText(30, 30, 30);
const cv::Scalar kGrid(225, 225, 225);
// Flown paths, one colour per UAV (cycled).
const cv::Scalar kUavColours[] = {{200, 60, 0},  {0, 140, 255}, {160, 0, 160}, {0, 160, 160},
                                  {90, 90, 200}, {0, 90, 40},   {200, 0, 90},  {60, 60, 60}};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
// Hershey font scales (1.0 is about 22 px tall) and the legend's line pitch.
constexpr double kSmallText = 0.45;
constexpr double kNormalText = 0.5;
constexpr double kTitleText = 0.55;
constexpr int kLinePitch_px = 18;
constexpr int kLabelGap_px = 12;       // px between a marker and its label
constexpr double kMapMargin_m = 3.0;   // m of empty border around what is drawn
constexpr double kArrowTip_px = 14.0;  // px, arrow heads of the tour

cv::Scalar uav_colour(uint16_t id) {
  return kUavColours[static_cast<std::size_t>(id) % (sizeof(kUavColours) / sizeof(kUavColours[0]))];
}

std::string fixed(double v, int digits) {
  char b[48];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

// World (x, y) to image pixels, north up.
class MapFrame {
 public:
  MapFrame(Eigen::Vector2d lo, Eigen::Vector2d hi, const FigureOptions& o) : lo_(lo), hi_(hi) {
    const Eigen::Vector2d size = hi - lo;
    const double longest = std::max(size.x(), size.y());
    scale_ = std::min(std::max(o.pixels_per_m, o.min_image_side_px / longest),
                      o.max_image_side_px / longest);
    width_ = std::max(1, static_cast<int>(std::ceil(size.x() * scale_)));
    height_ = std::max(1, static_cast<int>(std::ceil(size.y() * scale_)));
  }
  cv::Point px(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::lround((p.x() - lo_.x()) * scale_)),
            static_cast<int>(std::lround((hi_.y() - p.y()) * scale_))};
  }
  Eigen::Vector2d world(int u, int v) const {
    return {lo_.x() + (u + 0.5) / scale_, hi_.y() - (v + 0.5) / scale_};
  }
  int radius_px(double r_m) const {
    return std::max(1, static_cast<int>(std::lround(r_m * scale_)));
  }
  double scale() const { return scale_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Eigen::Vector2d lo_, hi_;
  double scale_ = 1.0;
  int width_ = 1, height_ = 1;
};

std::map<uint16_t, std::vector<const truthlog::StateRecord*>> flown_states(const RunData& run) {
  std::map<uint16_t, std::vector<const truthlog::StateRecord*>> out;
  for (const truthlog::StateRecord& s : run.truth.states) out[s.uav_id].push_back(&s);
  return out;
}

MapFrame make_frame(const RunData& run, const FigureOptions& o) {
  Eigen::Vector2d lo = run.home.head<2>(), hi = run.home.head<2>();
  auto add = [&](const Eigen::Vector2d& p, double r) {
    lo = lo.cwiseMin(p - Eigen::Vector2d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector2d::Constant(r));
  };
  for (const truthlog::StateRecord& s : run.truth.states) add(s.position.head<2>(), 0.0);
  for (const RouteStop& s : run.pois) add(s.position.head<2>(), 0.0);
  for (const world::Cylinder& c : run.world.cylinders) add({c.x, c.y}, c.radius);
  for (const world::Box& b : run.world.boxes) {
    add(b.min.head<2>(), 0.0);
    add(b.max.head<2>(), 0.0);
  }
  lo.array() -= kMapMargin_m;
  hi.array() += kMapMargin_m;
  return MapFrame(lo, hi, o);
}

void draw_obstacles(cv::Mat& img, const MapFrame& f, const world::WorldSpec& world) {
  for (const world::Cylinder& c : world.cylinders) {
    cv::circle(img, f.px({c.x, c.y}), f.radius_px(c.radius), kObstacle, cv::FILLED, cv::LINE_AA);
  }
  for (const world::Box& b : world.boxes) {
    cv::rectangle(img, f.px(b.min.head<2>()), f.px(b.max.head<2>()), kObstacle, cv::FILLED);
  }
}

void draw_scale_bar(cv::Mat& img, const MapFrame& f) {
  const double length_m = f.width() / f.scale() > 40.0 ? 10.0 : 5.0;
  const cv::Point a(15, img.rows - 20);
  const cv::Point b(a.x + static_cast<int>(length_m * f.scale()), a.y);
  cv::line(img, a, b, kText, 2);
  cv::putText(img, fixed(length_m, 0) + " m", {a.x, a.y - 8}, kFont, kNormalText, kText, 1,
              cv::LINE_AA);
}

void write_png(const cv::Mat& img, const std::string& path) {
  if (!cv::imwrite(path, img)) throw std::runtime_error(path + ": cannot write the figure");
}

void render_map(const RunData& run, const RunCoverage& coverage, const FigureOptions& o,
                const std::string& path) {
  const MapFrame f = make_frame(run, o);
  cv::Mat img(f.height(), f.width(), CV_8UC3, kBackground);
  // Covered area: the flown raster, sampled at each pixel centre.
  const metrics::CoverageRaster& raster = coverage.flown;
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) {
      const Eigen::Vector2d w = f.world(u, v);
      const int ix =
          static_cast<int>(std::floor((w.x() - raster.min_corner().x()) / raster.resolution_m()));
      const int iy =
          static_cast<int>(std::floor((w.y() - raster.min_corner().y()) / raster.resolution_m()));
      if (ix >= 0 && iy >= 0 && ix < raster.width() && iy < raster.height() &&
          raster.covered(ix, iy)) {
        img.at<cv::Vec3b>(v, u) =
            cv::Vec3b(static_cast<uchar>(kCovered[0]), static_cast<uchar>(kCovered[1]),
                      static_cast<uchar>(kCovered[2]));
      }
    }
  }
  draw_obstacles(img, f, run.world);
  // The straight route and the central UAV's global reference.
  const std::vector<Eigen::Vector3d> route = straight_route(run);
  for (std::size_t k = 0; k + 1 < route.size(); ++k) {
    cv::line(img, f.px(route[k].head<2>()), f.px(route[k + 1].head<2>()), kStraightRoute, 1,
             cv::LINE_AA);
  }
  auto central_refs = run.references.find(run.central_id);
  if (central_refs != run.references.end()) {
    std::vector<cv::Point> pts;
    for (const metrics::ReferenceSample& r : central_refs->second) {
      if (r.global_valid) pts.push_back(f.px(r.global.head<2>()));
    }
    if (pts.size() > 1) cv::polylines(img, pts, false, kGlobalPath, 2, cv::LINE_AA);
  }
  const auto states = flown_states(run);
  for (const auto& [id, rows] : states) {
    std::vector<cv::Point> pts;
    for (const truthlog::StateRecord* s : rows) pts.push_back(f.px(s->position.head<2>()));
    if (pts.size() > 1) cv::polylines(img, pts, false, uav_colour(id), 1, cv::LINE_AA);
  }
  // Formation snapshots: positions at equal times, edges from the central UAV
  // to each member and around the members in slot (id) order.
  double route_start = 0.0, route_end = -1.0;
  if (central_refs != run.references.end()) {
    for (const metrics::ReferenceSample& r : central_refs->second) {
      if (!r.global_valid) continue;
      if (route_end < route_start) route_start = r.time;
      route_end = r.time;
    }
  }
  for (double t = route_start; t <= route_end; t += o.snapshot_period_s) {
    std::map<uint16_t, Eigen::Vector2d> at;
    for (const auto& [id, rows] : states) {
      auto it = std::lower_bound(
          rows.begin(), rows.end(), t,
          [](const truthlog::StateRecord* s, double time) { return s->time < time; });
      if (it != rows.end()) at[id] = (*it)->position.head<2>();
    }
    auto centre = at.find(run.central_id);
    if (centre == at.end()) continue;
    std::vector<Eigen::Vector2d> members;
    for (const auto& [id, p] : at) {
      if (id == run.central_id) continue;
      members.push_back(p);
      cv::line(img, f.px(centre->second), f.px(p), kFormation, 1, cv::LINE_AA);
    }
    for (std::size_t i = 0; members.size() > 2 && i < members.size(); ++i) {
      cv::line(img, f.px(members[i]), f.px(members[(i + 1) % members.size()]), kFormation, 1,
               cv::LINE_AA);
    }
    for (const auto& [id, p] : at)
      cv::circle(img, f.px(p), 3, uav_colour(id), cv::FILLED, cv::LINE_AA);
  }
  for (const RouteStop& s : run.route) {
    cv::circle(img, f.px(s.position.head<2>()), 5, kPoi, cv::FILLED, cv::LINE_AA);
  }
  cv::circle(img, f.px(run.home.head<2>()), 6, kText, 2, cv::LINE_AA);
  int y = 0;
  const char* legend[] = {"obstacles: blue", "covered area: yellow", "straight route: grey",
                          "global path (central): pink", "POIs: red, home: black ring"};
  for (const char* line : legend) {
    y += kLinePitch_px;
    cv::putText(img, line, {10, y}, kFont, kSmallText, kText, 1, cv::LINE_AA);
  }
  y += kLinePitch_px;
  cv::putText(img, "formation every " + fixed(o.snapshot_period_s, 0) + " s: green", {10, y}, kFont,
              kSmallText, kFormation, 1, cv::LINE_AA);
  for (const auto& [id, rows] : states) {
    y += kLinePitch_px;
    cv::putText(img, "UAV " + std::to_string(id) + (id == run.central_id ? " (central)" : ""),
                {10, y}, kFont, kSmallText, uav_colour(id), 1, cv::LINE_AA);
  }
  draw_scale_bar(img, f);
  write_png(img, path);
}

void render_tour(const RunData& run, const FigureOptions& o, const std::string& path) {
  const MapFrame f = make_frame(run, o);
  cv::Mat img(f.height(), f.width(), CV_8UC3, kBackground);
  draw_obstacles(img, f, run.world);
  // Faint obstacles: the tour is the subject here.
  cv::addWeighted(img, 0.25, cv::Mat(img.size(), img.type(), kBackground), 0.75, 0.0, img);
  const std::vector<Eigen::Vector3d> route = straight_route(run);
  for (std::size_t k = 0; k + 1 < route.size(); ++k) {
    const cv::Point a = f.px(route[k].head<2>()), b = f.px(route[k + 1].head<2>());
    const double length_px = std::max(1.0, std::hypot(b.x - a.x, b.y - a.y));
    // Arrow head of kArrowTip_px whatever the leg's length, at mid-leg so
    // that the POI markers do not hide it.
    const cv::Point mid((a.x + b.x) / 2, (a.y + b.y) / 2);
    cv::line(img, a, b, kGlobalPath, 2, cv::LINE_AA);
    cv::arrowedLine(img, a, mid, kGlobalPath, 2, cv::LINE_AA, 0, 2.0 * kArrowTip_px / length_px);
  }
  std::map<unsigned, std::size_t> order;
  for (std::size_t k = 0; k < run.route.size(); ++k) order[run.route[k].poi_id] = k + 1;
  std::map<unsigned, const ReportedPoi*> reported;
  if (run.report) {
    for (const ReportedPoi& p : run.report->pois) reported[p.poi_id] = &p;
  }
  for (const RouteStop& s : run.pois) {
    const cv::Point c = f.px(s.position.head<2>());
    const bool on_tour = order.count(s.poi_id) > 0;
    cv::circle(img, c, 8, kPoi, on_tour ? cv::FILLED : 2, cv::LINE_AA);
    std::string title = "POI " + std::to_string(s.poi_id) + (s.name.empty() ? "" : " " + s.name);
    if (on_tour) title += " (#" + std::to_string(order[s.poi_id]) + ")";
    std::string window =
        "prize " + fixed(s.prize, 0) + ", TW " + fixed(s.window_open_s, 0) + "-" +
        (s.window_close_s >= 1.0e6 ? std::string("open") : fixed(s.window_close_s, 0)) + " s";
    std::string arrival;
    auto it = reported.find(s.poi_id);
    if (it != reported.end()) {
      arrival =
          "planned " + fixed(it->second->planned_s, 0) + " s, arrived " +
          (it->second->arrival_s ? fixed(*it->second->arrival_s, 0) + " s" : std::string("never")) +
          (it->second->in_window ? "" : " (outside)");
    } else if (!on_tour) {
      arrival = "not on the tour";
    }
    // Labels right of the POI, or left of it near the right border.
    int widest = 0;
    for (const std::string* t : {&title, &window, &arrival}) {
      int baseline = 0;
      widest = std::max(widest, cv::getTextSize(*t, kFont, kNormalText, 1, &baseline).width);
    }
    const int x = c.x + kLabelGap_px + widest < img.cols ? c.x + kLabelGap_px
                                                         : std::max(0, c.x - kLabelGap_px - widest);
    cv::putText(img, title, {x, c.y - kLabelGap_px / 2}, kFont, kNormalText, kText, 1, cv::LINE_AA);
    cv::putText(img, window, {x, c.y + kLabelGap_px}, kFont, kSmallText, kText, 1, cv::LINE_AA);
    if (!arrival.empty())
      cv::putText(img, arrival, {x, c.y + kLabelGap_px + kLinePitch_px}, kFont, kSmallText, kText,
                  1, cv::LINE_AA);
  }
  cv::circle(img, f.px(run.home.head<2>()), 8, kText, 2, cv::LINE_AA);
  cv::putText(img, "home", f.px(run.home.head<2>()) + cv::Point(10, 5), kFont, kNormalText, kText,
              1, cv::LINE_AA);
  std::string caption = "tour: " + std::to_string(run.route.size()) + " of " +
                        std::to_string(run.pois.size()) + " POIs";
  if (run.report) {
    caption += ", prize " + fixed(run.report->prize_collected(), 0) + " of " +
               fixed(run.report->prize_planned(), 0) + " planned, " +
               std::to_string(run.report->pois_in_window()) + " in their window";
  }
  cv::putText(img, caption, {10, 20}, kFont, kTitleText, kText, 1, cv::LINE_AA);
  draw_scale_bar(img, f);
  write_png(img, path);
}

void render_formation_plot(const RunData& run, const FigureOptions& o, const std::string& path) {
  const auto series = metrics::deviation_series(run.truth, run.references, central_timeline(run));
  cv::Mat img(o.plot_height_px, o.plot_width_px, CV_8UC3, kBackground);
  const int left = 70, right = 150, top = 40, bottom = 50;
  const int w = img.cols - left - right, h = img.rows - top - bottom;
  double t0 = 0.0, t1 = 1.0, e_max = 0.1;
  bool any = false;
  for (const auto& [id, s] : series) {
    if (id == run.central_id) continue;
    for (const metrics::DeviationSample& d : s.samples) {
      if (!d.has_formation) continue;
      t0 = any ? std::min(t0, d.time) : d.time;
      t1 = any ? std::max(t1, d.time) : d.time;
      e_max = std::max(e_max, d.formation_m);
      any = true;
    }
  }
  if (t1 <= t0) t1 = t0 + 1.0;
  // Round the axis up to 1, 2 or 5 x 10^k.
  const double magnitude = std::pow(10.0, std::floor(std::log10(e_max)));
  const double steps[] = {1.0, 2.0, 5.0, 10.0};
  double axis_max = 10.0 * magnitude;
  for (double s : steps) {
    if (s * magnitude >= e_max) {
      axis_max = s * magnitude;
      break;
    }
  }
  auto to_px = [&](double t, double e) {
    return cv::Point(left + static_cast<int>(std::lround((t - t0) / (t1 - t0) * w)),
                     top + h - static_cast<int>(std::lround(e / axis_max * h)));
  };
  constexpr int kTicks = 5;
  for (int k = 0; k <= kTicks; ++k) {
    const double e = axis_max * k / kTicks;
    const double t = t0 + (t1 - t0) * k / kTicks;
    cv::line(img, to_px(t0, e), to_px(t1, e), kGrid, 1);
    cv::line(img, to_px(t, 0.0), to_px(t, axis_max), kGrid, 1);
    cv::putText(img, fixed(e, 2), to_px(t0, e) + cv::Point(-55, 5), kFont, kSmallText, kText, 1,
                cv::LINE_AA);
    cv::putText(img, fixed(t, 0), to_px(t, 0.0) + cv::Point(-12, 20), kFont, kSmallText, kText, 1,
                cv::LINE_AA);
  }
  cv::rectangle(img, to_px(t0, axis_max), to_px(t1, 0.0), kText, 1);
  cv::putText(img, "formation deviation |  ||p_i - p_c|| - d0_i  |  (m) over simulation time (s)",
              {left, 25}, kFont, kTitleText, kText, 1, cv::LINE_AA);
  int legend_y = top + 10;
  for (const auto& [id, s] : series) {
    if (id == run.central_id) continue;
    std::vector<cv::Point> pts;
    for (const metrics::DeviationSample& d : s.samples) {
      if (d.has_formation) pts.push_back(to_px(d.time, d.formation_m));
    }
    if (pts.size() > 1) cv::polylines(img, pts, false, uav_colour(id), 1, cv::LINE_AA);
    cv::line(img, {img.cols - right + 15, legend_y}, {img.cols - right + 40, legend_y},
             uav_colour(id), 2);
    cv::putText(img, "UAV " + std::to_string(id), {img.cols - right + 45, legend_y + 5}, kFont,
                kSmallText, kText, 1, cv::LINE_AA);
    legend_y += 20;
  }
  write_png(img, path);
}

}  // namespace

FigureFiles render_figures(const RunData& run, const RunCoverage& coverage,
                           const FigureOptions& options, const std::string& out_dir,
                           const std::string& prefix) {
  const std::filesystem::path dir(out_dir);
  FigureFiles files{(dir / (prefix + "map.png")).string(), (dir / (prefix + "tour.png")).string(),
                    (dir / (prefix + "formation_deviation.png")).string()};
  render_map(run, coverage, options, files.map_png);
  render_tour(run, options, files.tour_png);
  render_formation_plot(run, options, files.formation_png);
  return files;
}

}  // namespace swarm::eval
