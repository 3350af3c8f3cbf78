#include "swarm/metrics/poi_arrivals.hpp"

#include <utility>

namespace swarm::metrics {

PoiArrivals::PoiArrivals(std::vector<PoiTarget> targets)
    : targets_(std::move(targets)), arrivals_(targets_.size()) {}

std::vector<std::size_t> PoiArrivals::observe(const Eigen::Vector3d& position, double radius_m,
                                              double t) {
  std::vector<std::size_t> recorded;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    if ((position - targets_[i].position).norm() > radius_m) continue;
    const std::optional<double>& a = arrivals_[i];
    const bool better = !a || (!targets_[i].in_window(*a) && targets_[i].in_window(t));
    if (!better) continue;
    arrivals_[i] = t;
    recorded.push_back(i);
  }
  return recorded;
}

bool PoiArrivals::in_window(std::size_t i) const {
  return arrivals_.at(i) && targets_.at(i).in_window(*arrivals_[i]);
}

std::size_t PoiArrivals::reached_count() const {
  std::size_t n = 0;
  for (const auto& a : arrivals_) n += a ? 1 : 0;
  return n;
}

std::optional<std::size_t> PoiArrivals::next() const {
  std::size_t first = 0;
  for (std::size_t i = 0; i < arrivals_.size(); ++i) {
    if (arrivals_[i]) first = i + 1;
  }
  for (std::size_t i = first; i < arrivals_.size(); ++i) {
    if (!arrivals_[i]) return i;
  }
  return std::nullopt;
}

}  // namespace swarm::metrics
