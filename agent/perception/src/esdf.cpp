#include "swarm/perception/esdf.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::perception {

namespace {

// Most changed y-pass values a z line is patched for rather than recomputed
// (measured on the benchmark flight: patching costs about a fifth of a
// recomputation per change).
constexpr int kMaxPatchedChanges = 4;
// The same for the x-pass values of a y line (measured on the benchmark
// flight; a y line is 2.5 times longer than a z line).
constexpr int kMaxPatchedYChanges = 8;

double window_diagonal(const WindowGeometry& geometry) {
  return geometry.size().cast<double>().norm() * geometry.resolution();
}

bool saturates(double max_distance_m, const WindowGeometry& geometry) {
  return max_distance_m > 0.0 && max_distance_m < window_diagonal(geometry);
}

}  // namespace

Esdf::Esdf(const WindowGeometry& geometry, bool initial_occupied, double max_distance_m)
    : geometry_(geometry),
      saturation_distance_(static_cast<float>(
          saturates(max_distance_m, geometry) ? max_distance_m : window_diagonal(geometry))),
      max_squared_cells_(saturates(max_distance_m, geometry)
                             ? static_cast<std::int32_t>(
                                   std::floor(max_distance_m * geometry.inverse_resolution() *
                                              max_distance_m * geometry.inverse_resolution()))
                             : kInfiniteSquaredDistance - 1),
      cell_(geometry.voxel_count(), initial_occupied ? kOccupiedBit : 0),
      x_pass_(geometry.voxel_count(), kInfiniteSquaredDistance),
      x_seen_by_y_(geometry.voxel_count(), kInfiniteSquaredDistance),
      y_pass_(geometry.voxel_count(), kInfiniteSquaredDistance),
      y_seen_by_z_(geometry.voxel_count(), kInfiniteSquaredDistance),
      z_pass_(geometry.voxel_count(), kInfiniteSquaredDistance),
      sdf_(geometry.voxel_count(), initial_occupied ? -saturation_distance_ : saturation_distance_),
      dirty_x_(static_cast<std::size_t>(geometry.size().y()) * geometry.size().z(), 0),
      x_line_occupied_(dirty_x_.size(),
                       static_cast<std::uint16_t>(initial_occupied ? geometry.size().x() : 0)),
      x_line_uniform_(dirty_x_.size(), 1),
      dirty_y_(static_cast<std::size_t>(geometry.size().x()) * geometry.size().z(), 0),
      dirty_z_(static_cast<std::size_t>(geometry.size().x()) * geometry.size().y(), 0),
      envelope_(geometry.size().maxCoeff()) {
  const auto n = static_cast<std::size_t>(geometry.size().maxCoeff());
  line_occupied_.resize(n);
  line_values_.resize(n);
  line_previous_.resize(n);
  line_result_.resize(n);
  line_index_.resize(n);
  // Every finite field value is the squared distance between two voxel
  // centres of the window, at most the squared diagonal in cells, and at
  // most max_squared_cells_; the table holds the stored magnitude of each
  // (the same float expression the field has always been computed with).
  const Eigen::Vector3i steps = geometry.size() - Eigen::Vector3i::Ones();
  const std::int64_t diagonal_squared = static_cast<std::int64_t>(steps.x()) * steps.x() +
                                        static_cast<std::int64_t>(steps.y()) * steps.y() +
                                        static_cast<std::int64_t>(steps.z()) * steps.z();
  max_tabulated_squared_ =
      static_cast<std::int32_t>(std::min<std::int64_t>(diagonal_squared, max_squared_cells_));
  const float resolution = static_cast<float>(geometry.resolution());
  magnitude_of_squared_.resize(static_cast<std::size_t>(max_tabulated_squared_) + 1);
  for (std::int32_t squared = 0; squared <= max_tabulated_squared_; ++squared) {
    magnitude_of_squared_[static_cast<std::size_t>(squared)] =
        std::sqrt(static_cast<float>(squared)) * resolution;
  }
}

std::size_t Esdf::x_line_of(std::size_t index) const {
  // Storage index = rx * (ny * nz) + (ry * nz + rz): the remainder is the
  // index of the voxel's x line.
  const auto plane = static_cast<std::uint32_t>(geometry_.size().y() * geometry_.size().z());
  return static_cast<std::uint32_t>(index) % plane;
}

void Esdf::force(std::size_t index) {
  if (!mark_forced(index)) return;
  dirty_x_[x_line_of(index)] = 1;
}

