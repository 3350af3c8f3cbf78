// Evaluation runner over the public OPTW / TSPTW benchmark instances: solves
// each with the planner and prints the prize against the known optimum, the
// bound, the optimality proof and the solve time. Not a ctest test.
//
// usage: gs_optw_benchmark [--dir ../shared/benchmarks] [--time-limit 60]
//                          [--only NAME] [--log] [--lexicographic]
//                          [--method auto|exact|hierarchical] [--progress]
//                          [--no-dssr]
// --no-dssr leaves the DSSR relaxation out (the exact method then relies on
// CBC alone; the hierarchical one on the decomposition and the LP bound).
// --method hierarchical forces the decomposition on every instance (to see
// what it loses against the known optima); the default `exact` measures the
// issue's goals (auto would decompose the 100-customer sets).
// The OPTW optima are prize-only; --lexicographic also minimizes the travel
// time among max-prize tours (the planner's default for missions). TSPTW
// instances always run lexicographically (visit all, then minimize travel).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"
#include "swarm/common/logging.hpp"
#include "swarm/groundstation/benchmark_io.hpp"
#include "swarm/groundstation/planner.hpp"

namespace {

struct Instance {
  const char* file;      // relative to the benchmark directory
  bool tsptw;            // .dzn, objective reported as travel time
  double known_optimum;  // benchmarks/README.md
};

// Known optima from ../shared/benchmarks/README.md.
constexpr Instance kInstances[] = {
    {"optw/50_c101.txt", false, 270},  {"optw/50_r101.txt", false, 126},
    {"optw/50_rc101.txt", false, 180}, {"optw/pr01.txt", false, 308},
    {"optw/c101.txt", false, 320},     {"optw/r101.txt", false, 198},
    {"optw/rc101.txt", false, 219},    {"tsptw/n20w20.001.dzn", true, 378},
};

}  // namespace

int main(int argc, char** argv) {
  std::string dir = "/work/shared/benchmarks";
  double time_limit_s = 60.0;
  std::string only;
  bool log = false;
  bool lexicographic = false;
  std::string method = "exact";
  bool progress = false;
  bool use_dssr = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--dir" && i + 1 < argc) {
      dir = argv[++i];
    } else if (arg == "--time-limit" && i + 1 < argc) {
      time_limit_s = std::stod(argv[++i]);
    } else if (arg == "--only" && i + 1 < argc) {
      only = argv[++i];
    } else if (arg == "--log") {
      log = true;
    } else if (arg == "--lexicographic") {
      lexicographic = true;
    } else if (arg == "--method" && i + 1 < argc) {
      method = argv[++i];
    } else if (arg == "--progress") {
      progress = true;
    } else if (arg == "--no-dssr") {
      use_dssr = false;
    } else {
      std::fprintf(stderr, "unknown argument '%s'\n", arg.c_str());
      return 2;
    }
  }
  swarm::LoggingOptions logging;
  logging.process_name = "gs_optw_benchmark";
  logging.level = progress ? "info" : "warn";
  swarm::setup_logging(logging);  // progress on stderr; the table stays on stdout
  swarm::groundstation::PlanningMethod planning_method =
      swarm::groundstation::PlanningMethod::kExact;
  try {
    planning_method = swarm::groundstation::parse_planning_method(method, "--method");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf("method: %s%s, time limit %.0f s\n", method.c_str(), use_dssr ? "" : " (no DSSR)",
              time_limit_s);
  std::printf("%-22s %6s %10s %10s %10s %8s %8s %8s %10s\n", "instance", "nodes", "known", "found",
              "bound", "gap[%]", "optimal", "reached", "seconds");
  int reached_count = 0;
  int run_count = 0;
  for (const Instance& inst : kInstances) {
    if (!only.empty() && std::strstr(inst.file, only.c_str()) == nullptr) continue;
    const std::string path = dir + "/" + inst.file;
    try {
      const swarm::groundstation::PlanningProblem problem =
          inst.tsptw ? swarm::groundstation::read_tsptw_dzn(path)
                     : swarm::groundstation::read_toptw(path);
      swarm::groundstation::PlannerParams params;
      params.time_limit_s = time_limit_s;
      params.solver_log = log;
      params.minimize_travel_time = inst.tsptw || lexicographic;
      params.method = planning_method;
      params.use_dssr_bound = use_dssr;
      const auto r = swarm::groundstation::plan_tour(problem, params);
      const double found = inst.tsptw ? r.travel_time_s : r.prize;
      const bool all_visited =
          !inst.tsptw || static_cast<int>(r.tour_nodes.size()) == problem.node_count() - 1;
      const bool reached = all_visited && std::abs(found - inst.known_optimum) < 1e-6;
      reached_count += reached ? 1 : 0;
      ++run_count;
      std::printf("%-22s %6d %10.2f %10.2f %10.2f %8.2f %8s %8s %10.2f\n", inst.file,
                  problem.node_count(), inst.known_optimum, found, r.prize_bound,
                  100.0 * r.relative_gap, r.optimal ? "yes" : (r.prize_optimal ? "prize" : "no"),
                  reached ? "yes" : "NO", r.seconds);
      std::printf("    %s\n", r.method.c_str());
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::printf("%-22s error: %s\n", inst.file, e.what());
    }
  }
  std::printf("reached the known optimum on %d of %d instances\n", reached_count, run_count);
  return 0;
}
