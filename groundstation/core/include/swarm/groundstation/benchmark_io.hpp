// Readers of the public benchmark formats the planner is measured on
// (see ../shared/benchmarks/README.md):
//  - TOPTW (KU Leuven) orienteering-with-time-windows files, one tour;
//  - MiniZinc .dzn TSPTW data (visit every vertex, minimize travel time).
// Both throw ConfigError naming the file and line on malformed input.
#pragma once

#include <string>

#include "swarm/groundstation/planning_problem.hpp"

namespace swarm::groundstation {

// Decimals kept when truncating Euclidean distances of a TOPTW file:
// 1 for the Solomon sets (c, r, rc), 2 for the Cordeau sets (pr).
int toptw_truncation_decimals(const std::string& path);

// Vertex 0 is home: its window [O, C] gives the start time and the deadline.
PlanningProblem read_toptw(const std::string& path);
PlanningProblem parse_toptw(const std::string& text, const std::string& origin,
                            int truncation_decimals);

// Every vertex gets prize 1: with the lexicographic objective, maximizing
// the prize first means visiting all vertices whenever a tour can, and the
// travel time is then minimized among such tours.
PlanningProblem read_tsptw_dzn(const std::string& path);
PlanningProblem parse_tsptw_dzn(const std::string& text, const std::string& origin);

// Euclidean distance truncated (not rounded) to `decimals` decimals, as the
// TOPTW benchmark optima assume.
double truncated_distance(double dx, double dy, int decimals);

}  // namespace swarm::groundstation
