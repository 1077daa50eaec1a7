#pragma once
// Representative elementary volume (the paper's section V): split the flow into square (3D:
// cubic) cells of side W, take the standard deviation of a quantity over the grains of every
// cell holding at least two, and average over cells and frames: <sigma>(W). W0 is the width at
// which the curve reaches a threshold fraction of its value at the largest width.
//
// Cells are taken in the box's own (fractional) coordinates, so in a Lees-Edwards box they are
// parallelograms with the tilt; a cell's side along edge k is measured as the fraction of the
// edge times its length L_k (Lx, Ly, Lz). Two readings of "cells of size W":
//   Exact (the paper's words, the default): cells of side exactly W from the box's lower
//     corner; the strip of width L - floor(L/W) W left at the upper edge is dropped, or kept
//     as partial cells;
//   Tiled: n = max(1, round(L/W)) cells of side L/n per edge (whole box, sides near W: at
//     W = 40 d in a 100 d box they are 50 d or 33 d, and the curve steps where n changes).
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "kin/box.hpp"
#include "kin/frame.hpp"

namespace kin {

enum class RevCells { Exact, Tiled };

struct RevOptions {
  int ddof = 0;                      // a cell's sum of squares over n - ddof (0 or 1)
  RevCells cells = RevCells::Exact;  // how cells of size W are laid
  bool keep_partial = false;         // Exact: keep the remainder strip as partial cells
};

struct RevCurve {
  std::vector<double> widths;       // requested W
  std::vector<double> sigma_sum;    // sum over cells (and frames) of the cell's sigma
  std::vector<std::int64_t> cells;  // how many cells that is
  // The cell sides along a, b and c (c: 0 in 2D), averaged over the frames: W for exact
  // cells, L/n tiled (L can change from frame to frame).
  std::vector<double> cell_x, cell_y, cell_z;
  std::int64_t frames = 0;
  std::int64_t values = 0, nan_values = 0;

  double mean_sigma(std::size_t k) const;
  // Adds another run's sums (same widths): frames split across runs merge to the same curve
  // up to the order of the additions (1e-15 relative); the cell sides' means weighted by frames.
  void merge(const RevCurve& other);
};

class RevAccumulator {
 public:
  RevAccumulator(std::vector<double> widths, RevOptions options = {});
  // One frame's column (real or integer), over x, y and, in 3D, z: NaN values are skipped and
  // counted. Widths are done in parallel, each in a fixed order: the sums do not depend on the
  // thread count.
  void add(const Frame& frame, std::string_view column);
  // The same from arrays (z empty in 2D); positions are wrapped into the box here.
  void add(const Box& box, int dim, std::span<const double> x, std::span<const double> y, std::span<const double> z,
           std::span<const double> values);
  const RevCurve& curve() const { return curve_; }
  const RevOptions& options() const { return options_; }

 private:
  RevCurve curve_;
  RevOptions options_;
  std::vector<double> s_[3], v_;
};

// The smallest W at which <sigma> reaches threshold * <sigma>(W_max), interpolated linearly
// between widths; nullopt if it never does (or the curve is empty).
std::optional<double> rev_size(const std::vector<double>& widths, const std::vector<double>& mean_sigma,
                               double threshold);

}  // namespace kin
