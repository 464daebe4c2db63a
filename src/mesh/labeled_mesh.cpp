#include "isomesh/mesh/labeled_mesh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace isomesh {
namespace {

// Dense numbers for the labels a mesh names: label -> position in `labels`.
struct LabelNumbers {
  std::vector<Label> labels;
  std::unordered_map<Label, std::uint32_t> number;
  explicit LabelNumbers(std::vector<Label> sorted) : labels(std::move(sorted)) {
    number.reserve(labels.size());
    for (std::uint32_t n = 0; n < labels.size(); ++n) number.emplace(labels[n], n);
  }
  std::uint32_t operator()(Label l) const { return number.at(l); }
};

// The triangles' vertices renumbered densely in first-use order (a map of
// the used ones: one label's surface is a small part of the mesh).
IndexedMesh gather(const IndexedMesh& from, std::size_t count, auto&& triangle_at) {
  IndexedMesh out;
  std::unordered_map<VertexId, VertexId> renumber;
  renumber.reserve(count / 2 + 16);  // a closed triangle mesh has about half as many vertices
  out.triangles.resize(count);
  for (std::size_t n = 0; n < count; ++n) {
    const auto [t, reversed] = triangle_at(n);
    Triangle tri = from.triangles[t];
    if (reversed) std::swap(tri[1], tri[2]);
    for (VertexId& v : tri) {
      const auto [it, added] = renumber.emplace(v, VertexId(out.positions.size()));
      if (added) {
        out.positions.push_back(from.positions[v]);
        if (!from.normals.empty()) out.normals.push_back(reversed ? -from.normals[v] : from.normals[v]);
      }
      v = it->second;
    }
    out.triangles[n] = tri;
  }
  return out;
}

}  // namespace

std::vector<Label> labels_in(const LabeledMesh& mesh) {
  // A set of the few distinct labels, not a sorted copy of every triangle's.
  std::unordered_set<Label> seen;
  auto add = [&seen](const MeshBuffer<Label>& column) {
    for (std::size_t t = 0; t < column.size(); ++t)
      if (t == 0 || column[t] != column[t - 1]) seen.insert(column[t]);  // neighbours mostly share a label
  };
  add(mesh.inside);
  add(mesh.outside);
  std::vector<Label> all(seen.begin(), seen.end());
  std::sort(all.begin(), all.end());
  return all;
}

LabelTriangles triangles_by_label(const LabeledMesh& mesh) {
  const std::size_t nt = mesh.mesh.triangles.size();
  if (nt >= LabelTriangles::kReversed) throw std::length_error("labels: more than 2^31 triangles cannot be indexed by label");
  const LabelNumbers numbers(labels_in(mesh));
  LabelTriangles index;
  index.labels = numbers.labels;
  index.start.assign(numbers.labels.size() + 1, 0);
  // Two passes over the labels (count, then place) rather than keeping
  // their numbers: the index is the only memory this takes.
  for (std::size_t t = 0; t < nt; ++t) {
    ++index.start[numbers(mesh.inside[t]) + 1];
    if (mesh.interfaces()) ++index.start[numbers(mesh.outside[t]) + 1];
  }
  std::partial_sum(index.start.begin(), index.start.end(), index.start.begin());
  index.triangles.resize(index.start.back());
  std::vector<std::size_t> next(index.start.begin(), index.start.end() - 1);
  for (std::size_t t = 0; t < nt; ++t) {
    index.triangles[next[numbers(mesh.inside[t])]++] = std::uint32_t(t);
    if (mesh.interfaces()) index.triangles[next[numbers(mesh.outside[t])]++] = std::uint32_t(t) | LabelTriangles::kReversed;
  }
  return index;
}

IndexedMesh label_surface(const LabeledMesh& mesh, const LabelTriangles& index, std::size_t n) {
  const std::size_t first = index.start.at(n), count = index.start.at(n + 1) - first;
  return gather(mesh.mesh, count, [&](std::size_t m) {
    const std::uint32_t code = index.triangles[first + m];
    return std::pair<std::size_t, bool>(code & ~LabelTriangles::kReversed, (code & LabelTriangles::kReversed) != 0);
  });
}

IndexedMesh label_surface(const LabeledMesh& mesh, Label label) {
  std::vector<std::pair<std::size_t, bool>> picked;
  for (std::size_t t = 0; t < mesh.inside.size(); ++t) {
    if (mesh.inside[t] == label) picked.emplace_back(t, false);
    else if (mesh.interfaces() && mesh.outside[t] == label) picked.emplace_back(t, true);
  }
  return gather(mesh.mesh, picked.size(), [&](std::size_t m) { return picked[m]; });
}

std::vector<LabelFigures> label_figures(const LabeledMesh& mesh, const Vec3& centre) {
  const LabelNumbers numbers(labels_in(mesh));
  const std::size_t nl = numbers.labels.size();
  struct Sums {
    std::vector<std::size_t> triangles;
    std::vector<double> area, volume;
  };
  auto empty = [nl] { return Sums{std::vector<std::size_t>(nl, 0), std::vector<double>(nl, 0.0), std::vector<double>(nl, 0.0)}; };
  const IndexedMesh& m = mesh.mesh;
  const Sums sums = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, m.triangles.size(), 1 << 14), empty(),
      [&](const tbb::blocked_range<std::size_t>& r, Sums s) {
        for (std::size_t t = r.begin(); t < r.end(); ++t) {
          const Triangle& tri = m.triangles[t];
          const Vec3 a = Vec3(m.positions[tri[0]]) - centre, b = Vec3(m.positions[tri[1]]) - centre,
                     c = Vec3(m.positions[tri[2]]) - centre;
          const double area = 0.5 * glm::length(glm::cross(b - a, c - a)), volume = glm::dot(a, glm::cross(b, c)) / 6.0;
          const std::uint32_t in = numbers(mesh.inside[t]);
          ++s.triangles[in];
          s.area[in] += area;
          s.volume[in] += volume;
          if (mesh.interfaces()) {
            const std::uint32_t out = numbers(mesh.outside[t]);
            ++s.triangles[out];
            s.area[out] += area;
            s.volume[out] -= volume;
          }
        }
        return s;
      },
      [](Sums x, const Sums& y) {
        for (std::size_t n = 0; n < x.area.size(); ++n) {
          x.triangles[n] += y.triangles[n];
          x.area[n] += y.area[n];
          x.volume[n] += y.volume[n];
        }
        return x;
      });
  std::vector<LabelFigures> figures(nl);
  for (std::size_t n = 0; n < nl; ++n) figures[n] = {numbers.labels[n], sums.triangles[n], sums.area[n], sums.volume[n]};
  return figures;
}

void sort_by_label(LabeledMesh& mesh) {
  const std::size_t nt = mesh.mesh.triangles.size();
  std::vector<std::uint32_t> order(nt);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (mesh.inside[a] != mesh.inside[b]) return mesh.inside[a] < mesh.inside[b];
    return mesh.interfaces() && mesh.outside[a] < mesh.outside[b];
  });
  auto permute = [&](auto& column) {
    std::remove_reference_t<decltype(column)> sorted(column.size());
    for (std::size_t n = 0; n < order.size(); ++n) sorted[n] = column[order[n]];
    column.swap(sorted);
  };
  permute(mesh.mesh.triangles);
  permute(mesh.inside);
  if (mesh.interfaces()) permute(mesh.outside);
}

}  // namespace isomesh
