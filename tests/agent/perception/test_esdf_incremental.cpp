// Incremental updates against rebuild() and brute force on seeded random
// sequences of occupancy flips and window shifts. The incremental path skips
// or patches lines (esdf.hpp), so its field must equal the from-scratch
// recomputation bit for bit, not only within a tolerance, after every update.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <ostream>
#include <random>
#include <string>
#include <tuple>

#include "esdf_reference.hpp"
#include "swarm/perception/esdf.hpp"

namespace swarm::perception {
namespace {

constexpr double kExactTolerance = 1e-5;  // [m], see test_esdf.cpp
constexpr int kSteps = 60;                // updates per sequence
constexpr int kBruteForceEvery = 6;       // brute force is O(voxels^2): every few updates

struct SequenceCase {
  Eigen::Vector3i size;
  double density;         // initial and entering occupancy probability
  double max_distance_m;  // 0: no saturation
  double shift_probability;
  bool entering_occupied;  // occupancy the window gives entering voxels
  std::uint64_t seed;
};

std::ostream& operator<<(std::ostream& os, const SequenceCase& c) {
  return os << "size " << c.size.transpose() << " density " << c.density << " max distance "
            << c.max_distance_m << " shift p " << c.shift_probability << " entering occupied "
            << c.entering_occupied << " seed " << c.seed;
}

using GlobalVoxel = std::tuple<int, int, int>;

GlobalVoxel key(const Eigen::Vector3i& g) { return {g.x(), g.y(), g.z()}; }

// The occupancy each global voxel of the window should have, kept apart from
// the Esdf so that its own bookkeeping is checked too.
class ExpectedOccupancy {
 public:
  explicit ExpectedOccupancy(const Esdf& esdf) {
    const WindowGeometry& g = esdf.geometry();
    for (std::size_t i = 0; i < g.voxel_count(); ++i)
      occupied_[key(g.global_of_index(i))] = esdf.occupied(i);
  }
  void set(const Eigen::Vector3i& g, bool occupied) { occupied_[key(g)] = occupied; }
  void shift(const WindowGeometry& new_window, bool entering_occupied) {
    std::map<GlobalVoxel, bool> kept;
    for (std::size_t i = 0; i < new_window.voxel_count(); ++i) {
      const GlobalVoxel v = key(new_window.global_of_index(i));
      const auto it = occupied_.find(v);
      kept[v] = it == occupied_.end() ? entering_occupied : it->second;
    }
    occupied_.swap(kept);
  }
  void expect_equal(const Esdf& esdf, const std::string& context) const {
    const WindowGeometry& g = esdf.geometry();
    ASSERT_EQ(occupied_.size(), g.voxel_count()) << context;
    for (std::size_t i = 0; i < g.voxel_count(); ++i) {
      ASSERT_EQ(esdf.occupied(i), occupied_.at(key(g.global_of_index(i))))
          << context << ": voxel " << g.global_of_index(i).transpose();
    }
  }

 private:
  std::map<GlobalVoxel, bool> occupied_;
};

void expect_bit_identical(const Esdf& incremental, const Esdf& rebuilt,
                          const std::string& context) {
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < incremental.geometry().voxel_count(); ++i) {
    const float a = incremental.voxel_distance(i);
    const float b = rebuilt.voxel_distance(i);
    if (std::memcmp(&a, &b, sizeof(float)) != 0 && ++mismatches <= 5) {
      ADD_FAILURE() << context << ": voxel "
                    << incremental.geometry().global_of_index(i).transpose() << " incremental " << a
                    << " rebuild " << b;
    }
  }
  EXPECT_EQ(mismatches, 0u) << context;
}

void expect_matches_brute_force(const Esdf& esdf, const std::string& context) {
  const std::vector<double> reference = test::brute_force_sdf(esdf);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    if (std::abs(esdf.voxel_distance(i) - reference[i]) > kExactTolerance && ++mismatches <= 5) {
      ADD_FAILURE() << context << ": voxel " << esdf.geometry().global_of_index(i).transpose()
                    << " esdf " << esdf.voxel_distance(i) << " brute force " << reference[i];
    }
  }
  EXPECT_EQ(mismatches, 0u) << context;
}

class EsdfIncrementalSequence : public ::testing::TestWithParam<SequenceCase> {};

