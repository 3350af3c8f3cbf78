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
      bounds_(static_cast<std::size_t>(max_length) + 1) {}

void LowerEnvelope::transform(const std::int32_t* f, int n, std::int32_t* out) {
  int* v = sites_.data();
  double* z = bounds_.data();
  int k = -1;  // index of the rightmost parabola in the envelope
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInfiniteSquaredDistance) continue;
    const std::int64_t fq = static_cast<std::int64_t>(f[q]) + static_cast<std::int64_t>(q) * q;
    double s = 0.0;
    while (k >= 0) {
      const int p = v[k];
      const std::int64_t fp = static_cast<std::int64_t>(f[p]) + static_cast<std::int64_t>(p) * p;
      // Where parabola q starts to lie below parabola p.
      s = static_cast<double>(fq - fp) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
  }
  if (k < 0) {
    std::fill(out, out + n, kInfiniteSquaredDistance);
    return;
  }
  z[k + 1] = std::numeric_limits<double>::infinity();
  int j = 0;
  for (int i = 0; i < n; ++i) {
    while (z[j + 1] < i) ++j;
    const int d = i - v[j];
    out[i] = f[v[j]] + d * d;
  }
}

}  // namespace swarm::perception
