// One-dimensional building blocks of the separable exact Euclidean distance
// transform (Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled
// Functions", Theory of Computing 8, 2012). Distances are squared and in
// cells, so every value is an exact integer.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace swarm::perception {

// "No site on this line / in this window".
inline constexpr std::int32_t kInfiniteSquaredDistance = std::numeric_limits<std::int32_t>::max();
// Longest line the 32-bit squared distances support.
inline constexpr int kMaxLineCells = 8192;

// out[i] = squared distance (cells) from cell i to the nearest cell j whose
// occupancy differs from cell i's, or kInfiniteSquaredDistance if none.
// This is the first separable pass for both signs at once: a free cell's
// distance to the nearest occupied cell, an occupied cell's distance to the
// nearest free cell.
void opposite_state_squared_distance(const std::uint8_t* occupied, int n, std::int32_t* out);

// Lower envelope of parabolas: out[i] = min_j (f[j] + (i - j)^2) over the
// sites j with f[j] != kInfiniteSquaredDistance; kInfiniteSquaredDistance when
// there is no site. Holds its scratch space so repeated calls do not allocate.
class LowerEnvelope {
 public:
  explicit LowerEnvelope(int max_length);
  void transform(const std::int32_t* f, int n, std::int32_t* out);

 private:
  std::vector<int> sites_;      // positions of the parabolas in the envelope
  std::vector<double> bounds_;  // left boundary of each parabola's interval
};

}  // namespace swarm::perception
