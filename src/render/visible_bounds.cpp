#include "isomesh/render/visible_bounds.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace isomesh {
namespace {

// The first and last plane between the quantiles lo and hi of `mass`.
std::pair<Index, Index> quantile_planes(const std::vector<double>& mass, double lo, double hi) {
  double total = 0.0;
  for (double m : mass) total += m;
  Index first = 0, last = Index(mass.size()) - 1;
  double sum = 0.0;
  for (Index i = 0; i < Index(mass.size()); ++i) {
    sum += mass[std::size_t(i)];
    if (sum > lo * total) {
      first = i;
      break;
    }
  }
  sum = 0.0;
  for (Index i = Index(mass.size()) - 1; i >= 0; --i) {
    sum += mass[std::size_t(i)];
    if (sum > (1.0 - hi) * total) {
      last = i;
      break;
    }
  }
  return {first, std::max(first, last)};
}

}  // namespace

Box3 density_box(const DenseVolume& samples, const TransferFunction& transfer, double kept) {
  if (!(kept > 0.0 && kept <= 1.0)) throw std::invalid_argument("density_box: kept must lie in (0, 1]");
  const GridGeometry& g = samples.geometry();
  if (g.empty()) return {};
  std::vector<double> mx(std::size_t(g.nx()), 0.0), my(std::size_t(g.ny()), 0.0), mz(std::size_t(g.nz()), 0.0);
  double total = 0.0;
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) {
        const double d = transfer.density(samples.at(i, j, k));
        if (!(d > 0.0) || !std::isfinite(d)) continue;
        mx[std::size_t(i)] += d;
        my[std::size_t(j)] += d;
        mz[std::size_t(k)] += d;
        total += d;
      }
  if (!(total > 0.0)) return {};
  const double lo = 0.5 * (1.0 - kept), hi = 0.5 * (1.0 + kept);
  const auto [i0, i1] = quantile_planes(mx, lo, hi);
  const auto [j0, j1] = quantile_planes(my, lo, hi);
  const auto [k0, k1] = quantile_planes(mz, lo, hi);
  // One sample wider: the interpolant gives density up to the next sample.
  const Index a[2][3] = {{std::max<Index>(i0 - 1, 0), std::max<Index>(j0 - 1, 0), std::max<Index>(k0 - 1, 0)},
                         {std::min(i1 + 1, g.nx() - 1), std::min(j1 + 1, g.ny() - 1), std::min(k1 + 1, g.nz() - 1)}};
  Box3 box;
  for (int c = 0; c < 8; ++c) box.expand(g.world(double(a[c & 1][0]), double(a[(c >> 1) & 1][1]), double(a[(c >> 2) & 1][2])));
  return box;
}

}  // namespace isomesh
