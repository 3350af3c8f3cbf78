// The prizes of an observed mission from the scenario's POI file: taken
// only when every POI waypoint is a POI of the file, and added up over the
// POIs reached in their window in the console's state.
#include <gtest/gtest.h>

#include "swarm/console/console_model.hpp"
#include "swarm/console/prize_book.hpp"

namespace swarm::console {
namespace {

groundstation::Poi poi(uint32_t id, Eigen::Vector3d p, double prize, double close_s) {
  groundstation::Poi q;
  q.id = id;
  q.position = p;
  q.prize = prize;
  q.window_open_s = 0.0;
  q.window_close_s = close_s;
  q.service_s = 2.0;
  return q;
}

// POIs 3, 4 and 5; the mission below visits 3 and 4 (5 was left out).
PrizeBook book() {
  return {"the scenario's POI file pois.csv",
          {poi(3, {6, 0, 2}, 20, 100), poi(4, {6, 6, 2}, 15, 20), poi(5, {-6, 0, 2}, 40, 300)}};
}

MissionPlan mission() {
  MissionPlan m;
  m.mission_id = 7;
  m.central_uav_id = 1;
  m.cruise_speed = 2.0;
  m.waypoints = {{0, {0, 0, 2}, 0, 0, 1e6, 0},
                 {3, {6, 0, 2}, 12, 0, 100, 2},
                 {4, {6, 6, 2}, 18, 0, 20, 2},
                 {0, {0, 0, 2}, 30, 0, 1e6, 0}};
  m.slots = {{1, {0, 0, 0}}};
  return m;
}

TEST(PrizeBook, TheFilesPrizesForItsPois) {
  const auto r = mission_prizes(mission(), book());
  const auto* of = std::get_if<std::map<uint32_t, double>>(&r);
  ASSERT_NE(of, nullptr) << std::get<std::string>(r);
  EXPECT_EQ(*of, (std::map<uint32_t, double>{{3, 20.0}, {4, 15.0}}));
}

TEST(PrizeBook, ADifferentPoiHasNoPrizeAndSaysWhich) {
  MissionPlan moved = mission();
  moved.waypoints[2].position.x() += 0.5;
  EXPECT_EQ(std::get<std::string>(mission_prizes(moved, book())),
            "POI 4 of mission 7 lies elsewhere than in the scenario's POI file pois.csv");
  MissionPlan window = mission();
  window.waypoints[1].window_close = 90;
  EXPECT_EQ(std::get<std::string>(mission_prizes(window, book())),
            "POI 3 of mission 7 has another window or service time than in the scenario's POI "
            "file pois.csv");
  MissionPlan other = mission();
  other.waypoints[1].poi_id = 9;
  EXPECT_EQ(std::get<std::string>(mission_prizes(other, book())),
            "POI 9 of mission 7 is not in the scenario's POI file pois.csv");
}

monitor::Snapshot snapshot_at_poi3() {
  monitor::Snapshot s;
  s.monitor_time_s = 1.0;
  s.swarm.mission_id = 7;
  s.swarm.central_id = 1;
  s.swarm.mission_time = 25.0;
  return s;
}

TEST(PrizeBook, StateAddsUpThePoisReachedInTheirWindow) {
  ConsoleModel model(ConsoleParams{});
  model.set_prize_book(book());
  const std::optional<MissionPlan> plan = mission();
  monitor::MissionProgress progress(1.0);
  progress.on_mission(*plan);
  progress.on_execute(100.0);
  // POI 3 reached at mission time 12 s (in its window); POI 4's window
  // closed at 20 s unreached.
  progress.on_central_odometry(100.0, {0, 0, 2});
  progress.on_central_odometry(112.0, {6.2, 0, 2});
  const nlohmann::json prize =
      model.update(snapshot_at_poi3(), plan, progress).full["mission"]["prize"];
  EXPECT_EQ(prize["collected"], 20.0);
  EXPECT_EQ(prize["source"], "the scenario's POI file pois.csv");
  EXPECT_TRUE(prize["unknown_reason"].is_null());
}

TEST(PrizeBook, StateWithoutABookOrAMatchSaysWhy) {
  const std::optional<MissionPlan> plan = mission();
  monitor::MissionProgress progress(1.0);
  progress.on_mission(*plan);
  ConsoleModel bare(ConsoleParams{});
  nlohmann::json prize = bare.update(snapshot_at_poi3(), plan, progress).full["mission"]["prize"];
  EXPECT_TRUE(prize["collected"].is_null());
  EXPECT_NE(prize["unknown_reason"].get<std::string>().find("no topic carries the prizes"),
            std::string::npos);
  ConsoleModel other(ConsoleParams{});
  PrizeBook b = book();
  b.pois[0].position.y() = 1.0;
  other.set_prize_book(b);
  prize = other.update(snapshot_at_poi3(), plan, progress).full["mission"]["prize"];
  EXPECT_TRUE(prize["collected"].is_null());
  EXPECT_EQ(prize["unknown_reason"],
            "POI 3 of mission 7 lies elsewhere than in the scenario's POI file pois.csv");
}

}  // namespace
}  // namespace swarm::console
