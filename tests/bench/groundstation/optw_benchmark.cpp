// Evaluation runner over the public OPTW benchmark instances: solves each
// with the planner and prints the prize against the published optimum, the
// proven bound, the optimality proof and the solve time (wall clock, and
// processor time, which a shared machine's load affects far less), then one summary
// line per instance family. Not a ctest test.
//
// usage: gs_optw_benchmark [--dir DIR] [--time-limit 60] [--only NAME]
//                          [--family NAME] [--log] [--lexicographic]
//                          [--method auto|exact|heuristic|hierarchical]
//                          [--progress] [--no-dssr] [--restarts N]
//                          [--ils-iterations N] [--ils-no-improvement N]
//                          [--dssr-max-work N] [--dssr-labels-per-pass N]
//                          [--dssr-max-labels N] [--dssr-max-passes N]
// DIR holds the instance files NAME.txt side by side (default build/optw):
// `python3 tests/data/groundstation/optw/make_instances.py
// tests/data/groundstation/optw build/optw` writes the 29 Solomon instances with 100 customers and
// their 50-customer cuts there, next to copies of c101, r101, rc101, Cordeau's pr01-pr10 and the
// 50-customer cuts of the first three. Instances missing from DIR are listed as such.
// --no-dssr leaves the DSSR relaxation out; the --dssr-* flags set the exact
// method's relaxation budgets (DssrParams) for long proving runs. The OPTW optima are prize-only;
// --lexicographic also minimizes the travel time among max-prize tours (the
// planner's default for missions).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"
#include "swarm/common/logging.hpp"
#include "swarm/groundstation/benchmark_io.hpp"
#include "swarm/groundstation/planner.hpp"

namespace {

// Reference optimal prizes of the single-tour OPTW instances (one vehicle).
// c101, r101, rc101, pr01 and the 50-customer values are those of
// ../shared/benchmarks/README.md (Righini & Salani 2009). The other 100-
// customer values are Righini & Salani's ("Decremental state space
// relaxation strategies and initialization heuristics for solving the
// orienteering problem with time windows with dynamic programming",
// Computers & OR 36(4), 2009) as written down without the paper at hand:
// the exact method proves each of them optimal here (groundstation/README.md),
// so a wrong entry would show as a proven optimum that differs from it.
struct Known {
  const char* name;
  double optimum;  // 0: no published value used
};
constexpr Known kKnown[] = {
    {"50_c101", 270}, {"50_r101", 126}, {"50_rc101", 180}, {"pr01", 308},  {"c101", 320},
    {"c102", 360},    {"c103", 400},    {"c104", 420},     {"c105", 340},  {"c106", 340},
    {"c107", 370},    {"c108", 370},    {"c109", 380},     {"r101", 198},  {"r102", 286},
    {"r103", 293},    {"r104", 303},    {"r105", 247},     {"r106", 293},  {"r107", 299},
    {"r108", 308},    {"r109", 277},    {"r110", 284},     {"r111", 297},  {"r112", 298},
    {"rc101", 219},   {"rc102", 266},   {"rc103", 266},    {"rc104", 301}, {"rc105", 244},
    {"rc106", 252},   {"rc107", 277},   {"rc108", 298},
};

double known_optimum(const std::string& name) {
  for (const Known& k : kKnown) {
    if (name == k.name) return k.optimum;
  }
  return 0.0;
}

// Instance names in table order, with their family.
struct Instance {
  std::string name;
  std::string family;
};

std::vector<Instance> instance_list() {
  std::vector<Instance> out;
  const auto add_family = [&out](const std::string& prefix, const std::string& stem, int count) {
    for (int k = 1; k <= count; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "%s%s%02d", prefix.c_str(), stem.c_str(), k);
      out.push_back({name, (prefix.empty() ? "100 " : "50 ") + stem});
    }
  };
  for (const std::string prefix : {"50_", ""}) {
    add_family(prefix, "c1", 9);
    add_family(prefix, "r1", 12);
    add_family(prefix, "rc1", 8);
  }
  // Cordeau et al.'s set is two series, pr01-pr06 (48-288 customers, 4
  // periods in the source files) and pr07-pr10 (72-288, 6 periods): one
  // family each.
  for (int k = 1; k <= 10; ++k) {
    char name[8];
    std::snprintf(name, sizeof name, "pr%02d", k);
    out.push_back({name, k <= 6 ? "pr01-06" : "pr07-10"});
  }
  return out;
}

struct FamilySummary {
  int run = 0;
  int proven = 0;
  int with_known = 0;
  int at_known = 0;
  double gap_sum = 0.0;  // to the published optimum [-]
  double gap_max = 0.0;
  double bound_gap_sum = 0.0;  // to the planner's own bound [-]
  double seconds_sum = 0.0;
  double seconds_max = 0.0;
  double cpu_sum = 0.0;  // processor time of the solve [s]
  double cpu_max = 0.0;
  bool known_mismatch = false;  // a proven optimum differs from the published one
};

}  // namespace

