// The `plan` and `fleet` commands end to end (without DDS): good files plan,
// JSON has exactly the issue's keys, bad inputs exit non-zero with one clear
// message and never crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "swarm/commands/commands.hpp"
#include "swarm/commands/fleet_command.hpp"

namespace swarm::groundstation {
namespace {

const std::string kConfig = GS_CONFIG_DIR;
const std::string kData = GS_TEST_DATA_DIR;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("gs_cmd_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

struct CommandRun {
  int code = -1;
  std::string out, err;
};

CommandRun plan(PlanCommandOptions o) {
  std::ostringstream out, err;
  CommandRun r;
  r.code = run_plan(o, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

// Runs the real CLI11 wiring with an argv.
CommandRun cli(std::vector<std::string> args) {
  CLI::App app{"groundstation"};
  int exit_code = 0;
  add_plan_command(app, exit_code);
  add_fleet_command(app, exit_code);
  std::vector<const char*> argv{"groundstation"};
  for (const auto& a : args) argv.push_back(a.c_str());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  CommandRun r;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    r.code = exit_code;
  } catch (const CLI::ParseError& e) {
    r.code = app.exit(e);
  }
  r.out = testing::internal::GetCapturedStdout();
  r.err = testing::internal::GetCapturedStderr();
  return r;
}

TEST(PlanCommand, CsvAndYamlExamplesGiveTheSameOptimalTour) {
  PlanCommandOptions o;
  o.json = true;
  o.file = kConfig + "/pois/example_mission.csv";
  const CommandRun csv = plan(o);
  o.file = kConfig + "/pois/example_mission.yaml";
  const CommandRun yaml = plan(o);
  ASSERT_EQ(csv.code, 0) << csv.err;
  ASSERT_EQ(yaml.code, 0) << yaml.err;
  const std::regex keys(
      R"(^\{"prize": [0-9.e+-]+, "travel_time": [0-9.e+-]+, "tour": \[[0-9, ]*\], )"
      R"("optimal": (true|false), "prize_optimal": (true|false), "bound": [0-9.e+-]+, )"
      R"("gap": [0-9.e+-]+, "seconds": [0-9.e+-]+\}\n$)");
  EXPECT_TRUE(std::regex_match(csv.out, keys)) << csv.out;
  const auto tour_of = [](const std::string& s) {
    return s.substr(s.find("\"tour\""), s.find("\"bound\"") - s.find("\"tour\""));
  };
  EXPECT_EQ(tour_of(csv.out), tour_of(yaml.out));
  EXPECT_NE(csv.out.find("\"optimal\": true"), std::string::npos) << csv.out;
  // With a generous budget and wide windows every POI is visited: prize 75.
  EXPECT_NE(csv.out.find("\"prize\": 75,"), std::string::npos) << csv.out;
}

TEST(PlanCommand, SolvesTheBenchmarkFormatsToTheirKnownOptima) {
  PlanCommandOptions o;
  o.json = true;
  o.time_limit_s = 120;
  o.file = kData + "/optw/50_r101.txt";
  const CommandRun optw = plan(o);
  ASSERT_EQ(optw.code, 0) << optw.err;
  EXPECT_NE(optw.out.find("\"prize\": 126,"), std::string::npos) << optw.out;
  EXPECT_NE(optw.out.find("\"optimal\": true"), std::string::npos) << optw.out;
  o.file = kData + "/n20w20.001.dzn";
  const CommandRun tsptw = plan(o);
  ASSERT_EQ(tsptw.code, 0) << tsptw.err;
  EXPECT_NE(tsptw.out.find("\"prize\": 20,"), std::string::npos) << tsptw.out;
  EXPECT_NE(tsptw.out.find("\"travel_time\": 378,"), std::string::npos) << tsptw.out;
}

TEST(PlanCommand, BadInputsExitNonZeroWithOneMessage) {
  const std::string head =
      "home,0,0,0\narea,-1,-1,-1,50,50,50\nid,name,x,y,z,prize,window_open,window_close,service\n";
  const std::string yaml_head =
      "home: [0, 0, 0]\narea: {min: [-1, -1, -1], max: [50, 50, 50]}\npois:\n";
  const std::string yaml_poi =
      "  - {id: 1, name: a, position: [1, 1, 1], prize: 1, window_open_s: 0, "
      "window_close_s: 20, service_s: 0}\n";
  struct BadInput {
    std::string name, text;
    std::string line;   // the line the message must name ("" = not line-based)
    std::string field;  // the field or key the message must name
  };
  const BadInput bad[] = {
      {"close_before_open.csv", head + "1,a,1,1,1,1,30,20,0\n", "4", "window_close"},
      {"negative_prize.csv", head + "1,a,1,1,1,-4,0,20,0\n", "4", "prize"},
      {"duplicate_id.csv", head + "1,a,1,1,1,1,0,20,0\n1,b,1,1,1,1,0,20,0\n", "5", "id"},
      {"non_finite.csv", head + "1,a,1,inf,1,1,0,20,0\n", "4", "y"},
      {"outside_area.csv", head + "1,a,1,1,80,1,0,20,0\n", "4", "z"},
      {"close_before_open.yaml",
       yaml_head + "  - {id: 1, name: a, position: [1, 1, 1], prize: 1, window_open_s: 30, "
                   "window_close_s: 20, service_s: 0}\n",
       "4", "window_close_s"},
      {"negative_prize.yaml",
       yaml_head + "  - {id: 1, name: a, position: [1, 1, 1], prize: -4, window_open_s: 0, "
                   "window_close_s: 20, service_s: 0}\n",
       "4", "prize"},
      {"duplicate_id.yaml", yaml_head + yaml_poi + yaml_poi, "5", "id"},
      {"non_finite.yaml",
       yaml_head + "  - {id: 1, name: a, position: [1, .inf, 1], prize: 1, window_open_s: 0, "
                   "window_close_s: 20, service_s: 0}\n",
       "4", "position"},
      {"outside_area.yaml",
       yaml_head + "  - {id: 1, name: a, position: [1, 1, 80], prize: 1, window_open_s: 0, "
                   "window_close_s: 20, service_s: 0}\n",
       "4", "position"},
      {"garbage.yaml", "home: [0, 0\npois: ]\n", "", ""},
      {"bad.dzn", "N = 3;\n", "", ""},
      {"bad.txt", "not a toptw file\n", "1", ""},
  };
  for (const auto& input : bad) {
    SCOPED_TRACE(input.name);
    PlanCommandOptions o;
    o.file = write_temp(input.name, input.text);
    const CommandRun r = plan(o);
    EXPECT_EQ(r.code, kExitError);
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(o.file), std::string::npos) << r.err;
    if (!input.line.empty()) {
      // CSV: "file:4: field 'x' ..."; YAML: "file: key 'pois[0].x' (line 4)".
      const std::regex line_named(":" + input.line + ":|line " + input.line + "\\b");
      EXPECT_TRUE(std::regex_search(r.err, line_named)) << r.err;
    }
    if (!input.field.empty()) {
      EXPECT_NE(r.err.find(input.field), std::string::npos) << r.err;
    }
    EXPECT_TRUE(r.out.empty()) << r.out;
    std::filesystem::remove(o.file);
  }
  PlanCommandOptions o;
  o.file = "/nonexistent/pois.csv";
  EXPECT_EQ(plan(o).code, kExitError);
  o.file = kConfig + "/pois/example_mission.csv";
  o.format = "xml";
  EXPECT_NE(plan(o).err.find("--format"), std::string::npos);
  o.format = "";
  o.cruise_speed_m_s = -1;
  EXPECT_NE(plan(o).err.find("cruise speed"), std::string::npos);
  o.cruise_speed_m_s = 2;
  o.time_limit_s = 0;
  EXPECT_EQ(plan(o).code, kExitError);
}

TEST(PlanCommand, MethodOptionForcesTheHierarchicalPath) {
  const std::string file = kConfig + "/pois/example_mission.csv";
  CommandRun r = cli({"plan", file, "--method", "hierarchical", "--log-level", "warn"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("method: hierarchical"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gap: "), std::string::npos) << r.out;
  // The decomposed tour's travel time is not proven minimal.
  EXPECT_NE(r.out.find("optimal: prize only"), std::string::npos) << r.out;
  r = cli({"plan", file, "--method", "exact", "--json", "--log-level", "warn"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"optimal\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"prize_optimal\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"gap\": 0"), std::string::npos) << r.out;
  // auto with a threshold below the POI count takes the heuristic, which
  // says whether its prize is proven and how far from the bound it may be.
  r = cli({"plan", file, "--threshold", "2", "--log-level", "warn"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("method: heuristic"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("result: "), std::string::npos) << r.out;
  // Progress goes to stderr through spdlog, never into the JSON on stdout.
  r = cli({"plan", file, "--method", "hierarchical", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"prize\": ", 0), 0u) << r.out;
  EXPECT_NE(r.err.find("planner: hierarchical"), std::string::npos) << r.err;
  r = cli({"plan", file, "--method", "fastest"});
  EXPECT_EQ(r.code, kExitError);
  EXPECT_NE(r.err.find("--method"), std::string::npos) << r.err;
  r = cli({"plan", file, "--log-level", "loud"});
  EXPECT_EQ(r.code, kExitError);
  EXPECT_NE(r.err.find("loud"), std::string::npos) << r.err;
}

TEST(FleetCommand, ImportListAddSelectThroughTheCli) {
  const std::string db = temp_path("fleet.sqlite");
  std::filesystem::remove(db);
  CommandRun r = cli({"fleet", "--db", db, "import", kConfig + "/fleet/example_fleet.csv"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("imported 8 UAVs"), std::string::npos) << r.out;
  r = cli({"fleet", "--db", db, "add", "--id", "20", "--model", "quad-s", "--max-speed", "8",
           "--flight-duration", "900", "--payload", "0.2", "--radius", "0.25", "--sensors",
           "stereo;radiation"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli({"fleet", "--db", db, "list"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("radiation"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("quad-x500-lidar"), std::string::npos) << r.out;
  r = cli({"fleet", "--db", db, "select", "--formation-size", "5", "--sensors", "thermal,gas"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("central: 1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 1 | central |"), std::string::npos) << r.out;
  // Grounding the central UAV makes the rule pick the next one; released, it is back.
  r = cli({"fleet", "--db", db, "set", "--id", "1", "--available", "0"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli({"fleet", "--db", db, "list"});
  EXPECT_NE(r.out.find("available"), std::string::npos) << r.out;
  r = cli({"fleet", "--db", db, "select", "--formation-size", "5", "--sensors", "thermal,gas"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("central: 1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 1 | not selected | unavailable"), std::string::npos) << r.out;
  r = cli({"fleet", "--db", db, "set", "--id", "1", "--available", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli({"fleet", "--db", db, "charge", "--id", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli({"fleet", "--db", db, "charge", "--id", "99"});
  EXPECT_EQ(r.code, kExitError);
  EXPECT_NE(r.err.find("no UAV 99"), std::string::npos) << r.err;
  // Duplicate id, bad CSV, impossible selection: clean errors.
  r = cli({"fleet", "--db", db, "import", kConfig + "/fleet/example_fleet.csv"});
  EXPECT_EQ(r.code, kExitError);
  EXPECT_NE(r.err.find("error: "), std::string::npos);
  const std::string bad_csv = write_temp("bad_fleet.csv", "uav_id,model\n1,x\n");
  r = cli({"fleet", "--db", db, "import", bad_csv});
  EXPECT_EQ(r.code, kExitError);
  EXPECT_NE(r.err.find(bad_csv), std::string::npos) << r.err;
  r = cli({"fleet", "--db", db, "select", "--formation-size", "3", "--sensors", "sonar"});
  EXPECT_EQ(r.code, kExitError);
  EXPECT_NE(r.err.find("sonar"), std::string::npos) << r.err;
  r = cli({"plan", kConfig + "/pois/example_mission.csv", "--fleet-db", db, "--sensors", "thermal",
           "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"optimal\": true"), std::string::npos) << r.out;
  std::filesystem::remove(db);
  std::filesystem::remove(bad_csv);
}

}  // namespace
}  // namespace swarm::groundstation