bool Esdf::mark_forced(std::size_t index) {
  if (cell_[index] & kForcedBit) return false;
  cell_[index] |= kForcedBit;
  forced_.push_back(static_cast<std::uint32_t>(index));
  return true;
}

void Esdf::set_occupied(std::size_t index, bool occupied) {
  if (this->occupied(index) == occupied) return;
  cell_[index] ^= kOccupiedBit;
  x_line_occupied_[x_line_of(index)] += occupied ? 1 : -1;
  force(index);
}

void Esdf::shift_to(const Eigen::Vector3i& new_origin, bool entering_occupied) {
  const Eigen::Vector3i old_origin = geometry_.origin();
  const Eigen::Vector3i delta = new_origin - old_origin;
  if (delta.isZero()) return;
  geometry_.for_each_entering(old_origin, new_origin, [&](std::size_t index) {
    if (occupied(index) != entering_occupied) {
      cell_[index] ^= kOccupiedBit;
      x_line_occupied_[x_line_of(index)] += entering_occupied ? 1 : -1;
    }
    mark_forced(index);
  });
  geometry_.set_origin(new_origin);
  ++shifts_since_update_;
  const int nx = geometry_.size().x();
  if (delta.x() == 0) {
    x_entering_begin_ = x_entering_end_ = 0;
  } else if (delta.x() > 0) {
    x_entering_begin_ = std::max(0, nx - delta.x());
    x_entering_end_ = nx;
  } else {
    x_entering_begin_ = 0;
    x_entering_end_ = std::min(nx, -delta.x());
  }
  full_x_ = full_x_ || delta.x() != 0;
  full_y_ = full_y_ || delta.y() != 0;
  full_z_ = full_z_ || delta.z() != 0;
  if (full_x_) return;  // every x line is recomputed anyway
  // Without an x move the entering voxels fill whole x lines: those of the
  // entering y and z slabs.
  const Eigen::Vector3i& size = geometry_.size();
  for (int ly = 0; ly < size.y(); ++ly) {
    const int gy = new_origin.y() + ly;
    const bool y_held = gy >= old_origin.y() && gy < old_origin.y() + size.y();
    for (int lz = 0; lz < size.z(); ++lz) {
      const int gz = new_origin.z() + lz;
      if (y_held && gz >= old_origin.z() && gz < old_origin.z() + size.z()) continue;
      dirty_x_[static_cast<std::size_t>(geometry_.ring(1, ly)) * size.z() + geometry_.ring(2, lz)] =
          1;
    }
  }
}

EsdfUpdateStats Esdf::update() {
  EsdfUpdateStats stats;
  stats.flipped_voxels = forced_.size();
  run_x_pass(stats);
  run_y_pass(stats);
  run_z_pass(stats);
  for (const std::uint32_t index : forced_) cell_[index] &= static_cast<std::uint8_t>(~kForcedBit);
  forced_.clear();
  full_x_ = full_y_ = full_z_ = false;
  shifts_since_update_ = 0;
  return stats;
}

EsdfUpdateStats Esdf::rebuild() {
  // Every line of every pass is recomputed from its up-to-date input, so no
  // change tracking is needed.
  full_x_ = full_y_ = full_z_ = true;
  return update();
}

void Esdf::signed_envelope(int n) {
  // Positive field at a free voxel: the nearest occupied voxel of the line
  // (previous-pass value 0) or a free voxel's previous-pass value plus the
  // squared offset. Negative field at an occupied voxel: the same with the
  // roles swapped. The zero-valued sites of the other sign reduce to the
  // squared distance to the nearest other-sign voxel of the line (two cheap
  // sweeps), so each envelope holds only same-sign sites with finite values
  // and is folded into that distance at the same-sign voxels only.
  opposite_state_squared_distance(line_occupied_.data(), n, line_result_.data());
  envelope_.fold_min_same_state(line_values_.data(), line_occupied_.data(), 0, n,
                                line_result_.data());
  envelope_.fold_min_same_state(line_values_.data(), line_occupied_.data(), 1, n,
                                line_result_.data());
}

void Esdf::saturate(int n) {
  for (int i = 0; i < n; ++i) {
    if (line_result_[i] > max_squared_cells_) line_result_[i] = kInfiniteSquaredDistance;
  }
}

