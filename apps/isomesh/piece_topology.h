#pragma once
// The topology figures that streamed and distributed extracts count piece
// by piece: components (a union-find, and the labelling of one piece's
// vertices by component), and the edges two pieces share.
#include "isomesh/mesh/indexed_mesh.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace isomesh::cli {

// Disjoint sets over 0 .. size() - 1; the smaller root stays the root.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n = 0) {
    for (std::size_t i = 0; i < n; ++i) add();
  }
  std::uint64_t add() {
    parent_.push_back(parent_.size());
    return parent_.size() - 1;
  }
  std::uint64_t find(std::uint64_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::uint64_t a, std::uint64_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  std::uint64_t size() const { return parent_.size(); }
  std::uint64_t roots() {
    std::uint64_t n = 0;
    for (std::uint64_t i = 0; i < parent_.size(); ++i) n += find(i) == i;
    return n;
  }

 private:
  std::vector<std::uint64_t> parent_;
};

// An edge of the face two pieces share, used `here` times by one piece and
// `there` times by the other, was counted by each as an edge of its own
// (boundary if used once, non-manifold if more than twice): counted once,
// by its total uses, instead.
inline void count_shared_edge(std::uint64_t here, std::uint64_t there, std::uint64_t& edges, std::uint64_t& boundary,
                              std::uint64_t& non_manifold) {
  const std::uint64_t total = here + there;
  edges -= 1;
  boundary = boundary - (here == 1) - (there == 1) + (total == 1);
  non_manifold = non_manifold - (here > 2) - (there > 2) + (total > 2);
}

inline constexpr std::uint64_t kNoComponent = ~std::uint64_t(0);

// Labels vertices 0 .. count - 1 (local(v) maps a triangle's vertex number
// there) with their component among `triangles`, numbered 0 .. in order of
// their first vertex; vertices no triangle uses get kNoComponent. Returns
// how many components there are.
template <class Local>
std::uint64_t label_components(const std::vector<Triangle>& triangles, std::size_t count, const Local& local,
                               std::vector<std::uint64_t>& label) {
  UnionFind sets(count);
  std::vector<std::uint8_t> used(count, 0);
  for (const Triangle& t : triangles) {
    const std::uint64_t a = local(t[0]), b = local(t[1]), c = local(t[2]);
    used[a] = used[b] = used[c] = 1;
    sets.join(a, b);
    sets.join(a, c);
  }
  label.assign(count, kNoComponent);
  std::vector<std::uint64_t> id(count, kNoComponent);
  std::uint64_t components = 0;
  for (std::size_t v = 0; v < count; ++v) {
    if (!used[v]) continue;
    const std::uint64_t root = sets.find(v);
    if (id[root] == kNoComponent) id[root] = components++;
    label[v] = id[root];
  }
  return components;
}

}  // namespace isomesh::cli
