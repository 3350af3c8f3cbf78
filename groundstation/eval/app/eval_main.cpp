// swarm-eval: K seeded missions of one scenario, headless in lockstep, each
// through deploy/launch_local.sh on its own DDS domain; per run the world is
// regenerated (seed0 + k) when the scenario has a generator config, and the
// simulator's noise seed is set to the same seed. Prints a progress line,
// then the paper's Tables I and II (mean ± std over the runs) and the
// mission metrics; writes report.md, results.csv, results.json and the
// figures of run 0 into --out, rewriting the results after every run.
//
// The work is in swarm_eval_core (no processes, no DDS); this file only
// starts processes and waits for them.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "child_process.hpp"
#include "swarm/common/scenario.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/eval/evaluation_params.hpp"
#include "swarm/eval/figures.hpp"
#include "swarm/eval/results_io.hpp"
#include "swarm/eval/run_coverage.hpp"
#include "swarm/eval/run_data.hpp"
#include "swarm/eval/run_result.hpp"
#include "swarm/eval/run_scenario.hpp"
#include "swarm/eval/summary.hpp"

#ifndef SWARM_SOURCE_DIR
#error "SWARM_SOURCE_DIR must name the source tree (set by CMake)"
#endif

namespace fs = std::filesystem;
using swarm::eval::ChildProcess;

namespace {

constexpr double kPollPeriod_s = 0.25;         // s wall between checks of the running missions
constexpr double kTtyProgressPeriod_s = 1.0;   // s wall between progress updates on a terminal
constexpr double kLogProgressPeriod_s = 15.0;  // s wall between progress lines into a file/pipe
constexpr double kWorldgenTimeout_s = 120.0;   // s wall for swarm-worldgen
constexpr double kLauncherStopGrace_s = 20.0;  // s: the launcher itself waits 10 s for its children
constexpr int kDomainSpan = 10;                // runs k and k + 10 share a DDS domain id
constexpr int kMaxJobs = 8;
constexpr std::size_t kLogTailBytes = 8192;  // bytes of simworld.log searched for the sim time

struct Options {
  std::string scenario;
  int runs = 1;
  unsigned seed0 =
      20250101;  // the seed of config/worlds/paper_forest.yaml: run 0 flies the shipped forest
  std::string out;
  int jobs = 1;
  int domain_base = 100;
  std::string bin_dir;
  std::string repo = SWARM_SOURCE_DIR;
  std::string figures = "first";
  double timeout_s = 0.0;  // 0: from the scenario
  // agent.map_share.enabled of every run: "on", "off", or "scenario" (as
  // the scenario file says).
  std::string map_share = "scenario";
};

std::optional<bool> map_share_override(const Options& o) {
  if (o.map_share == "scenario") return std::nullopt;
  return o.map_share == "on";
}

std::string resolve_scenario(const Options& o) {
  if (fs::exists(o.scenario)) return fs::absolute(o.scenario).string();
  const fs::path named = fs::path(o.repo) / "config" / "scenarios" / (o.scenario + ".yaml");
  if (fs::exists(named)) return named.string();
  throw swarm::ConfigError("--scenario '" + o.scenario + "': neither a file nor config/scenarios/" +
                           o.scenario + ".yaml");
}

std::string default_bin_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("build/bin") : self.parent_path().string();
}

std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char b[32];
  std::strftime(b, sizeof(b), "%Y%m%d-%H%M%S", &tm);
  return b;
}