void Esdf::run_x_pass(EsdfUpdateStats& stats) {
  const Eigen::Vector3i& size = geometry_.size();
  const int nx = size.x();
  const std::size_t nz = size.z();
  for (int ry = 0; ry < size.y(); ++ry) {
    for (int rz = 0; rz < size.z(); ++rz) {
      const std::size_t line = ry * nz + rz;
      std::uint8_t& dirty = dirty_x_[line];
      if (!full_x_ && !dirty) continue;
      const int occupied_count = x_line_occupied_[line];
      const bool uniform = occupied_count == 0 || occupied_count == nx;
      if (!dirty && x_line_uniform_[line] && uniform && shifts_since_update_ == 1) {
        // Moved along x only: every value stays infinite, the voxels that
        // entered (forced) still need it written and propagated.
        for (int lx = x_entering_begin_; lx < x_entering_end_; ++lx) {
          const int rx = geometry_.ring(0, lx);
          x_pass_[geometry_.linear(rx, ry, rz)] = kInfiniteSquaredDistance;
          dirty_y_[static_cast<std::size_t>(rx) * nz + rz] = 1;
        }
        continue;
      }
      dirty = 0;
      x_line_uniform_[line] = uniform ? 1 : 0;
      ++stats.x_lines;
      for (int lx = 0; lx < nx; ++lx) {
        const std::size_t index = geometry_.linear(geometry_.ring(0, lx), ry, rz);
        line_index_[lx] = index;
        line_occupied_[lx] = cell_[index] & kOccupiedBit;
      }
      opposite_state_squared_distance(line_occupied_.data(), nx, line_result_.data());
      saturate(nx);
      for (int lx = 0; lx < nx; ++lx) {
        const std::size_t index = line_index_[lx];
        if (line_result_[lx] != x_pass_[index] || (cell_[index] & kForcedBit)) {
          x_pass_[index] = line_result_[lx];
          dirty_y_[static_cast<std::size_t>(geometry_.ring(0, lx)) * nz + rz] = 1;
        }
      }
    }
  }
}

void Esdf::run_y_pass(EsdfUpdateStats& stats) {
  const Eigen::Vector3i& size = geometry_.size();
  const int ny = size.y();
  const std::size_t nz = size.z();
  // Local pointers: the byte stores below may alias any object, so member
  // vectors would be reloaded on every voxel.
  std::uint8_t* const cell = cell_.data();
  const std::int32_t* const x_pass = x_pass_.data();
  std::int32_t* const x_seen = x_seen_by_y_.data();
  std::int32_t* const y_pass = y_pass_.data();
  std::uint8_t* const dirty_z = dirty_z_.data();
  std::size_t* const line_index = line_index_.data();
  std::uint8_t* const line_occupied = line_occupied_.data();
  std::int32_t* const line_values = line_values_.data();
  std::int32_t* const line_previous = line_previous_.data();
  std::int32_t* const line_result = line_result_.data();
  const int ring_start = geometry_.ring(1, 0);
  for (int rx = 0; rx < size.x(); ++rx) {
    for (int rz = 0; rz < size.z(); ++rz) {
      std::uint8_t& dirty = dirty_y_[rx * nz + rz];
      if (!full_y_ && !dirty) continue;
      dirty = 0;
      ++stats.y_lines;
      std::uint8_t forced = full_y_ ? kForcedBit : 0;
      // Storage index of (rx, ring(1, ly), rz), stepped along the ring.
      int ry = ring_start;
      std::size_t index = geometry_.linear(rx, ry, rz);
      for (int ly = 0; ly < ny; ++ly) {
        const std::uint8_t c = cell[index];
        line_index[ly] = index;
        line_occupied[ly] = c & kOccupiedBit;
        line_values[ly] = x_pass[index];
        line_previous[ly] = x_seen[index];
        line_result[ly] = y_pass[index];
        forced |= c;
        index += nz;
        if (++ry == ny) {
          ry = 0;
          index -= ny * nz;
        }
      }
      if ((forced & kForcedBit) || !patch_line(ny, kMaxPatchedYChanges, PatchedPass::kY)) {
        signed_envelope(ny);
        saturate(ny);
        for (int ly = 0; ly < ny; ++ly) {
          const std::size_t i = line_index[ly];
          if (line_result[ly] != y_pass[i] || (cell[i] & kForcedBit)) {
            y_pass[i] = line_result[ly];
            dirty_z[i / nz] = 1;
          }
        }
      }
      for (int ly = 0; ly < ny; ++ly) x_seen[line_index[ly]] = line_values[ly];
    }
  }
}

