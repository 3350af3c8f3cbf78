#include "swarm/perception/distance_transform_1d.hpp"

#include <algorithm>

namespace swarm::perception {

void opposite_state_squared_distance(const std::uint8_t* occupied, int n, std::int32_t* out) {
  // Forward sweep: distance to the last cell of the other state on the left;
  // backward sweep: the same on the right. Within a run of equal states the
  // nearest other-state cell is the one just outside the run. Written without
  // branches on the data (cmov), which is what makes it cheap on long runs.
  // kFar stands for "none": far enough that (i - kFar)^2 exceeds every real
  // squared distance yet fits in 32 bits for lines up to kMaxLineCells.
  constexpr int kFar = -(1 << 15);
  constexpr std::int32_t kNoneThreshold = kMaxLineCells * kMaxLineCells;
  int last = kFar;
  out[0] = 0;
  for (int i = 1; i < n; ++i) {
    last = occupied[i] != occupied[i - 1] ? i - 1 : last;
    const int d = i - last;
    out[i] = d * d;
  }
  out[0] = (0 - kFar) * (0 - kFar);
  last = n - 1 - kFar;  // "none" on the right
  for (int i = n - 2; i >= 0; --i) {
    last = occupied[i] != occupied[i + 1] ? i + 1 : last;
    const int d = last - i;
    out[i] = std::min(out[i], d * d);
  }
  for (int i = 0; i < n; ++i) {
    out[i] = out[i] >= kNoneThreshold ? kInfiniteSquaredDistance : out[i];
  }
}

LowerEnvelope::LowerEnvelope(int max_length)
    : sites_(static_cast<std::size_t>(max_length)),
      site_height_(static_cast<std::size_t>(max_length)),
      bound_numerator_(static_cast<std::size_t>(max_length)),
      bound_denominator_(static_cast<std::size_t>(max_length)) {}

template <class IsSite>
int LowerEnvelope::build(const std::int32_t* f, int n, IsSite is_site) {
  int* v = sites_.data();
  std::int64_t* h = site_height_.data();
  std::int64_t* num = bound_numerator_.data();
  std::int64_t* den = bound_denominator_.data();
  int k = -1;  // index of the rightmost parabola in the envelope
  for (int q = 0; q < n; ++q) {
    if (!is_site(q)) continue;
    const std::int64_t hq = static_cast<std::int64_t>(f[q]) + static_cast<std::int64_t>(q) * q;
    // Parabola q lies below parabola p right of (hq - hp) / (2 (q - p)); p
    // is dropped while that is at or left of p's own left bound.
    std::int64_t s_num = 0;
    std::int64_t s_den = 1;
    while (k >= 0) {
      s_num = hq - h[k];
      s_den = 2 * static_cast<std::int64_t>(q - v[k]);
      if (k == 0 || s_num * den[k] > num[k] * s_den) break;
      --k;
    }
    ++k;
    v[k] = q;
    h[k] = hq;
    num[k] = s_num;
    den[k] = s_den;
  }
  return k;
}

void LowerEnvelope::transform(const std::int32_t* f, int n, std::int32_t* out) {
  const int last = build(f, n, [f](int q) { return f[q] != kInfiniteSquaredDistance; });
  if (last < 0) {
    std::fill(out, out + n, kInfiniteSquaredDistance);
    return;
  }
  int j = 0;
  for (int i = 0; i < n; ++i) {
    // Next parabola once its left bound is below i.
    while (j < last && bound_numerator_[j + 1] < i * bound_denominator_[j + 1]) ++j;
    const int d = i - sites_[j];
    out[i] = f[sites_[j]] + d * d;
  }
}

void LowerEnvelope::fold_min_same_state(const std::int32_t* f, const std::uint8_t* state,
                                        std::uint8_t site_state, int n, std::int32_t* out) {
  const int last = build(f, n, [f, state, site_state](int q) {
    return state[q] == site_state && f[q] != kInfiniteSquaredDistance;
  });
  if (last < 0) return;
  int j = 0;
  for (int i = 0; i < n; ++i) {
    while (j < last && bound_numerator_[j + 1] < i * bound_denominator_[j + 1]) ++j;
    if (state[i] != site_state) continue;
    const int d = i - sites_[j];
    out[i] = std::min(out[i], f[sites_[j]] + d * d);
  }
}

}  // namespace swarm::perception
