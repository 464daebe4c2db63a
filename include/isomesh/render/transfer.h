#pragma once
// Transfer functions: a field value -> a density (scaled by the marcher's
// extinction into σ per world unit) and a linear RGB colour, piecewise linear
// between control points (clamped beyond the first and last). The colour is
// the scattering albedo times `albedo` and the emitted radiance times
// `emission`: a cloud scatters (albedo ~1, emission 0), fire glows (emission).
#include "isomesh/core/vec.h"

#include <string>
#include <vector>

namespace isomesh {

struct TransferPoint {
  double value = 0.0;
  double density = 0.0;  // >= 0
  Vec3 color{1.0};       // linear RGB
};

struct TransferSample {
  double density = 0.0;
  Vec3 albedo{0.0};
  Vec3 emission{0.0};
};

class TransferFunction {
 public:
  TransferFunction() = default;
  // Points sorted by value (std::invalid_argument if not, or if empty, or a
  // density is negative or not finite).
  TransferFunction(std::string name, std::vector<TransferPoint> points, double albedo, double emission,
                   double optical_depth);

  TransferSample operator()(double value) const;
  double density(double value) const;
  // The largest density over values in [lo, hi] (exact for piecewise linear):
  // 0 means no value in the range can give any, which empty-space skipping uses.
  double max_density(double lo, double hi) const;

  const std::string& name() const { return name_; }
  const std::vector<TransferPoint>& points() const { return points_; }
  // Suggested optical depth at density 1 across the bounds' diagonal (the
  // command turns it into an extinction per world unit).
  double optical_depth() const { return optical_depth_; }

 private:
  std::string name_;
  std::vector<TransferPoint> points_{{0.0, 0.0, Vec3(1.0)}, {1.0, 1.0, Vec3(1.0)}};
  double albedo_ = 1.0;
  double emission_ = 0.0;
  double optical_depth_ = 20.0;
};

// Presets. For CT numbers in Hounsfield units: bone (density from 150 HU,
// full at 700 HU; ivory) and skin (soft tissue from -600 HU, bone above 300 HU
// denser and lighter). For the procedural densities in [0, 1]: fire (glowing,
// dark red at low density through orange to yellow at high) and cloud (white,
// scattering, from 0.3 to 0.7). ramp(lo, hi): density 0 at lo rising to 1 at
// hi, light grey, scattering (the default for other inputs, at their threshold).
TransferFunction bone_transfer();
TransferFunction skin_transfer();
TransferFunction fire_transfer();
TransferFunction cloud_transfer();
TransferFunction ramp_transfer(double lo, double hi);

// "bone", "skin", "fire", "cloud", "ramp:LO:HI" (LO < HI). Throws InputError
// with one line listing the valid forms.
TransferFunction parse_transfer(const std::string& text);

}  // namespace isomesh