void Esdf::run_z_pass(EsdfUpdateStats& stats) {
  const Eigen::Vector3i& size = geometry_.size();
  const int nz = size.z();
  // Local pointers, as in run_y_pass.
  const std::uint8_t* const cell = cell_.data();
  const std::int32_t* const y_pass = y_pass_.data();
  std::int32_t* const y_seen = y_seen_by_z_.data();
  const std::int32_t* const z_pass = z_pass_.data();
  std::size_t* const line_index = line_index_.data();
  std::uint8_t* const line_occupied = line_occupied_.data();
  std::int32_t* const line_values = line_values_.data();
  std::int32_t* const line_previous = line_previous_.data();
  std::int32_t* const line_result = line_result_.data();
  const int ring_start = geometry_.ring(2, 0);
  for (int rx = 0; rx < size.x(); ++rx) {
    for (int ry = 0; ry < size.y(); ++ry) {
      std::uint8_t& dirty = dirty_z_[static_cast<std::size_t>(rx) * size.y() + ry];
      if (!full_z_ && !dirty) continue;
      dirty = 0;
      ++stats.z_lines;
      const std::size_t base = geometry_.linear(rx, ry, 0);
      std::uint8_t forced = full_z_ ? kForcedBit : 0;
      int rz = ring_start;
      for (int lz = 0; lz < nz; ++lz) {
        const std::size_t index = base + rz;
        const std::uint8_t c = cell[index];
        line_index[lz] = index;
        line_occupied[lz] = c & kOccupiedBit;
        line_values[lz] = y_pass[index];
        line_previous[lz] = y_seen[index];
        line_result[lz] = z_pass[index];
        forced |= c;
        if (++rz == nz) rz = 0;
      }
      if ((forced & kForcedBit) || !patch_line(nz, kMaxPatchedChanges, PatchedPass::kZ)) {
        signed_envelope(nz);
        saturate(nz);
        for (int lz = 0; lz < nz; ++lz) store_z_result(lz);
      }
      std::copy(y_pass + base, y_pass + base + nz, y_seen + base);
    }
  }
}

bool Esdf::patch_line(int n, int max_changes, PatchedPass pass) {
  // No voxel of the line changed state, so every output is the previous
  // output (line_result_) with the changed inputs' terms replaced; squared
  // terms above max_squared_cells_ never matter (they saturate). The y and z
  // passes compute the same transform of their inputs, so this holds for both.
  const std::int64_t max_term = max_squared_cells_;
  int changed = 0;
  for (int j = 0; j < n; ++j) changed += line_values_[j] != line_previous_[j] ? 1 : 0;
  // Each change costs up to a pass over its reach on both sides: beyond a few
  // the envelope recomputation is cheaper.
  if (changed > max_changes) return false;
  // An input that grew (or vanished) changes nothing if its old term was
  // strictly above the output at every voxel of its state within reach:
  // it was nowhere a minimiser (ties count as minimisers).
  for (int j = 0; j < n; ++j) {
    const std::int32_t old_value = line_previous_[j];
    if (line_values_[j] <= old_value) continue;
    const std::uint8_t state = line_occupied_[j];
    for (int d = 0; old_value + static_cast<std::int64_t>(d) * d <= max_term; ++d) {
      const std::int64_t term = old_value + static_cast<std::int64_t>(d) * d;
      if (j - d < 0 && j + d >= n) break;
      if (j - d >= 0 && line_occupied_[j - d] == state && term <= line_result_[j - d]) {
        return false;
      }
      if (j + d < n && line_occupied_[j + d] == state && term <= line_result_[j + d]) {
        return false;
      }
    }
  }
  // The remaining changes are decreases: each output is the minimum of the
  // old one and the decreased inputs' new terms.
  for (int j = 0; j < n; ++j) {
    const std::int32_t value = line_values_[j];
    if (value >= line_previous_[j]) continue;
    const std::uint8_t state = line_occupied_[j];
    for (int d = 0; value + static_cast<std::int64_t>(d) * d <= max_term; ++d) {
      const auto term = static_cast<std::int32_t>(value + d * d);
      if (j - d < 0 && j + d >= n) break;
      for (const int i : {j - d, j + d}) {
        if (i < 0 || i >= n || line_occupied_[i] != state || term >= line_result_[i]) continue;
        line_result_[i] = term;
        if (pass == PatchedPass::kZ) {
          store_z_result(i);
        } else {
          store_y_result(i);
        }
      }
    }
  }
  return true;
}

