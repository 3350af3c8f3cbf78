#include <gtest/gtest.h>

#include <map>
#include <set>

#include "swarm/console/mission_editor.hpp"

namespace swarm::console {
namespace {

using nlohmann::json;

// A mission small enough to solve by hand: home at the origin, the swarm
// leaves it 8 s after EXECUTE at 2 m/s with a 900 s budget.
groundstation::MissionConfig small_mission() {
  groundstation::MissionConfig m;
  m.cruise_speed_mps = 2.0;
  m.flight_time_budget_s = 900.0;
  m.takeoff_duration_s = 8.0;
  m.cruise_altitude_m = 2.5;
  return m;
}

// A (10 m out) and B (20 m out) fit the budget easily; C's window closes
// at 5 s, before the swarm leaves home at 8 s, so no tour can serve it:
// the best prize is A + B = 17, and C stays out.
constexpr const char* kCsv =
    "home,0,0,0\n"
    "area,-5,-5,0,50,5,10\n"
    "id,name,x,y,z,prize,window_open,window_close,service\n"
    "1,A,10,0,2.5,10,0,500,2\n"
    "2,B,20,0,2.5,7,0,500,2\n"
    "3,C,40,0,2.5,50,0,5,2\n";

std::string load_body(const std::string& name, const std::string& text) {
  return json{{"name", name}, {"text", text}}.dump();
}

class MissionEditorTest : public ::testing::Test {
 protected:
  MissionEditor editor{small_mission(), Eigen::Vector3d::Zero(), 1.0};

