#include "isomesh/render/transfer.h"

#include "isomesh/core/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace isomesh {

TransferFunction::TransferFunction(std::string name, std::vector<TransferPoint> points, double albedo, double emission,
                                   double optical_depth)
    : name_(std::move(name)), points_(std::move(points)), albedo_(albedo), emission_(emission), optical_depth_(optical_depth) {
  if (points_.empty()) throw std::invalid_argument("TransferFunction: no points");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!(points_[i].density >= 0.0) || !std::isfinite(points_[i].density))
      throw std::invalid_argument("TransferFunction: densities must be finite and >= 0");
    if (i > 0 && !(points_[i].value >= points_[i - 1].value))
      throw std::invalid_argument("TransferFunction: points must be sorted by value");
  }
}

namespace {

// Index i and weight w with value between points[i] and points[i + 1]; i = -1 or
// size - 1 beyond the ends (clamped).
template <typename Get>
auto interpolate(const std::vector<TransferPoint>& p, double v, Get get) {
  if (!(v > p.front().value)) return get(p.front());  // NaN too: as the lowest value
  if (v >= p.back().value) return get(p.back());
  const auto hi = std::upper_bound(p.begin(), p.end(), v, [](double x, const TransferPoint& q) { return x < q.value; });
  const auto lo = hi - 1;
  const double w = (v - lo->value) / (hi->value - lo->value);
  return get(*lo) * (1.0 - w) + get(*hi) * w;
}

}  // namespace

double TransferFunction::density(double v) const {
  return interpolate(points_, v, [](const TransferPoint& q) { return q.density; });
}

TransferSample TransferFunction::operator()(double v) const {
  TransferSample s;
  s.density = density(v);
  if (s.density <= 0.0) return s;
  const Vec3 c = interpolate(points_, v, [](const TransferPoint& q) { return q.color; });
  s.albedo = albedo_ * c;
  s.emission = emission_ * c;
  return s;
}

double TransferFunction::max_density(double lo, double hi) const {
  double m = std::max(density(lo), density(hi));
  for (const TransferPoint& q : points_)
    if (q.value > lo && q.value < hi) m = std::max(m, q.density);
  return m;
}

TransferFunction bone_transfer() {
  return TransferFunction("bone", {{150.0, 0.0, Vec3(0.9, 0.8, 0.65)}, {700.0, 1.0, Vec3(0.95, 0.92, 0.85)}}, 1.0, 0.0, 60.0);
}

TransferFunction skin_transfer() {
  return TransferFunction("skin",
                          {{-600.0, 0.0, Vec3(0.85, 0.55, 0.45)},
                           {-400.0, 0.08, Vec3(0.9, 0.6, 0.5)},
                           {250.0, 0.08, Vec3(0.9, 0.65, 0.55)},
                           {400.0, 0.8, Vec3(0.95, 0.92, 0.85)},
                           {1000.0, 1.0, Vec3(0.95, 0.92, 0.85)}},
                          1.0, 0.0, 60.0);
}

TransferFunction fire_transfer() {
  return TransferFunction("fire",
                          {{0.05, 0.0, Vec3(0.6, 0.05, 0.0)},
                           {0.2, 0.25, Vec3(0.9, 0.15, 0.02)},
                           {0.45, 0.6, Vec3(1.0, 0.45, 0.05)},
                           {0.8, 1.0, Vec3(1.0, 0.85, 0.2)},
                           {1.0, 1.0, Vec3(1.0, 0.95, 0.5)}},
                          0.0, 2.0, 12.0);
}

TransferFunction cloud_transfer() {
  return TransferFunction("cloud", {{0.3, 0.0, Vec3(1.0)}, {0.7, 1.0, Vec3(1.0)}}, 0.95, 0.0, 30.0);
}

TransferFunction ramp_transfer(double lo, double hi) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("ramp_transfer: need finite lo < hi");
  return TransferFunction("ramp", {{lo, 0.0, Vec3(0.85)}, {hi, 1.0, Vec3(0.85)}}, 1.0, 0.0, 40.0);
}

TransferFunction parse_transfer(const std::string& text) {
  const std::string forms = " (valid: bone, skin, fire, cloud, ramp:LO:HI with LO < HI)";
  if (text == "bone") return bone_transfer();
  if (text == "skin") return skin_transfer();
  if (text == "fire") return fire_transfer();
  if (text == "cloud") return cloud_transfer();
  if (text.rfind("ramp:", 0) == 0) {
    const std::string rest = text.substr(5);
    const std::size_t colon = rest.find(':');
    double v[2] = {0.0, 0.0};
    bool ok = colon != std::string::npos;
    for (int n = 0; ok && n < 2; ++n) {
      const std::string part = n == 0 ? rest.substr(0, colon) : rest.substr(colon + 1);
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v[n]);
      ok = !part.empty() && ec == std::errc() && end == part.data() + part.size() && std::isfinite(v[n]);
    }
    if (ok && v[0] < v[1]) return ramp_transfer(v[0], v[1]);
    throw ParameterError("transfer", text, "expected ramp:LO:HI with numbers LO < HI" + forms);
  }
  throw ParameterError("transfer", text, "unknown transfer function" + forms);
}

}  // namespace isomesh
