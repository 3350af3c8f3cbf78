#include "swarm/groundstation/cost_tables.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "swarm/common/config.hpp"

namespace swarm::groundstation {

CostTables make_cost_tables(const MissionInput& mission, double cruise_speed_m_s) {
  if (!(cruise_speed_m_s > 0.0) || !std::isfinite(cruise_speed_m_s)) {
    throw ConfigError("cruise speed must be positive and finite, got " +
                      std::to_string(cruise_speed_m_s));
  }
  CostTables t;
  const int n = static_cast<int>(mission.pois.size()) + 1;
  std::vector<Eigen::Vector3d> position{mission.home};
  std::vector<double> service{0.0};
  t.node_ids.push_back(0);
  for (const Poi& poi : mission.pois) {
    t.prize_windows.push_back(
        {poi.id, poi.name, poi.prize, poi.window_open_s, poi.window_close_s, poi.service_s});
    t.node_ids.push_back(poi.id);
    position.push_back(poi.position);
    service.push_back(poi.service_s);
  }
  t.flight_s.resize(n, n);
  t.cost_s.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      t.flight_s(i, j) = (position[i] - position[j]).norm() / cruise_speed_m_s;
      t.cost_s(i, j) = i == j ? 0.0 : service[i] + t.flight_s(i, j);
    }
  }
  return t;
}

PlanningProblem make_planning_problem(const MissionInput& mission, double cruise_speed_m_s,
                                      double flight_time_budget_s) {
  if (!(flight_time_budget_s > 0.0) || !std::isfinite(flight_time_budget_s)) {
    throw ConfigError("flight-time budget must be positive and finite, got " +
                      std::to_string(flight_time_budget_s));
  }
  const CostTables tables = make_cost_tables(mission, cruise_speed_m_s);
  PlanningProblem p;
  p.name = mission.source;
  p.poi_ids = tables.node_ids;
  p.prize.push_back(0.0);
  p.open_s.push_back(mission.start_time_s);
  p.close_s.push_back(mission.start_time_s + flight_time_budget_s);
  p.service_s.push_back(0.0);
  for (const PrizeWindowRow& row : tables.prize_windows) {
    p.prize.push_back(row.prize);
    p.open_s.push_back(row.window_open_s);
    p.close_s.push_back(row.window_close_s);
    p.service_s.push_back(row.service_s);
  }
  p.travel_s = tables.flight_s;
  p.start_time_s = mission.start_time_s;
  p.deadline_s = mission.start_time_s + flight_time_budget_s;
  return p;
}

std::string format_cost_tables(const CostTables& t) {
  std::ostringstream out;
  char buf[160];
  out << "Table 1: prizes and time windows\n";
  std::snprintf(buf, sizeof buf, "%8s  %-16s %8s %10s %10s %9s\n", "poi", "name", "prize",
                "open[s]", "close[s]", "serv[s]");
  out << buf;
  for (const auto& r : t.prize_windows) {
    std::snprintf(buf, sizeof buf, "%8u  %-16s %8.2f %10.1f %10.1f %9.1f\n", r.poi_id,
                  r.name.substr(0, 16).c_str(), r.prize, r.window_open_s, r.window_close_s,
                  r.service_s);
    out << buf;
  }
  out << "Table 2: travel cost i -> j at cruise speed incl. service at i [s] (0 = home)\n";
  std::snprintf(buf, sizeof buf, "%8s", "");
  out << buf;
  for (auto id : t.node_ids) {
    std::snprintf(buf, sizeof buf, " %8u", id);
    out << buf;
  }
  out << "\n";
  for (Eigen::Index i = 0; i < t.cost_s.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "%8u", t.node_ids[i]);
    out << buf;
    for (Eigen::Index j = 0; j < t.cost_s.cols(); ++j) {
      std::snprintf(buf, sizeof buf, " %8.1f", t.cost_s(i, j));
      out << buf;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace swarm::groundstation
