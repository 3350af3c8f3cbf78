// Exact signed Euclidean distance field over the rolling window, kept up to
// date incrementally.
//
// Field values at voxel centres (the convention every test checks):
//   free voxel:     +(distance from its centre to the nearest occupied centre)
//   occupied voxel: -(distance from its centre to the nearest free centre)
// in metres, over the voxels inside the window only, saturated at
// +/- saturation_distance(): min(max_distance, window diagonal). Values below
// the saturation are exact; with no voxel of the other sign within it the
// value is the saturation, never infinity, so interpolation stays finite.
// Between centres the field is trilinear; its zero level lies on the faces
// between occupied and free voxels.
//
// Computation: the separable transform of Felzenszwalb & Huttenlocher (x
// lines, then y lines, then z lines), both signs in one pass per axis, with
// the intermediate results kept per voxel. An update recomputes only the
// lines whose input changed: x lines holding a voxel whose occupancy flipped,
// y lines holding a voxel whose x-pass result changed, z lines holding a voxel
// whose y-pass result changed. This is exact (it recomputes every line whose
// input differs), and its cost follows the extent of the change rather than
// the window. A dirty y or z line with no state change and at most a few
// changed inputs is patched instead of recomputed: decreased inputs fold
// their new terms into the stored result, and a grown input changes nothing
// if its old term was strictly above the result wherever it reached;
// otherwise the line is recomputed (same integers either way). Each patched
// pass keeps the inputs it last read (x_seen_by_y_, y_seen_by_z_) to find
// the changed ones. Moving the window changes the domain of every line along
// the moved axes, so those passes run in full on the next update.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "swarm/perception/distance_transform_1d.hpp"
#include "swarm/perception/window_geometry.hpp"

namespace swarm::perception {

// Interpolated distance and its gradient at a query point.
struct DistanceSample {
  double distance = 0.0;                               // signed distance [m]
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();  // d distance / d position [-]
  // False when the query was outside the interpolation box (the box spanned
  // by the window's voxel centres). The field is then evaluated at the
  // nearest point of the box, so along clamped axes it is constant and the
  // gradient's component is zero.
  bool in_window = true;
};

// Work done by one update (lines recomputed per pass).
struct EsdfUpdateStats {
  std::size_t flipped_voxels = 0;  // occupancy flips plus voxels that entered the window
  std::size_t x_lines = 0;
  std::size_t y_lines = 0;
  std::size_t z_lines = 0;
};

class Esdf {
 public:
  // Every voxel starts with occupancy `initial_occupied` and a consistent
  // field. max_distance_m <= 0 means no saturation below the window diagonal.
  Esdf(const WindowGeometry& geometry, bool initial_occupied, double max_distance_m = 0.0);

  const WindowGeometry& geometry() const { return geometry_; }
  // Largest magnitude of the field [m] (see the header comment).
  float saturation_distance() const { return saturation_distance_; }

  bool occupied(std::size_t index) const { return (cell_[index] & kOccupiedBit) != 0; }
  // Sets the occupancy the field is computed from; takes effect at update().
  void set_occupied(std::size_t index, bool occupied);
  // Moves the window; voxels entering it get occupancy `entering_occupied`.
  void shift_to(const Eigen::Vector3i& new_origin, bool entering_occupied);

  // Brings the field up to date with all occupancy changes since the last call.
  EsdfUpdateStats update();
  // Recomputes every line (the from-scratch reference path).
  EsdfUpdateStats rebuild();
  // True when set_occupied/shift_to changed something update() has not seen.
  bool pending() const { return !forced_.empty() || full_x_ || full_y_ || full_z_; }

  // Field value at a voxel centre [m].
  float voxel_distance(std::size_t index) const { return sdf_[index]; }

  // Trilinear interpolation of the field (see DistanceSample for outside the window).
  double distance(const Eigen::Vector3d& p) const;
  DistanceSample distance_and_gradient(const Eigen::Vector3d& p) const;

