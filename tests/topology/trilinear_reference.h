#pragma once
// The reference the topology tests compare meshers against: the topology of
// the isosurface of the trilinear interpolant of a block of samples, found
// without any case table for the coarse cells.
//
// How. Every cell of the block is cut into m x m x m sub-cells (m = 4 to
// start with, evenly spaced up to a small fixed jitter) and the cell's
// trilinear interpolant is evaluated at the sub-samples (one fine grid for the
// whole block, so neighbouring cells share the sub-samples of their common
// face); the fine volume is meshed with classic `mc` and measured with
// measure_mesh(): components, Euler characteristic, boundary loops (the
// surface is open where it meets the block's outer faces).
//
// What it guarantees. A trilinear function restricted to a sub-cell is again
// trilinear, so each sub-cell's piece of the surface is the isosurface of the
// trilinear interpolant of its eight sub-samples (the sub-grid need not be
// uniform), and the question is only
// whether mc meshes every sub-cell with the topology of that interpolant.
//  - A sub-cell whose sign pattern has no ambiguous face (inside corners on
//    one diagonal, outside on the other) and is not Chernyaev's case 4 (two
//    corners of one side at the ends of a body diagonal, six of the other) is
//    one of the configurations 0, 1, 2, 5, 8, 9, 11, 14 or a complement: its
//    interpolant's surface is one disk per boundary cycle whatever the
//    magnitudes, which is what the mc table emits.
//  - mc cuts off the inside corners of an ambiguous face. A sub-face where
//    the asymptotic decider (the saddle of its bilinear, Nielson & Hamann
//    1991) agrees is meshed right; if every ambiguous sub-face has the
//    opposite outcome, mc is run on -f instead (same surface, corners joined).
//  - Inside a sub-cell two inside (or outside) patches of its boundary can
//    only meet at an interior critical point of f (Morse theory; a trilinear
//    function has no interior extrema). An ambiguous sub-cell that contains
//    no interior critical point of its cell's trilinear therefore has no
//    tunnel, and one disk per boundary cycle is right.
// If every ambiguous sub-cell passes these checks, each sub-cell's mesh is
// homeomorphic to its piece of the true surface with the same arcs on its
// faces, the pieces glue the same way, and the fine mesh is homeomorphic to
// the isosurface of the (piecewise) trilinear interpolant of the block: its
// components, Euler characteristic and boundary loops are exact. This uses
// only the signs of the sub-samples, the signs of the sub-face saddles and
// the positions of the interior critical points, all computed in double from
// f itself (mc gets the sub-samples as float with the same signs); rounding
// can only matter where a critical value lies within ~1e-15 of iso, and
// blocks with a critical value within `min_critical_gap` are refused. Such a
// result is `certified`. Certification does not depend on the resolution;
// the resolution only sets how often it succeeds at the first attempt.
//
// Refinement and skip rule. An attempt fails at the sub-cells where a
// critical point of f (a face saddle or an interior saddle) has its value
// within about |f''| h^2 of iso (h the sub-cell size), or where the surface
// is tangent to a sub-grid plane at a saddle-shaped point with the decider's
// outcome differing from that of most other ambiguous sub-faces. The next
// attempt cuts the rows, columns and layers through the failing sub-cells in
// four and moves the sub-grid planes that carried a failing sub-face (not
// the cells' own faces) by 0.29 of a spacing; the sub-grid stays a tensor
// grid, non-uniform, every sub-cell inside one cell. Up to `attempts`
// attempts: 8 resolve critical values down to ~1e-9 of the value scale with
// at most a few hundred thousand sub-samples. A block whose critical values
// come closer than `min_critical_gap` to iso is refused outright (the
// topology changes there). An uncertified result (refused, out of attempts
// or of `max_fine_samples`) has certified == false; callers skip the block and
// count it. Measured: none of the ~1.8 * 10^5 random cells and blocks of the
// topology tests (magnitudes over two decades, up to 13^3 cells) is skipped.
//
// Ties. Inside is value >= iso, and at a tie (a sample, face saddle or
// interior critical value equal to iso) the topology is the limit from below:
// that of every sample raised by the same infinitesimal, as in the meshers.
// A block with a tie (a sample at iso, or a critical value within 1e-12 of the
// value scale of it, rounding of a tie) is computed twice, with every sample
// raised by 2^-24 and by 2^-28 of the scale (a uniform raise moves no
// critical point and moves each critical value by the raise, above
// `min_critical_gap`); it is certified only if both are and they agree
// (`tied`, `raises_agree`). Blocks with a critical value nearer than
// `min_critical_gap` to iso but not tied are still refused.
#include "isomesh/volume/dense_volume.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace isomesh::test {

