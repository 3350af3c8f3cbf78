// POI readers: good files parse; every listed bad input is rejected with a
// message naming file, line and field.
#include <gtest/gtest.h>

#include <string>

#include "swarm/common/config.hpp"
#include "swarm/groundstation/benchmark_io.hpp"
#include "swarm/groundstation/poi_io.hpp"

namespace swarm::groundstation {
namespace {

const std::string kCsvHead =
    "# test\nhome,0,0,2\nstart_time,5\narea,-10,-10,0,100,100,50\n"
    "id,name,x,y,z,prize,window_open,window_close,service\n";

// Runs `parse` and returns the ConfigError message (empty if none).
template <class F>
std::string error_of(F&& parse) {
  try {
    parse();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PoiCsv, ParsesAValidFile) {
  const auto m = parse_poi_csv(
      kCsvHead + "1,bridge,10,5,3,10,0,120,5\n2,school,20,20,3,7.5,20,160,0\n", "m.csv");
  EXPECT_EQ(m.home, Eigen::Vector3d(0, 0, 2));
  EXPECT_DOUBLE_EQ(m.start_time_s, 5.0);
  ASSERT_TRUE(m.area.has_value());
  ASSERT_EQ(m.pois.size(), 2u);
  EXPECT_EQ(m.pois[1].id, 2u);
  EXPECT_EQ(m.pois[1].name, "school");
  EXPECT_DOUBLE_EQ(m.pois[1].prize, 7.5);
  EXPECT_DOUBLE_EQ(m.pois[0].window_close_s, 120.0);
  EXPECT_DOUBLE_EQ(m.pois[0].service_s, 5.0);
}

struct BadCsv {
  const char* what;
  std::string body;      // POI rows after the header
  std::string expected;  // substrings of the message
  std::string field;
};

TEST(PoiCsv, RejectsEveryListedErrorWithFileLineAndField) {
  const BadCsv cases[] = {
      {"close before open", "1,a,1,1,1,10,50,40,0\n", "m.csv:6:", "window_close"},
      {"negative prize", "1,a,1,1,1,-1,0,40,0\n", "m.csv:6:", "prize"},
      {"duplicate id", "1,a,1,1,1,1,0,40,0\n1,b,2,2,2,1,0,40,0\n", "m.csv:7:", "id"},
      {"non-finite number", "1,a,nan,1,1,1,0,40,0\n", "m.csv:6:", "x"},
      {"infinite number", "1,a,1,1,1,inf,0,40,0\n", "m.csv:6:", "prize"},
      {"outside the area", "1,a,500,1,1,1,0,40,0\n", "m.csv:6:", "outside"},
      {"malformed number", "1,a,1,1,1,1,0,4x0,0\n", "m.csv:6:", "window_close"},
      {"negative service", "1,a,1,1,1,1,0,40,-3\n", "m.csv:6:", "service"},
      {"zero id", "0,a,1,1,1,1,0,40,0\n", "m.csv:6:", "id"},
      {"missing field", "1,a,1,1,1,1,0,40\n", "m.csv:6:", "9 fields"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string msg = error_of([&] { parse_poi_csv(kCsvHead + c.body, "m.csv"); });
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
  }
}

TEST(PoiCsv, RejectsMissingHomeAndHeaderAndHomeOutsideArea) {
  EXPECT_NE(error_of([] {
              parse_poi_csv("id,name,x,y,z,prize,window_open,window_close,service\n", "m.csv");
            }).find("home"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_poi_csv("home,0,0,0\n", "m.csv"); }).find("header"),
            std::string::npos);
  const std::string msg = error_of([] {
    parse_poi_csv(
        "home,900,0,0\narea,0,0,0,10,10,10\nid,name,x,y,z,prize,window_open,"
        "window_close,service\n",
        "m.csv");
  });
  EXPECT_NE(msg.find("m.csv:1:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside"), std::string::npos) << msg;
  EXPECT_NE(error_of([] { read_poi_csv("/nonexistent/file.csv"); }).find("/nonexistent/file.csv"),
            std::string::npos);
}

const std::string kYamlHead =
    "home: [0, 0, 2]\nstart_time_s: 0\narea: {min: [-10, -10, 0], max: [100, 100, 50]}\npois:\n";

TEST(PoiYaml, ParsesAValidFile) {
  const auto m = parse_poi_yaml(kYamlHead +
                                    "  - {id: 3, name: a, position: [1, 2, 3], prize: 4, "
                                    "window_open_s: 5, window_close_s: 60, service_s: 2}\n",
                                "m.yaml");
  ASSERT_EQ(m.pois.size(), 1u);
  EXPECT_EQ(m.pois[0].id, 3u);
  EXPECT_EQ(m.pois[0].position, Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(m.pois[0].service_s, 2.0);
}

TEST(PoiYaml, RejectsEveryListedErrorWithFileLineAndField) {
  const std::string ok_rest = "window_open_s: 5, window_close_s: 60}\n";
  const BadCsv cases[] = {
      {"close before open",
       "  - {id: 1, position: [1, 1, 1], prize: 1, window_open_s: 50, window_close_s: 40}\n",
       "line 5", "window_close_s"},
      {"negative prize", "  - {id: 1, position: [1, 1, 1], prize: -2, " + ok_rest, "line 5",
       "prize"},
      {"duplicate id",
       "  - {id: 1, position: [1, 1, 1], prize: 1, " + ok_rest +
           "  - {id: 1, position: [2, 2, 2], prize: 1, " + ok_rest,
       "line 6", "pois[1].id"},
      {"non-finite number", "  - {id: 1, position: [1, .nan, 1], prize: 1, " + ok_rest, "line 5",
       "position"},
      {"outside the area", "  - {id: 1, position: [1, 1, 99], prize: 1, " + ok_rest, "line 5",
       "outside"},
      {"unknown key", "  - {id: 1, position: [1, 1, 1], prize: 1, colour: red, " + ok_rest,
       "line 5", "pois[0].colour"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string msg = error_of([&] { parse_poi_yaml(kYamlHead + c.body, "m.yaml"); });
    EXPECT_NE(msg.find("m.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
  }
}

TEST(BenchmarkIo, TruncatesDistancesAsTheBenchmarkConventionSays) {
  EXPECT_DOUBLE_EQ(truncated_distance(3.0, 4.0, 1), 5.0);
  EXPECT_DOUBLE_EQ(truncated_distance(1.0, 1.0, 1), 1.4);  // 1.41421...
  EXPECT_DOUBLE_EQ(truncated_distance(1.0, 1.0, 2), 1.41);
  EXPECT_DOUBLE_EQ(truncated_distance(0.0, 2.99, 1), 2.9);  // truncated, not rounded
}

TEST(BenchmarkIo, ParsesToptwAndRejectsBadLines) {
  const std::string text =
      "1 1 2 1\n0 200\n 0 0 0 0 0 0 0 0 100\n 1 3 4 10 5 1 1 1 10 50\n 2 0 1 0 7 1 2 1 2 0 90\n";
  const PlanningProblem p = parse_toptw(text, "t.txt", 1);
  ASSERT_EQ(p.node_count(), 3);
  EXPECT_DOUBLE_EQ(p.travel_s(0, 1), 5.0);
  EXPECT_DOUBLE_EQ(p.deadline_s, 100.0);
  EXPECT_DOUBLE_EQ(p.prize[2], 7.0);
  EXPECT_DOUBLE_EQ(p.service_s[1], 10.0);
  EXPECT_DOUBLE_EQ(p.open_s[1], 10.0);
  EXPECT_DOUBLE_EQ(p.close_s[2], 90.0);
  const std::string bad = "1 1 1 1\n0 200\n 0 0 0 0 0 0 0 0 100\n 1 3 4 10 5 1 1 1 60 50\n";
  const std::string msg = error_of([&] { parse_toptw(bad, "t.txt", 1); });
  EXPECT_NE(msg.find("t.txt:4:"), std::string::npos) << msg;
  const std::string truncated = "1 1 3 1\n0 200\n 0 0 0 0 0 0 0 0 100\n";
  EXPECT_NE(error_of([&] { parse_toptw(truncated, "t.txt", 1); }).find("vertex lines"),
            std::string::npos);
}

TEST(BenchmarkIo, ParsesTsptwDzn) {
  const std::string text =
      "N = 2;\nTravelTimes = array2d(0..N, 0..N, [| 0, 3, 4 | 3, 0, 5 | 4, 5, 0 |]);\n"
      "TimeWindows = array2d(1..2, 0..N, [| 0, 1, 2 | 50, 10, 20 |]);\n";
  const PlanningProblem p = parse_tsptw_dzn(text, "x.dzn");
  ASSERT_EQ(p.node_count(), 3);
  EXPECT_DOUBLE_EQ(p.travel_s(1, 2), 5.0);
  EXPECT_DOUBLE_EQ(p.close_s[2], 20.0);
  EXPECT_DOUBLE_EQ(p.deadline_s, 50.0);
  EXPECT_DOUBLE_EQ(p.prize[1], 1.0);
  EXPECT_NE(error_of([] {
              parse_tsptw_dzn(
                  "N = 2;\nTravelTimes = array2d(0..N, 0..N, [| 0 |]);\n"
                  "TimeWindows = array2d(1..2, 0..N, [| 0 | 1 |]);",
                  "x.dzn");
            }).find("TravelTimes"),
            std::string::npos);
}

// Counts out of range (found by the long fuzz runs: a pattern count of
// 1.9e75 was cast to an integer, a 20-digit N escaped std::stoi).
TEST(BenchmarkIo, CountsOutOfRangeAreRefusedWithTheField) {
  const std::string huge_patterns =
      "1 1 1 1\n0 200\n 0 0 0 0 0 0 0 0 100\n 1 3 4 10 5 1 1e75 1 10 50\n";
  EXPECT_NE(error_of([&] { parse_toptw(huge_patterns, "t.txt", 1); }).find("t.txt:4:"),
            std::string::npos);
  const std::string fractional =
      "1 1 1 1\n0 200\n 0 0 0 0 0 0 0 0 100\n 1 3 4 10 5 1 1.5 1 10 50\n";
  EXPECT_NE(error_of([&] { parse_toptw(fractional, "t.txt", 1); }).find("pattern count"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_toptw("1 1 1e12 1\n0 200\n 0 0 0 0 0 0 0 0 100\n", "t.txt", 1);
            }).find("field 'N'"),
            std::string::npos);
  for (const char* n : {"77777777777777777777", "10001"}) {
    const std::string msg = error_of([&] {
      parse_tsptw_dzn(std::string("N = ") + n + ";\nTravelTimes = array2d(0..N, 0..N, [| 0 |]);\n",
                      "x.dzn");
    });
    EXPECT_NE(msg.find("x.dzn: 'N' must be at most"), std::string::npos) << n << ": " << msg;
  }
}

}  // namespace
}  // namespace swarm::groundstation