 private:
  static constexpr std::uint8_t kOccupiedBit = 0x1;
  // Set on voxels whose occupancy flipped or that entered the window: their
  // pass results must propagate even when the number stored is unchanged
  // (it then means the other sign, or it was left by a voxel that left).
  static constexpr std::uint8_t kForcedBit = 0x2;

  std::size_t x_line_of(std::size_t index) const;
  // Marks a voxel forced and its x line dirty.
  void force(std::size_t index);
  // Marks a voxel forced only; false if it already was.
  bool mark_forced(std::size_t index);
  void run_x_pass(EsdfUpdateStats& stats);
  void run_y_pass(EsdfUpdateStats& stats);
  void run_z_pass(EsdfUpdateStats& stats);
  // Both signed envelopes of one line; reads line_occupied_ / line_values_.
  void signed_envelope(int n);
  // Drops line_result_ values above max_squared_cells_.
  void saturate(int n);
  enum class PatchedPass { kY, kZ };
  // Brings a y or z line without state changes up to date from its previous
  // output and the previous-pass values that changed (line_previous_ ->
  // line_values_); false (nothing written) when more than max_changes
  // changed or a grown input may have been a minimiser, so the line must be
  // recomputed.
  bool patch_line(int n, int max_changes, PatchedPass pass);
  // Writes a decreased line_result_[i] to y_pass_ and marks its z line dirty.
  void store_y_result(int i);
  // Writes line_result_[i] to z_pass_ and the field.
  void store_z_result(int i);

  struct Corner {
    std::size_t index[8];
    double t[3];
    bool clamped[3];
  };
  Corner locate(const Eigen::Vector3d& p) const;

  WindowGeometry geometry_;
  float saturation_distance_;
  // Largest squared distance (cells) kept; larger values become infinite.
  std::int32_t max_squared_cells_;
  std::vector<std::uint8_t> cell_;    // kOccupiedBit | kForcedBit
  std::vector<std::int32_t> x_pass_;  // squared cells, sign given by the voxel's occupancy
  // The x-pass values the y pass last read (equal to x_pass_ outside dirty y lines).
  std::vector<std::int32_t> x_seen_by_y_;
  std::vector<std::int32_t> y_pass_;
  // The y-pass values the z pass last read (equal to y_pass_ outside dirty
  // z lines), and the z-pass result: squared cells, infinite when saturated.
  std::vector<std::int32_t> y_seen_by_z_;
  std::vector<std::int32_t> z_pass_;
  // Field magnitude [m] of each squared distance up to max_tabulated_squared_.
  std::vector<float> magnitude_of_squared_;
  std::int32_t max_tabulated_squared_ = 0;
  std::vector<float> sdf_;
  std::vector<std::uint8_t> dirty_x_;  // per x line, index ry * nz + rz
  // Per x line: occupied voxels now, and whether the line was uniform (all
  // free or all occupied, so every x-pass value infinite) when last computed.
  // A line uniform then and now needs only its entering voxels written after
  // an x move, which is most lines in open space.
  std::vector<std::uint16_t> x_line_occupied_;
  std::vector<std::uint8_t> x_line_uniform_;
  int shifts_since_update_ = 0;
  int x_entering_begin_ = 0;           // window-local x range of the voxels that entered
  int x_entering_end_ = 0;             // with the last shift (exclusive)
  std::vector<std::uint8_t> dirty_y_;  // per y line, index rx * nz + rz
  std::vector<std::uint8_t> dirty_z_;  // per z line, index rx * ny + ry
  std::vector<std::uint32_t> forced_;
  bool full_x_ = false;
  bool full_y_ = false;
  bool full_z_ = false;

  // Scratch for one line.
  LowerEnvelope envelope_;
  std::vector<std::uint8_t> line_occupied_;
  std::vector<std::int32_t> line_values_;
  std::vector<std::int32_t> line_previous_;
  std::vector<std::int32_t> line_result_;
  std::vector<std::size_t> line_index_;
};

}  // namespace swarm::perception