// The last "t=<seconds> s, tick" progress line of simworld.log, if any.
std::optional<double> simulated_time(const fs::path& simworld_log) {
  std::ifstream in(simworld_log, std::ios::binary);
  if (!in) return std::nullopt;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from =
      std::max<std::streamoff>(0, size - static_cast<std::streamoff>(kLogTailBytes));
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  const std::string marker = "simworld: t=";
  std::size_t pos = tail.rfind(marker);
  while (pos != std::string::npos) {
    const std::size_t end = tail.find('\n', pos);
    const std::string line =
        tail.substr(pos + marker.size(), end == std::string::npos ? std::string::npos : end - pos);
    if (line.find(" s, tick") != std::string::npos) {
      try {
        return std::stod(line);
      } catch (const std::exception&) {
        return std::nullopt;
      }
    }
    if (pos == 0) break;
    pos = tail.rfind(marker, pos - 1);
  }
  return std::nullopt;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct ActiveRun {
  int index = 0;
  unsigned seed = 0;
  int domain_id = 0;
  fs::path dir;
  fs::path scenario_file;
  std::unique_ptr<ChildProcess> launcher;
  std::chrono::steady_clock::time_point started;
  swarm::eval::LaunchOutcome outcome;
  bool done = false;
};

class Evaluation {
 public:
  Evaluation(Options o, const swarm::ShutdownSignal& shutdown)
      : o_(std::move(o)), shutdown_(shutdown) {
    scenario_file_ = resolve_scenario(o_);
    const swarm::Scenario scenario = swarm::Scenario::load(scenario_file_);
    params_ = swarm::eval::EvaluationParams::from_scenario(scenario);
    agents_ = scenario.swarm().count;
    info_.scenario_name = scenario.name();
    info_.scenario_file = scenario_file_;
    info_.runs_requested = o_.runs;
    info_.seed0 = o_.seed0;
    info_.world_generator = params_.world_generator;
    if (o_.bin_dir.empty()) o_.bin_dir = default_bin_dir();
    if (o_.out.empty())
      o_.out =
          (fs::path(o_.repo) / "runs" / ("eval-" + scenario.name() + "-" + timestamp())).string();
    fs::create_directories(o_.out);
    o_.out = fs::absolute(o_.out).string();
    timeout_s_ = o_.timeout_s > 0.0 ? o_.timeout_s : params_.run_timeout_s();
    launcher_ = (fs::path(o_.repo) / "deploy" / "launch_local.sh").string();
    if (!fs::exists(launcher_)) throw swarm::ConfigError(launcher_ + " not found (--repo)");
    tty_ = isatty(STDOUT_FILENO) == 1;
  }

  int run() {
    std::printf(
        "swarm-eval: scenario %s (%s), %d runs from seed %u, %d UAVs, world %s, timeout %.0f s per "
        "run\n"
        "swarm-eval: results in %s\n",
        info_.scenario_name.c_str(), scenario_file_.c_str(), o_.runs, o_.seed0, agents_,
        params_.world_generator.empty() ? "fixed" : ("from " + params_.world_generator).c_str(),
        timeout_s_, o_.out.c_str());
    std::fflush(stdout);
    const auto t0 = std::chrono::steady_clock::now();
    int next = 0;
    std::vector<std::unique_ptr<ActiveRun>> active;
    auto last_progress = std::chrono::steady_clock::now() - std::chrono::hours(1);
    while (next < o_.runs || !active.empty()) {
      if (shutdown_.requested()) {
        for (auto& a : active) {
          a->launcher->stop(kLauncherStopGrace_s);
          a->outcome.exit_code = -1;
          a->outcome.error = "interrupted";
          a->outcome.wall_s = seconds_since(a->started);
          finish(*a);
        }
        std::printf("\nswarm-eval: interrupted; %zu runs recorded in %s\n", results_.size(),
                    o_.out.c_str());
        return 130;
      }
      while (next < o_.runs && static_cast<int>(active.size()) < o_.jobs)
        active.push_back(start(next++));
      for (auto& a : active) {
        if (auto code = a->launcher ? a->launcher->poll() : std::optional<int>(-1)) {
          a->outcome.exit_code = *code;
          a->outcome.wall_s = seconds_since(a->started);
          a->done = true;
        } else if (seconds_since(a->started) > timeout_s_) {
          a->launcher->stop(kLauncherStopGrace_s);
          a->outcome.timed_out = true;
          a->outcome.exit_code = -1;
          a->outcome.wall_s = seconds_since(a->started);
          a->done = true;
        }
      }
      for (auto& a : active) {
        if (a->done) finish(*a);
      }
      std::erase_if(active, [](const std::unique_ptr<ActiveRun>& a) { return a->done; });
      const double period = tty_ ? kTtyProgressPeriod_s : kLogProgressPeriod_s;
      if (!active.empty() && seconds_since(last_progress) >= period) {
        progress(active, seconds_since(t0));
        last_progress = std::chrono::steady_clock::now();
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(kPollPeriod_s));
    }
    const std::string report =
        swarm::eval::render_report(info_.scenario_name, swarm::eval::summarize(results_), results_);
    std::printf("%s\n%s\nswarm-eval: %s/report.md, results.csv, results.json (%.0f s wall)\n",
                tty_ ? "\n" : "", report.c_str(), o_.out.c_str(), seconds_since(t0));
    const auto summary = swarm::eval::summarize(results_);
    return summary.completed == summary.runs ? 0 : 1;
  }

 private:
  std::unique_ptr<ActiveRun> start(int k) {
    auto a = std::make_unique<ActiveRun>();
    a->index = k;
    a->seed = o_.seed0 + static_cast<unsigned>(k);
    a->domain_id = o_.domain_base + k % kDomainSpan;
    char name[32];
    std::snprintf(name, sizeof(name), "run-%03d", k);
    a->dir = fs::path(o_.out) / name;
    a->scenario_file = a->dir / "scenario.yaml";
    a->started = std::chrono::steady_clock::now();
    std::error_code ec;
    fs::remove_all(a->dir, ec);  // a stale run of an earlier evaluation in the same --out
    fs::create_directories(a->dir);
    try {
      std::string world;
      if (!params_.world_generator.empty()) {
        world = (a->dir / "world.yaml").string();
        ChildProcess gen(
            {(fs::path(o_.bin_dir) / "swarm-worldgen").string(), "--config",
             params_.world_generator, "--seed", std::to_string(a->seed), "--output", world},
            (a->dir / "worldgen.log").string());
        if (!gen.started()) throw std::runtime_error(gen.error());
        std::optional<int> code;
        while (!(code = gen.poll()) && seconds_since(a->started) < kWorldgenTimeout_s) {
          std::this_thread::sleep_for(std::chrono::duration<double>(kPollPeriod_s));
        }
        if (!code) code = gen.stop(1.0);
        if (*code != 0) throw std::runtime_error("swarm-worldgen failed (see worldgen.log)");
      }
      swarm::eval::write_run_scenario(scenario_file_, world, a->seed, a->scenario_file.string(),
                                      map_share_override(o_));
      a->started = std::chrono::steady_clock::now();
      a->launcher = std::make_unique<ChildProcess>(
          std::vector<std::string>{launcher_, "--agents", std::to_string(agents_), "--config",
                                   a->scenario_file.string(), "--run-dir", a->dir.string(),
                                   "--domain-id", std::to_string(a->domain_id), "--build-dir",
                                   o_.bin_dir},
          (a->dir / "launcher.log").string());
      if (!a->launcher->started()) throw std::runtime_error(a->launcher->error());
      a->outcome.started = true;
    } catch (const std::exception& e) {
      a->launcher.reset();
      a->outcome.started = false;
      a->outcome.error = e.what();
      a->done = true;
    }
    return a;
  }

  void finish(ActiveRun& a) {
    swarm::eval::RunResult r = swarm::eval::evaluate_run(
        a.index, a.seed, a.dir.string(), a.scenario_file.string(), a.outcome, params_);
    r.domain_id = a.domain_id;
    if (r.evaluated && (o_.figures == "all" || (o_.figures == "first" && a.index == 0))) {
      try {
        const swarm::eval::RunData data =
            swarm::eval::load_run(a.dir.string(), a.scenario_file.string());
        const swarm::eval::RunCoverage coverage = swarm::eval::compute_coverage(
            data, params_.footprint_radius_m, params_.raster_resolution_m);
        swarm::eval::FigureOptions fo;
        fo.snapshot_period_s = params_.snapshot_period_s;
        char prefix[32];
        std::snprintf(prefix, sizeof(prefix), "run-%03d-", a.index);
        swarm::eval::render_figures(data, coverage, fo, o_.out, prefix);
      } catch (const std::exception& e) {
        r.warnings.push_back(std::string("figures: ") + e.what());
      }
    }
    double cpu_per_sim_s = 0.0;
    for (const swarm::eval::ProcessLoad& p : r.processes) cpu_per_sim_s += p.cpu_s;
    char load[96] = "";
    if (r.evaluated) {
      std::snprintf(load, sizeof(load), ", %.2fx real time", r.real_time_factor);
      if (!r.processes.empty()) {
        std::snprintf(load + std::strlen(load), sizeof(load) - std::strlen(load),
                      ", %.2f CPU s per sim s", cpu_per_sim_s);
      }
    }
    std::printf("%sswarm-eval: run %d/%d seed %u: %s, sim %.1f s, wall %.0f s%s%s%s\n",
                tty_ ? "\r\033[K" : "", a.index + 1, o_.runs, a.seed,
                r.completed ? "completed" : "NOT completed", r.sim_time_s, r.launch.wall_s, load,
                r.evaluated ? (", collisions " + std::to_string(r.collisions)).c_str() : "",
                r.failure.empty() ? "" : (" (" + r.failure + ")").c_str());
    std::fflush(stdout);
    results_.push_back(std::move(r));
    std::sort(results_.begin(), results_.end(),
              [](const swarm::eval::RunResult& x, const swarm::eval::RunResult& y) {
                return x.index < y.index;
              });
    if (!swarm::eval::write_results(o_.out, info_, results_)) {
      std::fprintf(stderr, "swarm-eval: cannot write the results into %s\n", o_.out.c_str());
    }
    a.done = true;
  }

  void progress(const std::vector<std::unique_ptr<ActiveRun>>& active, double elapsed_s) {
    std::string line;
    for (const auto& a : active) {
      char b[160];
      const auto sim = simulated_time(a->dir / "simworld.log");
      std::snprintf(b, sizeof(b), "run %d/%d seed %u sim %s s wall %.0f s; ", a->index + 1, o_.runs,
                    a->seed, sim ? std::to_string(static_cast<int>(*sim)).c_str() : "-",
                    seconds_since(a->started));
      line += b;
    }
    char total[64];
    std::snprintf(total, sizeof(total), "elapsed %.0f s", elapsed_s);
    std::printf("%sswarm-eval: %s%s%s", tty_ ? "\r\033[K" : "", line.c_str(), total,
                tty_ ? "" : "\n");
    std::fflush(stdout);
  }

  Options o_;
  const swarm::ShutdownSignal& shutdown_;
  std::string scenario_file_;
  std::string launcher_;
  swarm::eval::EvaluationParams params_;
  swarm::eval::EvaluationInfo info_;
  int agents_ = 0;
  double timeout_s_ = 0.0;
  bool tty_ = false;
  std::vector<swarm::eval::RunResult> results_;
};

}  // namespace

