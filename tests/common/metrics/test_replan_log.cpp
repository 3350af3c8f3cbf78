// planner-<id>.csv reader and replan statistics: a missing file is "no
// data", a torn last line is counted, a wrong header is an error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "swarm/metrics/replan_log.hpp"

namespace swarm::metrics {
namespace {

class ReplanLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::path(::testing::TempDir()) /
        ("replan-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(ReplanLogTest, MissingFileIsNoData) {
  EXPECT_FALSE(read_replan_log((dir_ / "planner-9.csv").string()).has_value());
  const ReplanStats st = replan_stats({});
  EXPECT_EQ(st.count, 0u);
  EXPECT_TRUE(std::isnan(st.median_ms));
  EXPECT_TRUE(std::isnan(st.p99_ms));
}

TEST_F(ReplanLogTest, ReadsRowsAndCountsATornLine) {
  const std::string path = write("planner-1.csv",
                                 "time,solve_ms,status,iterations,trigger\n"
                                 "1.0000,2.5000,converged,30,period\n"
                                 "1.5000,4.5000,max_iterations,100,obstacle\n"
                                 "2.0000,1.0");
  const auto log = read_replan_log(path);
  ASSERT_TRUE(log.has_value());
  ASSERT_EQ(log->samples.size(), 2u);
  EXPECT_DOUBLE_EQ(log->samples[1].solve_ms, 4.5);
  EXPECT_EQ(log->samples[1].status, "max_iterations");
  EXPECT_EQ(log->samples[1].iterations, 100);
  EXPECT_EQ(log->samples[1].trigger, "obstacle");
  EXPECT_EQ(log->malformed_rows, 1u);
}

TEST_F(ReplanLogTest, ReadsPlanCoverageAndPoolsIt) {
  const std::string path =
      write("planner-3.csv",
            "time,solve_ms,status,iterations,trigger,plan_samples,plan_unobserved\n"
            "1.0000,2.5000,optimized,30,periodic,40,10\n"
            "1.1000,2.0000,fallback brake,12,obstacle,,\n"  // no plan broadcast
            "1.2000,2.0000,optimized,12,periodic,30,31\n"   // more unobserved than samples
            "1.3000,2.0000,optimized,12,periodic,30,\n"     // one column only
            "1.4000,2.0000,optimized,12,periodic,-1,0\n"
            "1.5000,3.0000,optimized,20,peer,20,0\n");
  const auto log = read_replan_log(path);
  ASSERT_TRUE(log.has_value());
  ASSERT_EQ(log->samples.size(), 3u);
  EXPECT_EQ(log->malformed_rows, 3u);
  EXPECT_EQ(log->samples[0].plan_samples, 40);
  EXPECT_EQ(log->samples[0].plan_unobserved, 10);
  EXPECT_FALSE(log->samples[1].plan_samples.has_value());
  EXPECT_EQ(log->samples[1].status, "fallback brake");
  const ReplanStats st = replan_stats({*log});
  EXPECT_EQ(st.plan_samples, 60u);
  EXPECT_EQ(st.plan_unobserved, 10u);
  // A log of the format before the coverage columns still reads.
  const auto old = read_replan_log(write("planner-4.csv",
                                         "time,solve_ms,status,iterations,trigger\n"
                                         "1.0000,2.5000,optimized,30,periodic\n"));
  ASSERT_TRUE(old.has_value());
  ASSERT_EQ(old->samples.size(), 1u);
  EXPECT_FALSE(old->samples[0].plan_samples.has_value());
}

TEST_F(ReplanLogTest, WrongHeaderThrows) {
  const std::string path = write("planner-2.csv", "t,ms\n1,2\n");
  EXPECT_THROW(read_replan_log(path), std::runtime_error);
}

TEST_F(ReplanLogTest, StatisticsPoolEveryUav) {
  // UAV 1: 1..50 ms, UAV 2: 51..100 ms: pooled median 50.5, p99 99.01.
  std::string a = "time,solve_ms,status,iterations,trigger\n";
  std::string b = a;
  for (int i = 1; i <= 50; ++i) a += std::to_string(i) + "," + std::to_string(i) + ",ok,1,period\n";
  for (int i = 51; i <= 100; ++i)
    b += std::to_string(i) + "," + std::to_string(i) + ",fail,1,period\n";
  const ReplanStats st = replan_stats(
      {*read_replan_log(write("planner-1.csv", a)), *read_replan_log(write("planner-2.csv", b))});
  EXPECT_EQ(st.count, 100u);
  EXPECT_EQ(st.logs, 2u);
  EXPECT_DOUBLE_EQ(st.median_ms, 50.5);
  EXPECT_NEAR(st.p99_ms, 99.01, 1e-9);
  EXPECT_DOUBLE_EQ(st.max_ms, 100.0);
  EXPECT_EQ(st.by_status.at("ok"), 50u);
  EXPECT_EQ(st.by_status.at("fail"), 50u);
}

// Stretches without an optimized plan: 2.0 -> 4.5 s (two fallbacks, then
// optimized), and 7.0 s to the end of the run at 9.0 s.
TEST_F(ReplanLogTest, LongestTimeWithoutAnOptimizedPlan) {
  const ReplanLog log = *read_replan_log(write("planner-1.csv",
                                               "time,solve_ms,status,iterations,trigger\n"
                                               "1.0,1,optimized,5,periodic\n"
                                               "2.0,1,fallback brake,60,obstacle\n"
                                               "3.0,1,fallback brake,60,obstacle\n"
                                               "4.5,1,optimized,9,periodic\n"
                                               "7.0,1,emergency,0,obstacle\n"));
  EXPECT_DOUBLE_EQ(longest_without_optimized_plan_s(log, 9.0), 2.5);
  EXPECT_DOUBLE_EQ(longest_without_optimized_plan_s(log, 12.0), 5.0);
  ReplanLog all_optimized;
  all_optimized.samples = {{1.0, 1.0, kOptimizedStatus, 1, "periodic", std::nullopt, std::nullopt}};
  EXPECT_DOUBLE_EQ(longest_without_optimized_plan_s(all_optimized, 100.0), 0.0);
  EXPECT_DOUBLE_EQ(longest_without_optimized_plan_s(ReplanLog{}, 100.0), 0.0);
}

}  // namespace
}  // namespace swarm::metrics
