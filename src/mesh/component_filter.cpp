#include "isomesh/mesh/component_filter.h"

#include "isomesh/mesh/unreferenced_vertices.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace isomesh {

namespace {

// Union-find over vertex ids with path halving; roots are the smallest id of
// their set, so labels do not depend on the order of unions.
struct VertexSets {
  std::vector<VertexId> parent;
  explicit VertexSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), VertexId(0)); }
  VertexId find(VertexId v) {
    while (parent[v] != v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  }
  void unite(VertexId a, VertexId b) {
    a = find(a);
    b = find(b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
  }
};

struct Piece {
  std::size_t triangles = 0, first_triangle = 0;
  double area = 0.0;
  bool keep = true;
};

}  // namespace

ComponentFilterReport filter_components(IndexedMesh& mesh, const ComponentFilter& filter) {
  ComponentFilterReport report;
  VertexSets sets(mesh.positions.size());
  for (const Triangle& t : mesh.triangles) {
    sets.unite(t[0], t[1]);
    sets.unite(t[0], t[2]);
  }
  // One piece per root, numbered in the order of the triangles that reach it
  // (32-bit, as vertex ids: fewer pieces than vertices).
  constexpr std::uint32_t none = ~std::uint32_t(0);
  std::vector<std::uint32_t> piece_of_root(mesh.positions.size(), none);
  std::vector<Piece> pieces;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    std::uint32_t& p = piece_of_root[sets.find(t[0])];
    if (p == none) {
      p = std::uint32_t(pieces.size());
      pieces.push_back({0, f, 0.0, true});
    }
    const Vec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    pieces[p].triangles += 1;
    pieces[p].area += area;
    report.area += area;
  }
  report.components = pieces.size();
  if (!filter.active()) return report;

  std::vector<std::size_t> order;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    Piece& piece = pieces[p];
    if (piece.triangles < filter.min_triangles || piece.area < filter.min_area) piece.keep = false;
    else order.push_back(p);
  }
  if (filter.keep_largest > 0 && order.size() > filter.keep_largest) {
    // Pieces are numbered by first triangle, so the last key is the number.
    std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(filter.keep_largest), order.end(),
                      [&](std::size_t x, std::size_t y) {
                        const Piece &a = pieces[x], &b = pieces[y];
                        if (a.area != b.area) return a.area > b.area;
                        if (a.triangles != b.triangles) return a.triangles > b.triangles;
                        return x < y;
                      });
    for (std::size_t i = filter.keep_largest; i < order.size(); ++i) pieces[order[i]].keep = false;
  }
  for (const Piece& piece : pieces) {
    if (piece.keep) continue;
    report.dropped += 1;
    report.dropped_triangles += piece.triangles;
    report.dropped_area += piece.area;
  }
  if (report.dropped == 0) return report;

  std::size_t kept = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    if (pieces[piece_of_root[sets.find(mesh.triangles[f][0])]].keep) mesh.triangles[kept++] = mesh.triangles[f];
  mesh.triangles.resize(kept);
  remove_unreferenced_vertices(mesh);
  return report;
}

}  // namespace isomesh