TEST_P(EsdfIncrementalSequence, EveryUpdateEqualsRebuildAndBruteForce) {
  const SequenceCase c = GetParam();
  std::mt19937_64 rng(c.seed);
  WindowGeometry geometry(0.1, c.size);
  geometry.set_origin(Eigen::Vector3i(-c.size.x() / 2, -c.size.y() / 2, -2));
  Esdf esdf(geometry, false, c.max_distance_m);
  std::bernoulli_distribution occupied(c.density);
  for (std::size_t i = 0; i < geometry.voxel_count(); ++i) esdf.set_occupied(i, occupied(rng));
  esdf.update();
  ExpectedOccupancy expected(esdf);

  std::uniform_int_distribution<std::size_t> any_voxel(0, geometry.voxel_count() - 1);
  std::uniform_int_distribution<int> shift_cells(-3, 3);
  std::uniform_int_distribution<int> shift_axis(0, 3);  // 3: all axes
  std::uniform_int_distribution<int> near(-2, 2);
  std::bernoulli_distribution shift(c.shift_probability);
  // Few flips reach the patched z lines (few changed inputs per line); many
  // flips, clustered or spread, force recomputation.
  const int flip_counts[] = {1, 1, 2, 3, 5, 8, 40};
  std::uniform_int_distribution<int> flip_count(0, std::size(flip_counts) - 1);
  for (int step = 0; step < kSteps; ++step) {
    const std::string context = "step " + std::to_string(step);
    if (shift(rng)) {
      Eigen::Vector3i delta = Eigen::Vector3i::Zero();
      const int axis = shift_axis(rng);
      for (int a = 0; a < 3; ++a) {
        if (axis == 3 || axis == a) delta[a] = shift_cells(rng);
      }
      const Eigen::Vector3i old_origin = esdf.geometry().origin();
      esdf.shift_to(old_origin + delta, c.entering_occupied);
      expected.shift(esdf.geometry(), c.entering_occupied);
      // The sensor sees part of what entered.
      WindowGeometry window = esdf.geometry();
      window.for_each_entering(old_origin, window.origin(), [&](std::size_t i) {
        if (!occupied(rng)) return;
        esdf.set_occupied(i, !c.entering_occupied);
        expected.set(window.global_of_index(i), !c.entering_occupied);
      });
    }
    const int flips = flip_counts[flip_count(rng)];
    const std::size_t centre = any_voxel(rng);
    const bool clustered = flips > 3 && std::bernoulli_distribution(0.5)(rng);
    for (int k = 0; k < flips; ++k) {
      std::size_t i = any_voxel(rng);
      if (clustered) {
        const WindowGeometry& g = esdf.geometry();
        const Eigen::Vector3i v =
            g.global_of_index(centre) + Eigen::Vector3i(near(rng), near(rng), near(rng));
        if (!g.contains(v)) continue;
        i = g.index(v);
      }
      const bool now = !esdf.occupied(i);
      esdf.set_occupied(i, now);
      expected.set(esdf.geometry().global_of_index(i), now);
    }
    esdf.update();
    ASSERT_FALSE(esdf.pending()) << context;
    expected.expect_equal(esdf, context);
    Esdf rebuilt = esdf;
    rebuilt.rebuild();
    expect_bit_identical(esdf, rebuilt, context);
    if (step % kBruteForceEvery == 0) expect_matches_brute_force(esdf, context);
    if (::testing::Test::HasFailure()) return;
  }
  expect_matches_brute_force(esdf, "final");
}

INSTANTIATE_TEST_SUITE_P(Sequences, EsdfIncrementalSequence,
                         ::testing::Values(SequenceCase{{14, 12, 10}, 0.02, 0.3, 0.0, false, 1},
                                           SequenceCase{{14, 12, 10}, 0.02, 0.3, 0.3, false, 2},
                                           SequenceCase{{14, 12, 10}, 0.1, 0.5, 0.3, false, 3},
                                           SequenceCase{{16, 9, 12}, 0.05, 0.0, 0.3, false, 4},
                                           SequenceCase{{12, 12, 8}, 0.3, 0.25, 0.4, true, 5},
                                           SequenceCase{{10, 14, 16}, 0.01, 0.4, 0.2, false, 6},
                                           SequenceCase{{20, 6, 9}, 0.6, 0.2, 0.3, true, 7},
                                           SequenceCase{{12, 11, 13}, 0.005, 0.0, 0.5, false, 8}));

// A grown input whose old term reached a voxel exactly at the saturation
// bound, past voxels that other sources keep lower: the term at the bound
// still counts (here the only source of the voxel's value), so the voxel must
// saturate after the input's obstacle goes away.
TEST(EsdfIncremental, GrownInputAtTheSaturationBoundIsNotMissed) {
  constexpr double kMaxDistance = 0.361;  // [m]: 13 squared cells at 0.1 m
  WindowGeometry geometry(0.1, Eigen::Vector3i(12, 12, 12));
  Esdf esdf(geometry, false, kMaxDistance);
  // Along the z line x = y = 4: an occupied voxel two cells below z = 4,
  // whose y-pass value (9: the obstacle 3 cells away along x) reaches z = 6
  // as 9 + 2^2 = 13 while the occupied voxel keeps z = 3..5 lower.
  const Eigen::Vector3i below(4, 4, 2);
  const Eigen::Vector3i obstacle(7, 4, 4);
  const Eigen::Vector3i probe(4, 4, 6);
  esdf.set_occupied(geometry.index(below), true);
  esdf.set_occupied(geometry.index(obstacle), true);
  esdf.update();
  ASSERT_FLOAT_EQ(esdf.voxel_distance(geometry.index(probe)), std::sqrt(13.0f) * 0.1f);
  esdf.set_occupied(geometry.index(obstacle), false);
  esdf.update();
  EXPECT_FLOAT_EQ(esdf.voxel_distance(geometry.index(probe)), esdf.saturation_distance());
  Esdf rebuilt = esdf;
  rebuilt.rebuild();
  expect_bit_identical(esdf, rebuilt, "after the obstacle went away");
  expect_matches_brute_force(esdf, "after the obstacle went away");
}

}  // namespace
}  // namespace swarm::perception
