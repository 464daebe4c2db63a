#include "loop_table.h"

#include "isomesh/mesher/mc_table.h"

#include <algorithm>
#include <stdexcept>

namespace isomesh::detail {

LoopTable::LoopTable() : sets_(256 * 64) {
  for (int cs = 0; cs < 256; ++cs) {
    ambiguous_[std::size_t(cs)] = std::uint8_t(mc::ambiguous_faces(cs));
    // Every subset of the ambiguous faces may be joined.
    const unsigned amb = ambiguous_[std::size_t(cs)];
    for (unsigned sub = amb;; sub = (sub - 1) & amb) {
      build(cs, sub);
      if (sub == 0) break;
    }
    const LoopSet& plain = get(cs, 0);
    needs_values_[std::size_t(cs)] = std::uint8_t(amb != 0 || plain.loop_count >= 2 || plain.needs_centre != 0);
    plain_triangles_[std::size_t(cs)] = plain.tri_begin[plain.loop_count];
    if (!needs_values_[std::size_t(cs)]) {
      const int n = 3 * plain.tri_begin[plain.loop_count];
      if (n > int(plain_edges_[0].size())) throw std::logic_error("mc33: a plain case with more triangles than expected");
      std::copy_n(plain.tri_edges.begin(), n, plain_edges_[std::size_t(cs)].begin());
    }
  }
}

void LoopTable::build(int cs, unsigned joined) {
  LoopSet& s = sets_[std::size_t(cs * 64) + joined];
  const auto loops = mc::trace_loops(cs, joined);
  if (loops.size() > kMaxLoops) throw std::logic_error("mc33: more than 4 loops in a cell");
  int e = 0, t = 0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    s.loop_begin[l] = std::uint8_t(e);
    s.tri_begin[l] = std::uint8_t(t);
    for (int edge : loops[l]) s.loop_edges[std::size_t(e++)] = std::int8_t(edge);
    const auto& loop = loops[l];
    for (const auto& tri : mc::triangulate_case_loop(cs, loop)) {
      for (int k = 0; k < 3; ++k) {
        s.tri_edges[std::size_t(3 * t + k)] = std::int8_t(tri[std::size_t(k)]);
        // A triangle side that is not a loop side is a diagonal.
        const int p = tri[std::size_t(k)], q = tri[std::size_t((k + 1) % 3)];
        const auto pi = std::find(loop.begin(), loop.end(), p) - loop.begin();
        const auto qi = std::find(loop.begin(), loop.end(), q) - loop.begin();
        const auto n = std::ptrdiff_t(loop.size());
        const bool side = (pi + 1) % n == qi || (qi + 1) % n == pi;
        if (!side && (mc::edge_faces(p) & mc::edge_faces(q)) != 0) s.needs_centre = std::uint8_t(s.needs_centre | (1u << l));
      }
      ++t;
    }
  }
  s.loop_count = std::uint8_t(loops.size());
  s.loop_begin[loops.size()] = std::uint8_t(e);
  s.tri_begin[loops.size()] = std::uint8_t(t);
}

const LoopTable& loop_table() {
  static const LoopTable table;
  return table;
}

}  // namespace isomesh::detail