struct TrilinearReferenceOptions {
  int subdivisions = 4;  // sub-cells per cell edge in the first attempt
  int attempts = 8;      // each further attempt refines around the failing sub-cells (see above)
  std::size_t max_fine_samples = std::size_t(1) << 23;  // no further attempt beyond this many sub-samples
  // Refuse (certified = false, no attempt helps) when a critical value of a
  // cell is within this fraction of the cell's largest |f - iso| of iso.
  double min_critical_gap = 1e-9;
};

struct TrilinearTopology {
  std::size_t components = 0;
  long long euler = 0;
  std::size_t boundary_loops = 0;
  bool certified = false;               // see above; false: skip this block
  int attempts = 0;                     // attempts made
  double finest_spacing = 0.0;          // smallest sub-cell edge of the last attempt (cell edge = 1)
  std::size_t fine_samples = 0;         // sub-samples of the last attempt
  bool inverted = false;                // the last attempt meshed -f (see above)
  std::size_t ambiguous_subcells = 0;   // sub-cells with an ambiguous sign pattern, last attempt
  std::size_t unresolved_subcells = 0;  // checks those failed, last attempt (0 when certified)
  double critical_gap = 0.0;            // min critical_gap() over the cells
  bool tied = false;                    // the block has a tie (see above)
  bool raises_agree = true;             // for a tied block: both raises gave the same topology
};

// The topology of {trilinear interpolant of `samples` = iso} inside the box of
// the samples. Spacing and origin of `samples` do not matter (topology only).
TrilinearTopology trilinear_topology(const DenseVolume& samples, double iso, const TrilinearReferenceOptions& options = {});

// A one-cell volume (2 x 2 x 2 samples) from corner values, corner c at
// (c & 1, c >> 1 & 1, c >> 2 & 1).
DenseVolume cell_volume(const std::array<float, 8>& corners);
TrilinearTopology trilinear_topology(const std::array<float, 8>& corners, double iso, const TrilinearReferenceOptions& options = {});

// ---------------------------------------------------------------------------
// Critical points of the interpolant, for classifying cells by the criteria
// of the literature (the validation tests) and for explaining skips.
// Values are values of f (not of f - iso).

// Sign patterns (bit c set: corner c inside) whose trilinear topology the
// signs alone do not fix: an ambiguous face, or Chernyaev's case 4.
bool sign_pattern_is_ambiguous(int pattern);

// The trilinear interpolant of one cell at (x, y, z) in [0, 1]^3.
double trilinear(const std::array<double, 8>& f, double x, double y, double z);

// The six faces of a cell as corner indices in cyclic order:
// x = 0, x = 1, y = 0, y = 1, z = 0, z = 1.
const std::array<std::array<int, 4>, 6>& cell_faces();

// The saddle of the bilinear interpolant on a face with cyclic corner values
// a, b, c, d (a and c diagonal): (a c - b d) / (a + c - b - d) (Nielson &
// Hamann 1991), when the saddle point lies strictly inside the face.
struct FaceSaddle {
  double value = 0.0;
  double u = 0.0, v = 0.0;  // position along a->b and a->d
};
std::optional<FaceSaddle> face_saddle(double a, double b, double c, double d);

// A face is ambiguous when a and c are on one side of iso and b and d on the
// other. The asymptotic decider: its inside corners are joined across the face
// when the saddle value is >= iso (inside), separated otherwise.
bool face_ambiguous(double a, double b, double c, double d, double iso);
bool face_joins_inside(double a, double b, double c, double d, double iso);

// Critical points of the trilinear interpolant of a cell strictly inside the
// unit cube (at most two; none when the xyz coefficient vanishes or the
// critical points are degenerate).
struct CriticalPoint {
  double x = 0.0, y = 0.0, z = 0.0, value = 0.0;
};
std::vector<CriticalPoint> interior_critical_points(const std::array<double, 8>& f);

// min |value - iso| / scale over the face saddles (of all six faces, inside
// the face) and the interior critical points of the cell, scale = the cell's
// largest |f - iso|; +infinity when there are none. Small values mean the
// cell is near a topological transition.
double critical_gap(const std::array<double, 8>& f, double iso);

}  // namespace isomesh::test