int main(int argc, char** argv) {
  swarm::ShutdownSignal shutdown;  // first: every later thread inherits the blocked signals
  CLI::App app{
      "swarm-eval: runs K seeded missions of a scenario (deploy/launch_local.sh, lockstep, one DDS "
      "domain per "
      "run), then prints the paper's Tables I and II (mean ± std over the runs) and the mission "
      "metrics, and "
      "writes report.md, results.csv, results.json and figures into --out."};
  Options o;
  app.add_option("--scenario", o.scenario, "Scenario name (config/scenarios/<name>.yaml) or path")
      ->required();
  app.add_option("--runs", o.runs, "Number of runs K")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--seed0", o.seed0, "Seed of run 0; run k uses seed0 + k (world and noise)")
      ->capture_default_str();
  app.add_option("--out", o.out, "Output folder (default: runs/eval-<scenario>-<time>)");
  app.add_option("--jobs", o.jobs, "Missions at the same time (each takes ~2 cores in lockstep)")
      ->check(CLI::Range(1, kMaxJobs))
      ->capture_default_str();
  app.add_option("--domain-id", o.domain_base, "DDS domain id of run 0; run k uses this + k mod 10")
      ->check(CLI::Range(0, 220))
      ->capture_default_str();
  app.add_option("--bin-dir", o.bin_dir,
                 "Folder of simworld, agent, groundstation, swarm-worldgen (default: "
                 "this executable's folder)");
  app.add_option("--repo", o.repo, "Source tree (deploy/launch_local.sh, config/scenarios)")
      ->capture_default_str();
  app.add_option("--figures", o.figures, "PNG figures of: first (run 0), all, none")
      ->check(CLI::IsMember({"first", "all", "none"}))
      ->capture_default_str();
  app.add_option("--map-share", o.map_share,
                 "Collective perception in every run: on, off (agent.map_share.enabled), or as "
                 "the scenario says")
      ->check(CLI::IsMember({"on", "off", "scenario"}))
      ->capture_default_str();
  app.add_option("--timeout", o.timeout_s,
                 "s wall per run before it is killed (default: from the scenario)");
  CLI11_PARSE(app, argc, argv);
  try {
    Evaluation evaluation(o, shutdown);
    return evaluation.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-eval: %s\n", e.what());
    return 2;
  }
}