  void load_small() {
    const EditorAnswer a = editor.load_file(load_body("small.csv", kCsv));
    ASSERT_EQ(a.http_status, 200) << a.body.dump();
  }
  json pois() const { return editor.state_json()["pois"]; }
};

TEST_F(MissionEditorTest, PlansALoadedFileToTheHandSolvedOptimum) {
  EXPECT_EQ(editor.version(), 0u);
  EXPECT_TRUE(editor.state_json()["plan"].is_null());
  load_small();
  const json s = editor.state_json();
  EXPECT_EQ(s["version"], 1);
  EXPECT_EQ(s["pois"].size(), 3u);
  const json& plan = s["plan"];
  EXPECT_DOUBLE_EQ(plan["prize"].get<double>(), 17.0);
  EXPECT_TRUE(plan["optimal"].get<bool>());
  EXPECT_DOUBLE_EQ(plan["gap"].get<double>(), 0.0);
  const std::set<uint32_t> tour(plan["tour"].begin(), plan["tour"].end());
  EXPECT_EQ(tour, (std::set<uint32_t>{1, 2}));
  EXPECT_EQ(plan["not_planned"], json::array({3}));
  // Home, the two POIs, home; the legs add up to 40 m at 2 m/s at least.
  EXPECT_EQ(plan["route"].size(), 4u);
  EXPECT_GE(plan["travel_time_s"].get<double>(), 20.0);
  // Service starts after the take-off, in tour order, and the swarm is back
  // after the last one.
  double previous = small_mission().takeoff_duration_s;
  for (const json& a : plan["arrivals"]) {
    EXPECT_GT(a["planned_s"].get<double>(), previous);
    previous = a["planned_s"].get<double>();
  }
  EXPECT_GT(plan["return_s"].get<double>(), previous);
}

TEST_F(MissionEditorTest, AnEditReplans) {
  load_small();
  json edited = pois();
  edited.erase(2);                                    // delete C
  edited[1]["position"] = json::array({15, 3, 2.5});  // move B
  edited[1]["prize"] = 4;
  edited.push_back({{"id", 9},
                    {"name", "D"},
                    {"position", {30, 2, 2.5}},
                    {"prize", 5},
                    {"window_open_s", 0},
                    {"window_close_s", 400},
                    {"sensors", "thermal"}});
  const EditorAnswer a = editor.plan(json{{"pois", edited}}.dump());
  ASSERT_EQ(a.http_status, 200) << a.body.dump();
  const json s = editor.state_json();
  EXPECT_EQ(s["version"], 2);
  EXPECT_EQ(s["pois"].size(), 3u);
  EXPECT_DOUBLE_EQ(s["plan"]["prize"].get<double>(), 19.0);
  EXPECT_EQ(s["pois"][2]["sensors"], "thermal");
  EXPECT_EQ(s["pois"][1]["position"], json::array({15.0, 3.0, 2.5}));
  // The route the dispatch would fly is the new one.
  ASSERT_TRUE(editor.route());
  EXPECT_EQ(editor.route()->waypoints.size(), 3u);
}

TEST_F(MissionEditorTest, DispatchedPrizesOutliveLaterEdits) {
  load_small();
  EXPECT_TRUE(editor.state_json()["dispatched"].is_null());
  editor.note_dispatched(7);
  json edited = pois();
  edited[0]["prize"] = 30;
  ASSERT_EQ(editor.plan(json{{"pois", edited}}.dump()).http_status, 200);
  const json d = editor.state_json()["dispatched"];
  EXPECT_EQ(d["mission_id"], 7);
  EXPECT_EQ(d["plan_version"], 1);
  // A and B as planned then (C was not in the tour), not A's new prize.
  std::map<uint32_t, double> prizes;
  for (const json& p : d["prizes"]) prizes[p[0].get<uint32_t>()] = p[1].get<double>();
  EXPECT_EQ(prizes, (std::map<uint32_t, double>{{1, 10.0}, {2, 7.0}}));
}

TEST_F(MissionEditorTest, RefusesBadInputWithTheReasonAndKeepsThePlan) {
  load_small();
  const std::string before = editor.state_json().dump();
  auto with = [&](const std::string& key, const json& value) {
    json p = pois();
    p[0][key] = value;
    return json{{"pois", p}}.dump();
  };
  struct Case {
    std::string name;
    EditorAnswer answer;
    int status;
    std::string reason_part;
  };
  json duplicate = pois();
  duplicate[1]["id"] = 1;
  const Case cases[] = {
      {"window", editor.plan(with("window_close_s", -1)), 400,
       "POI 1 (A): the window closes at -1 s, before it opens at 0 s"},
      {"outside", editor.plan(with("position", {60, 0, 2.5})), 400,
       "POI 1 (A): position [60, 0, 2.5] lies outside the mission area [-5, -5, 0] .. [50, 5, 10]"},
      {"prize", editor.plan(with("prize", -3)), 400, "prize must be non-negative"},
      {"position", editor.plan(with("position", {1, 2})), 400, "'position' must be [x, y, z]"},
      {"field", editor.plan(with("colour", "red")), 400, "unknown field 'colour'"},
      {"sensors", editor.plan(with("sensors", 7)), 400, "field 'sensors' must be a string"},
      {"id", editor.plan(json{{"pois", duplicate}}.dump()), 400, "the id is used twice"},
      {"json", editor.plan("{\"pois\": ["), 400, "not a JSON object"},
      {"array", editor.plan(R"({"pois": 3})"), 400, "'pois' must be an array"},
      {"file", editor.load_file(load_body("bad.csv", "home,0,0\n")), 400, "bad.csv:1"},
      {"file window", editor.load_file(load_body("w.yaml", R"(home: [0, 0, 0]
pois:
  - {id: 1, position: [1, 0, 2], prize: 1, window_open_s: 9, window_close_s: 3}
)")),
       400, "window_close_s"},
      {"extension", editor.load_file(load_body("pois.txt", kCsv)), 400, ".csv, .yaml or .yml"},
      {"load fields", editor.load_file(R"({"name": "a.csv"})"), 400, "'text'"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(c.answer.http_status, c.status) << c.name << ": " << c.answer.body.dump();
    EXPECT_FALSE(c.answer.body["ok"].get<bool>()) << c.name;
    EXPECT_NE(c.answer.body["error"].get<std::string>().find(c.reason_part), std::string::npos)
        << c.name << ": " << c.answer.body["error"];
    EXPECT_EQ(c.answer.body["version"], 1) << c.name;
  }
  EXPECT_EQ(editor.state_json().dump(), before);
}

TEST_F(MissionEditorTest, InfeasibleEditIsRefusedButTheFileStillPlans) {
  // Every POI closing before the swarm leaves home: no tour at all.
  json p = json::array({{{"id", 1},
                         {"position", {10, 0, 2.5}},
                         {"prize", 1},
                         {"window_open_s", 0},
                         {"window_close_s", 2}}});
  const EditorAnswer a = editor.plan(json{{"pois", p}}.dump());
  EXPECT_EQ(a.http_status, 422);
  EXPECT_EQ(editor.version(), 0u);
  EXPECT_FALSE(editor.route());
  load_small();
  EXPECT_EQ(editor.version(), 1u);
}

TEST(ConsolePoiJson, RoundTrips) {
  groundstation::Poi p;
  p.id = 4;
  p.name = "plant";
  p.position = {1.5, -2.0, 3.0};
  p.prize = 8;
  p.window_open_s = 10;
  p.window_close_s = 90;
  p.service_s = 4;
  p.sensors = {"thermal", "gas"};
  const std::vector<groundstation::Poi> back =
      pois_from_json(json::array({poi_json(p)}), std::nullopt);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, p.id);
  EXPECT_EQ(back[0].name, p.name);
  EXPECT_EQ(back[0].position, p.position);
  EXPECT_EQ(back[0].prize, p.prize);
  EXPECT_EQ(back[0].window_open_s, p.window_open_s);
  EXPECT_EQ(back[0].window_close_s, p.window_close_s);
  EXPECT_EQ(back[0].service_s, p.service_s);
  EXPECT_EQ(back[0].sensors, p.sensors);
}

}  // namespace
}  // namespace swarm::console