int main(int argc, char** argv) {
  std::string dir = "build/optw";
  double time_limit_s = 60.0;
  std::string only;
  std::string family_filter;
  bool log = false;
  bool lexicographic = false;
  std::string method = "exact";
  bool progress = false;
  bool use_dssr = true;
  const swarm::groundstation::PlannerParams defaults;
  int restarts = defaults.heuristic_method.restarts;
  int ils_iterations = defaults.heuristic.iterations;
  int ils_no_improvement = defaults.heuristic.max_no_improvement;
  swarm::groundstation::DssrParams dssr = defaults.dssr;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--dir" && i + 1 < argc) {
      dir = argv[++i];
    } else if (arg == "--time-limit" && i + 1 < argc) {
      time_limit_s = std::stod(argv[++i]);
    } else if (arg == "--only" && i + 1 < argc) {
      only = argv[++i];
    } else if (arg == "--family" && i + 1 < argc) {
      family_filter = argv[++i];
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
    } else if (arg == "--restarts" && i + 1 < argc) {
      restarts = std::stoi(argv[++i]);
    } else if (arg == "--ils-iterations" && i + 1 < argc) {
      ils_iterations = std::stoi(argv[++i]);
    } else if (arg == "--ils-no-improvement" && i + 1 < argc) {
      ils_no_improvement = std::stoi(argv[++i]);
    } else if (arg == "--dssr-max-work" && i + 1 < argc) {
      dssr.max_work = std::stoull(argv[++i]);
    } else if (arg == "--dssr-labels-per-pass" && i + 1 < argc) {
      dssr.max_labels_per_pass = std::stoull(argv[++i]);
    } else if (arg == "--dssr-max-labels" && i + 1 < argc) {
      dssr.max_total_labels = std::stoull(argv[++i]);
    } else if (arg == "--dssr-max-passes" && i + 1 < argc) {
      dssr.max_passes = std::stoi(argv[++i]);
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
  std::printf("method: %s%s, time limit %.0f s, instances from %s\n", method.c_str(),
              use_dssr ? "" : " (no DSSR)", time_limit_s, dir.c_str());
  std::printf("%-10s %6s %8s %8s %8s %8s %8s %8s %9s %9s\n", "instance", "nodes", "known", "found",
              "bound", "gap[%]", "proven", "reached", "seconds", "cpu[s]");
  std::map<std::string, FamilySummary> families;
  std::vector<std::string> family_order;
  for (const Instance& inst : instance_list()) {
    if (!only.empty() && inst.name != only) continue;
    if (!family_filter.empty() && inst.family != family_filter) continue;
    const std::string path = dir + "/" + inst.name + ".txt";
    if (!std::filesystem::exists(path)) {
      std::printf("%-10s missing (%s)\n", inst.name.c_str(), path.c_str());
      continue;
    }
    try {
      const swarm::groundstation::PlanningProblem problem = swarm::groundstation::read_toptw(path);
      swarm::groundstation::PlannerParams params;
      params.time_limit_s = time_limit_s;
      params.solver_log = log;
      params.progress_log = progress;
      params.minimize_travel_time = lexicographic;
      params.method = planning_method;
      params.use_dssr_bound = use_dssr;
      params.heuristic_method.restarts = restarts;
      params.heuristic.iterations = ils_iterations;
      params.heuristic.max_no_improvement = ils_no_improvement;
      params.dssr = dssr;
      params.validate();
      const std::clock_t cpu0 = std::clock();
      const auto r = swarm::groundstation::plan_tour(problem, params);
      const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
      const double known = known_optimum(inst.name);
      const bool reached = known > 0.0 && std::abs(r.prize - known) < 1e-6;
      if (families.find(inst.family) == families.end()) family_order.push_back(inst.family);
      FamilySummary& f = families[inst.family];
      ++f.run;
      f.proven += r.prize_optimal ? 1 : 0;
      if (known > 0.0) {
        ++f.with_known;
        f.at_known += reached ? 1 : 0;
        const double gap = std::max(0.0, (known - r.prize) / known);
        f.gap_sum += gap;
        f.gap_max = std::max(f.gap_max, gap);
        if (r.prize_optimal && !reached) f.known_mismatch = true;
      }
      f.bound_gap_sum += r.relative_gap;
      f.seconds_sum += r.seconds;
      f.seconds_max = std::max(f.seconds_max, r.seconds);
      f.cpu_sum += cpu_s;
      f.cpu_max = std::max(f.cpu_max, cpu_s);
      char known_text[16] = "-";
      if (known > 0.0) std::snprintf(known_text, sizeof known_text, "%.0f", known);
      std::printf("%-10s %6d %8s %8.2f %8.2f %8.2f %8s %8s %9.2f %9.2f\n", inst.name.c_str(),
                  problem.node_count(), known_text, r.prize, r.prize_bound, 100.0 * r.relative_gap,
                  r.prize_optimal ? "yes" : "no", known > 0.0 ? (reached ? "yes" : "NO") : "-",
                  r.seconds, cpu_s);
      std::printf("    %s\n", r.method.c_str());
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::printf("%-10s error: %s\n", inst.name.c_str(), e.what());
    }
  }
  std::printf(
      "\n| family | instances | proven optimal | at published optimum | mean gap to "
      "optimum [%%] | worst gap [%%] | mean gap to own bound [%%] | mean time [s] | "
      "worst time [s] | mean cpu [s] | worst cpu [s] |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : family_order) {
    const FamilySummary& f = families[name];
    char at_known[32] = "-";
    char mean_gap[32] = "-";
    char max_gap[32] = "-";
    if (f.with_known > 0) {
      std::snprintf(at_known, sizeof at_known, "%d/%d", f.at_known, f.with_known);
      std::snprintf(mean_gap, sizeof mean_gap, "%.2f", 100.0 * f.gap_sum / f.with_known);
      std::snprintf(max_gap, sizeof max_gap, "%.2f", 100.0 * f.gap_max);
    }
    std::printf("| %s | %d | %d/%d | %s | %s | %s | %.2f | %.2f | %.2f | %.2f | %.2f |%s\n",
                name.c_str(), f.run, f.proven, f.run, at_known, mean_gap, max_gap,
                100.0 * f.bound_gap_sum / f.run, f.seconds_sum / f.run, f.seconds_max,
                f.cpu_sum / f.run, f.cpu_max,
                f.known_mismatch ? " proven value differs from the published one" : "");
  }
  return 0;
}
