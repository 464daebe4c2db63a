#pragma once
// Per (case, joined faces): the oriented boundary loops of a cell's surface
// and a disk triangulation of each (private to src/mesher; the
// topology-correct mesher and its interior decisions read it).
#include <array>
#include <cstdint>
#include <vector>

namespace isomesh::detail {

constexpr int kMaxLoops = 4;

// The loops of one (case, joined faces) pair, with a disk triangulation of each.
struct LoopSet {
  std::uint8_t loop_count = 0;
  std::array<std::uint8_t, kMaxLoops + 1> loop_begin{};  // into loop_edges
  std::array<std::int8_t, 12> loop_edges{};
  std::array<std::uint8_t, kMaxLoops + 1> tri_begin{};  // triangles, into tri_edges / 3
  std::array<std::int8_t, 3 * 12> tri_edges{};
  // Loops whose triangulation would need a diagonal lying in a cube face (a
  // joined face can leave no other choice): meshed as a fan around a vertex
  // inside the cell instead, so that the neighbour cannot share that edge.
  std::uint8_t needs_centre = 0;
};

class LoopTable {
 public:
  LoopTable();
  unsigned ambiguous(int cs) const { return ambiguous_[std::size_t(cs)]; }
  const LoopSet& get(int cs, unsigned joined) const { return sets_[std::size_t(cs * 64) + joined]; }
  // Per case, in 256-byte arrays that stay in cache (the loop sets take 1.5 MB,
  // and every active cell asks): does it look at its samples (an ambiguous
  // face, or several loops that a tube might join), and its triangle count
  // when it does not.
  bool needs_values(int cs) const { return needs_values_[std::size_t(cs)] != 0; }
  std::uint32_t plain_triangle_count(int cs) const { return plain_triangles_[std::size_t(cs)]; }
  // The triangles of a case that does not look at its samples.
  const std::int8_t* plain_edges(int cs) const { return plain_edges_[std::size_t(cs)].data(); }

 private:
  void build(int cs, unsigned joined);

  std::vector<LoopSet> sets_;
  std::array<std::uint8_t, 256> ambiguous_{}, needs_values_{}, plain_triangles_{};
  std::array<std::array<std::int8_t, 15>, 256> plain_edges_{};
};

// Built once, thread-safe.
const LoopTable& loop_table();

}  // namespace isomesh::detail