void Esdf::store_y_result(int i) {
  // Only decreased values are stored here, so the value changed and its z
  // line must follow.
  const std::size_t index = line_index_[i];
  y_pass_[index] = line_result_[i];
  dirty_z_[index / static_cast<std::size_t>(geometry_.size().z())] = 1;
}

void Esdf::store_z_result(int i) {
  const std::int32_t squared = line_result_[i];
  const std::size_t index = line_index_[i];
  z_pass_[index] = squared;
  const float magnitude = squared <= max_tabulated_squared_
                              ? magnitude_of_squared_[static_cast<std::size_t>(squared)]
                              : saturation_distance_;
  sdf_[index] = line_occupied_[i] ? -magnitude : magnitude;
}

Esdf::Corner Esdf::locate(const Eigen::Vector3d& p) const {
  Corner c;
  int ring0[3];
  int ring1[3];
  for (int axis = 0; axis < 3; ++axis) {
    const int n = geometry_.size()[axis];
    // Window-local continuous coordinate with voxel centres at integers.
    double q = p[axis] * geometry_.inverse_resolution() - geometry_.origin()[axis] - 0.5;
    c.clamped[axis] = false;
    if (!(q >= 0.0)) {  // also catches NaN
      q = 0.0;
      c.clamped[axis] = true;
    } else if (q > n - 1) {
      q = n - 1;
      c.clamped[axis] = true;
    }
    const int base = std::min(static_cast<int>(q), n - 2);
    c.t[axis] = q - base;
    ring0[axis] = geometry_.ring(axis, base);
    ring1[axis] = ring0[axis] + 1 == n ? 0 : ring0[axis] + 1;
  }
  for (int corner = 0; corner < 8; ++corner) {
    c.index[corner] =
        geometry_.linear((corner & 4) ? ring1[0] : ring0[0], (corner & 2) ? ring1[1] : ring0[1],
                         (corner & 1) ? ring1[2] : ring0[2]);
  }
  return c;
}

double Esdf::distance(const Eigen::Vector3d& p) const {
  const Corner c = locate(p);
  double v[8];
  for (int corner = 0; corner < 8; ++corner) v[corner] = sdf_[c.index[corner]];
  const double tx = c.t[0], ty = c.t[1], tz = c.t[2];
  const double v00 = v[0] + (v[1] - v[0]) * tz;  // x0 y0
  const double v01 = v[2] + (v[3] - v[2]) * tz;  // x0 y1
  const double v10 = v[4] + (v[5] - v[4]) * tz;  // x1 y0
  const double v11 = v[6] + (v[7] - v[6]) * tz;  // x1 y1
  const double v0 = v00 + (v01 - v00) * ty;
  const double v1 = v10 + (v11 - v10) * ty;
  return v0 + (v1 - v0) * tx;
}

DistanceSample Esdf::distance_and_gradient(const Eigen::Vector3d& p) const {
  const Corner c = locate(p);
  double v[8];
  for (int corner = 0; corner < 8; ++corner) v[corner] = sdf_[c.index[corner]];
  const double tx = c.t[0], ty = c.t[1], tz = c.t[2];
  const double v00 = v[0] + (v[1] - v[0]) * tz;
  const double v01 = v[2] + (v[3] - v[2]) * tz;
  const double v10 = v[4] + (v[5] - v[4]) * tz;
  const double v11 = v[6] + (v[7] - v[6]) * tz;
  const double v0 = v00 + (v01 - v00) * ty;
  const double v1 = v10 + (v11 - v10) * ty;
  DistanceSample s;
  s.distance = v0 + (v1 - v0) * tx;
  // Partial derivatives of the trilinear interpolant, per cell then per metre.
  const double d_dx = v1 - v0;
  const double d_dy = (1.0 - tx) * (v01 - v00) + tx * (v11 - v10);
  const double d00 = v[1] - v[0], d01 = v[3] - v[2], d10 = v[5] - v[4], d11 = v[7] - v[6];
  const double d_dz =
      (1.0 - tx) * ((1.0 - ty) * d00 + ty * d01) + tx * ((1.0 - ty) * d10 + ty * d11);
  const double inv_res = geometry_.inverse_resolution();
  s.gradient =
      Eigen::Vector3d(c.clamped[0] ? 0.0 : d_dx * inv_res, c.clamped[1] ? 0.0 : d_dy * inv_res,
                      c.clamped[2] ? 0.0 : d_dz * inv_res);
  s.in_window = !(c.clamped[0] || c.clamped[1] || c.clamped[2]);
  return s;
}

}  // namespace swarm::perception
