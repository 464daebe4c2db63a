#include "isomesh/volume/volume_field.h"

#include <algorithm>
#include <cmath>

namespace isomesh {
namespace {

// Cell index and fraction along one axis, clamped into [0, n - 1].
void locate(double x, Index n, Index& i, double& t) {
  if (n <= 1) {
    i = 0;
    t = 0.0;
    return;
  }
  const double c = std::clamp(x, 0.0, double(n - 1));
  i = std::min(Index(c), n - 2);
  t = c - double(i);
}

}  // namespace

VolumeField::VolumeField(const DenseVolume& volume) : volume_(volume) {}

Box3 VolumeField::bounds() const { return volume_.geometry().bounds(); }

double VolumeField::value_at_grid(const Vec3& g) const {
  const Index3& n = volume_.dims();
  Index i, j, k;
  double u, v, w;
  locate(g.x, n[0], i, u);
  locate(g.y, n[1], j, v);
  locate(g.z, n[2], k, w);
  const Index di = n[0] > 1 ? 1 : 0, dj = n[1] > 1 ? 1 : 0, dk = n[2] > 1 ? 1 : 0;
  auto s = [&](Index a, Index b, Index c) { return double(volume_.at(i + a * di, j + b * dj, k + c * dk)); };
  const double x00 = s(0, 0, 0) + u * (s(1, 0, 0) - s(0, 0, 0));
  const double x10 = s(0, 1, 0) + u * (s(1, 1, 0) - s(0, 1, 0));
  const double x01 = s(0, 0, 1) + u * (s(1, 0, 1) - s(0, 0, 1));
  const double x11 = s(0, 1, 1) + u * (s(1, 1, 1) - s(0, 1, 1));
  const double y0 = x00 + v * (x10 - x00), y1 = x01 + v * (x11 - x01);
  return y0 + w * (y1 - y0);
}

double VolumeField::value(const Vec3& p) const { return value_at_grid(volume_.geometry().grid_coords(p)); }

Vec3 VolumeField::sample_gradient(Index i, Index j, Index k) const {
  const GridGeometry& g = volume_.geometry();
  const Index idx[3] = {i, j, k};
  Vec3 grad(0.0);
  for (int a = 0; a < 3; ++a) {
    if (g.dims[std::size_t(a)] < 2) continue;
    Index lo[3] = {i, j, k}, hi[3] = {i, j, k};
    if (idx[a] > 0) --lo[a];
    if (idx[a] + 1 < g.dims[std::size_t(a)]) ++hi[a];
    const double d = double(volume_.at(hi[0], hi[1], hi[2])) - double(volume_.at(lo[0], lo[1], lo[2]));
    grad[a] = d / (double(hi[a] - lo[a]) * g.spacing[a]);
  }
  return g.axis_aligned() ? grad : g.axes * grad;
}

Vec3 VolumeField::gradient(const Vec3& p) const {
  const Index3& n = volume_.dims();
  const Vec3 gc = volume_.geometry().grid_coords(p);
  Index i, j, k;
  double u, v, w;
  locate(gc.x, n[0], i, u);
  locate(gc.y, n[1], j, v);
  locate(gc.z, n[2], k, w);
  const Index di = n[0] > 1 ? 1 : 0, dj = n[1] > 1 ? 1 : 0, dk = n[2] > 1 ? 1 : 0;
  Vec3 grad(0.0);
  for (int c = 0; c < 8; ++c) {
    const double wx = (c & 1) ? u : 1.0 - u, wy = (c & 2) ? v : 1.0 - v, wz = (c & 4) ? w : 1.0 - w;
    if (wx * wy * wz == 0.0) continue;
    grad += wx * wy * wz * sample_gradient(i + ((c & 1) ? di : 0), j + ((c & 2) ? dj : 0), k + ((c & 4) ? dk : 0));
  }
  return grad;
}

}  // namespace isomesh
