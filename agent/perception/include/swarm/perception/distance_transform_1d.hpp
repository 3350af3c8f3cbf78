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
//
// The interval bounds between parabolas are kept as exact fractions and
// compared by 64-bit cross-multiplication: the envelope is the same as with
// the textbook floating-point bounds (distinct bounds differ by at least
// 1 / (4 n^2), far above double rounding), without a division per site.
class LowerEnvelope {
 public:
  explicit LowerEnvelope(int max_length);
  void transform(const std::int32_t* f, int n, std::int32_t* out);
  // One sign of a signed line: the sites are the cells j with
  // state[j] == site_state and a finite f[j]; at every cell i with
  // state[i] == site_state, out[i] = min(out[i], min_j (f[j] + (i - j)^2)).
  // Cells of the other state keep their out value.
  void fold_min_same_state(const std::int32_t* f, const std::uint8_t* state,
                           std::uint8_t site_state, int n, std::int32_t* out);

 private:
  // Builds the envelope of the sites f[q] with is_site(q); returns the index
  // of its rightmost parabola, -1 without sites.
  template <class IsSite>
  int build(const std::int32_t* f, int n, IsSite is_site);

  std::vector<int> sites_;                 // positions of the parabolas in the envelope
  std::vector<std::int64_t> site_height_;  // f[site] + site^2 of each parabola
  // Left bound of parabola k's interval: bound_numerator_[k] / bound_denominator_[k]
  // (denominator > 0); parabola 0 starts at minus infinity.
  std::vector<std::int64_t> bound_numerator_;
  std::vector<std::int64_t> bound_denominator_;
};

}  // namespace swarm::perception
