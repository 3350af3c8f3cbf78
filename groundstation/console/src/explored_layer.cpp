#include "swarm/console/explored_layer.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::console {

namespace {

// A column on the page: ix, iy, then its band's lowest and highest layer
// (the page reads the flat array four numbers at a time).
void append_column(nlohmann::json& out, const ColumnKey& key, const Band& band) {
  out.push_back(key.ix);
  out.push_back(key.iy);
  out.push_back(band.lo);
  out.push_back(band.hi);
}

}  // namespace

Columns project_columns(const std::vector<Eigen::Vector3i>& occupied_leaves, double leaf_m,
                        double min_z_m, double max_z_m) {
  Columns out;
  for (const Eigen::Vector3i& leaf : occupied_leaves) {
    const double centre_z = (leaf.z() + 0.5) * leaf_m;
    if (centre_z < min_z_m || centre_z > max_z_m) continue;
    const auto [it, added] =
        out.try_emplace(ColumnKey{leaf.x(), leaf.y()}, Band{leaf.z(), leaf.z()});
    if (!added) {
      it->second.lo = std::min(it->second.lo, leaf.z());
      it->second.hi = std::max(it->second.hi, leaf.z());
    }
  }
  return out;
}

ColumnDiff diff_columns(const Columns& from, const Columns& to, std::size_t max_changes) {
  // The clears first: applied in this order, the drawn columns never
  // outnumber the larger of `from` and `to`, whatever the budget cuts off.
  ColumnDiff d;
  auto room = [&] { return d.set.size() + d.clear.size() < max_changes; };
  for (const auto& [key, band] : from) {
    if (to.count(key)) continue;
    if (room()) {
      d.clear.push_back(key);
    } else {
      ++d.pending;
    }
  }
  for (const auto& [key, band] : to) {
    const auto it = from.find(key);
    if (it != from.end() && it->second == band) continue;
    if (room()) {
      d.set.emplace_back(key, band);
    } else {
      ++d.pending;
    }
  }
  return d;
}

void apply_diff(Columns& columns, const ColumnDiff& diff) {
  for (const ColumnKey& key : diff.clear) columns.erase(key);
  for (const auto& [key, band] : diff.set) columns[key] = band;
}

ExploredLayer::ExploredLayer(const ExploredLayerParams& params, std::set<std::uint16_t> uav_ids,
                             const exploredmap::ExploredMapParams& map,
                             const groundstation::LiveMapParams& live, std::string note)
    : params_(params),
      leaf_m_(map.resolution_m),
      map_(std::move(uav_ids), map, live),
      note_(std::move(note)) {
  params_.validate();
  if (!(std::isfinite(leaf_m_) && leaf_m_ > 0.0)) {
    throw ConfigError("explored layer: the explored map's leaf edge must be a finite number > 0");
  }
}

groundstation::FuseResult ExploredLayer::fuse(const mapshare::MapUpdate& update) {
  return map_.fuse(update);
}

void ExploredLayer::project() {
  Columns all = project_columns(map_.occupied_leaves(), leaf_m_, params_.min_z_m, params_.max_z_m);
  const auto max_cells = static_cast<std::size_t>(params_.max_cells);
  if (all.size() <= max_cells) {
    target_ = std::move(all);
    not_drawn_ = 0;
    return;
  }
  // Beyond the cap the columns drawn already keep their place (the page's
  // map does not flicker), then new ones in column order fill the rest.
  Columns kept;
  for (const auto& [key, band] : all) {
    if (kept.size() < max_cells && drawn_.count(key)) kept.emplace(key, band);
  }
  for (const auto& [key, band] : all) {
    if (kept.size() >= max_cells) break;
    kept.emplace(key, band);  // keeps an entry already there
  }
  not_drawn_ = all.size() - kept.size();
  target_ = std::move(kept);
}

nlohmann::json ExploredLayer::counts() const {
  return {{"count", drawn_.size()},
          {"pending", pending_},
          {"not_drawn", not_drawn_},
          {"updates_fused", map_.stats().updates_fused},
          {"updates_rejected", map_.stats().rejected_total()},
          {"leaves", map_.leaf_count()}};
}

ExploredLayer::Rendered ExploredLayer::update(double now_s) {
  const std::uint64_t fused = map_.stats().updates_fused;
  const bool due = !last_projection_s_ || now_s - *last_projection_s_ >= params_.period_s;
  bool diff_due = pending_ > 0;
  if (fused != fused_at_projection_ && due) {
    project();
    last_projection_s_ = now_s;
    fused_at_projection_ = fused;
    diff_due = true;
  }
  ColumnDiff d;
  if (diff_due) {
    d = diff_columns(drawn_, target_, static_cast<std::size_t>(params_.max_cells_per_push));
    apply_diff(drawn_, d);
    pending_ = d.pending;
    if (!d.set.empty() || !d.clear.empty()) cells_stale_ = true;
  }
  if (cells_stale_) {
    cells_ = nlohmann::json::array();
    for (const auto& [key, band] : drawn_) append_column(cells_, key, band);
    cells_stale_ = false;
  }
  nlohmann::json set = nlohmann::json::array();
  for (const auto& [key, band] : d.set) append_column(set, key, band);
  nlohmann::json clear = nlohmann::json::array();
  for (const ColumnKey& key : d.clear) {
    clear.push_back(key.ix);
    clear.push_back(key.iy);
  }
  const nlohmann::json layer_counts = counts();
  Rendered r{layer_counts, layer_counts};
  r.full["label"] = kExploredLabel;
  r.full["note"] = note_.empty() ? nlohmann::json(nullptr) : nlohmann::json(note_);
  r.full["leaf_m"] = leaf_m_;
  r.full["min_z_m"] = params_.min_z_m;
  r.full["max_z_m"] = params_.max_z_m;
  r.full["cells"] = cells_;
  r.delta["set"] = std::move(set);
  r.delta["clear"] = std::move(clear);
  return r;
}

}  // namespace swarm::console
