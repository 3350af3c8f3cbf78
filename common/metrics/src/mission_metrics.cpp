#include "swarm/metrics/mission_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "swarm/metrics/central_timeline.hpp"
#include "swarm/metrics/deviation_series.hpp"

namespace swarm::metrics {
namespace {

double parse_double(const std::string& s, const std::string& where) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw std::runtime_error(where + ": '" + s + "' is not a finite number");
  }
}

}  // namespace

std::vector<ReferenceSample> read_reference_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open reference log");
  std::string line;
  std::getline(in, line);
  const std::string header =
      "time,uav_id,state,ref_x,ref_y,ref_z,est_x,est_y,est_z,global_valid,global_x,global_y,global_"
      "z";
  if (line != header)
    throw std::runtime_error(path + ":1: unexpected header (want " + header + ")");
  std::vector<ReferenceSample> out;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    const std::string where = path + ":" + std::to_string(line_no);
    if (f.size() != 13)
      throw std::runtime_error(where + ": expected 13 fields, got " + std::to_string(f.size()));
    ReferenceSample r;
    r.time = parse_double(f[0], where);
    r.uav_id = static_cast<uint16_t>(parse_double(f[1], where));
    r.state = f[2];
    r.reference = {parse_double(f[3], where), parse_double(f[4], where), parse_double(f[5], where)};
    r.estimate = {parse_double(f[6], where), parse_double(f[7], where), parse_double(f[8], where)};
    r.global_valid = f[9] == "1";
    r.global = {parse_double(f[10], where), parse_double(f[11], where), parse_double(f[12], where)};
    out.push_back(r);
  }
  return out;
}

MissionMetrics compute_metrics(const truthlog::TruthLog& truth,
                               const std::map<uint16_t, std::vector<ReferenceSample>>& references,
                               const CentralTimeline& central) {
  std::map<uint16_t, double> path_length;
  std::map<uint16_t, Eigen::Vector3d> last;
  for (const truthlog::StateRecord& s : truth.states) {
    auto it = last.find(s.uav_id);
    if (it != last.end()) path_length[s.uav_id] += (s.position - it->second).norm();
    last[s.uav_id] = s.position;
  }
  MissionMetrics m;
  m.central_spans = central.spans();
  for (const truthlog::EventRecord& e : truth.events) {
    if (e.kind.rfind("collision_", 0) == 0) ++m.collisions;
  }
  bool any = false;
  for (const auto& [id, rows] : references) {
    for (const ReferenceSample& r : rows) {
      if (!r.global_valid) continue;
      if (!any || r.time < m.route_start_s) m.route_start_s = r.time;
      if (!any || r.time > m.route_end_s) m.route_end_s = r.time;
      any = true;
    }
  }
  for (const auto& [id, series] : deviation_series(truth, references, central)) {
    UavMetrics u;
    u.uav_id = id;
    u.central = std::any_of(m.central_spans.begin(), m.central_spans.end(),
                            [id](const CentralSpan& s) { return s.central_id == id; });
    u.path_length_m = path_length[id];
    u.desired_distance_m = series.desired_distance_m;
    double form_sum = 0.0, form_pct_sum = 0.0, traj_sum = 0.0, plan_sum = 0.0, cross_sum = 0.0;
    std::size_t form_n = 0;
    for (const DeviationSample& s : series.samples) {
      traj_sum += s.trajectory_m;
      u.traj_dev_max_m = std::max(u.traj_dev_max_m, s.trajectory_m);
      plan_sum += s.plan_m;
      u.plan_dev_max_m = std::max(u.plan_dev_max_m, s.plan_m);
      cross_sum += s.cross_track_m;
      u.cross_track_max_m = std::max(u.cross_track_max_m, s.cross_track_m);
      if (!s.has_formation) continue;
      form_sum += s.formation_m;
      if (s.desired_distance_m > 0) form_pct_sum += 100.0 * s.formation_m / s.desired_distance_m;
      u.formation_dev_max_m = std::max(u.formation_dev_max_m, s.formation_m);
      ++form_n;
    }
    const std::size_t traj_n = series.samples.size();
    u.route_samples = traj_n;
    u.traj_dev_mean_m = traj_n ? traj_sum / static_cast<double>(traj_n) : 0.0;
    u.plan_dev_mean_m = traj_n ? plan_sum / static_cast<double>(traj_n) : 0.0;
    u.cross_track_mean_m = traj_n ? cross_sum / static_cast<double>(traj_n) : 0.0;
    u.formation_dev_mean_m = form_n ? form_sum / static_cast<double>(form_n) : 0.0;
    u.formation_samples = form_n;
    u.formation_dev_mean_pct = form_n ? form_pct_sum / static_cast<double>(form_n) : 0.0;
    m.uavs.push_back(u);
  }
  return m;
}

}  // namespace swarm::metrics
