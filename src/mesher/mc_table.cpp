#include "isomesh/mesher/mc_table.h"

#include "vtk_case_triangles.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace isomesh::mc {
namespace {

using P = glm::dvec3;

P corner_position(int c) { return P(c & 1, (c >> 1) & 1, (c >> 2) & 1); }

int edge_between(int a, int b) {
  for (int e = 0; e < 12; ++e) {
    const auto ec = edge_corners(e);
    if ((ec[0] == a && ec[1] == b) || (ec[0] == b && ec[1] == a)) return e;
  }
  throw std::logic_error("mc_table: corners are not adjacent");
}

P edge_midpoint(int e) {
  const auto ec = edge_corners(e);
  return 0.5 * (corner_position(ec[0]) + corner_position(ec[1]));
}

struct Face {
  std::array<int, 4> corners;  // cyclic order
  P normal;                    // pointing out of the cube
};

std::array<Face, 6> cube_faces() {
  std::array<Face, 6> faces{};
  int f = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      // Walk the face's corners in cyclic order: (0,0) (1,0) (1,1) (0,1) in (u, v).
      const int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int n = 0; n < 4; ++n) {
        int c = side << axis;
        c |= uv[n][0] << u;
        c |= uv[n][1] << v;
        faces[std::size_t(f)].corners[std::size_t(n)] = c;
      }
      P normal(0.0);
      normal[axis] = side ? 1.0 : -1.0;
      faces[std::size_t(f)].normal = normal;
      ++f;
    }
  }
  return faces;
}

}  // namespace

unsigned edge_faces(int e) {
  unsigned mask = 0;
  const auto faces = cube_faces();
  const auto ec = edge_corners(e);
  for (int f = 0; f < 6; ++f) {
    int hits = 0;
    for (int c : faces[std::size_t(f)].corners) hits += (c == ec[0]) + (c == ec[1]);
    if (hits == 2) mask |= 1u << f;
  }
  return mask;
}

namespace {

double triangle_quality(int a, int b, int c) {
  const P pa = edge_midpoint(a), pb = edge_midpoint(b), pc = edge_midpoint(c);
  const double area2 = glm::length(glm::cross(pb - pa, pc - pa));
  const double edges2 = glm::dot(pb - pa, pb - pa) + glm::dot(pc - pb, pc - pb) + glm::dot(pa - pc, pa - pc);
  return area2 / edges2;
}

// Triangulates a loop (kept in its winding) without any diagonal that joins two
// vertices on a common cube face: such a diagonal would lie in the face and
// meet the neighbouring cell's triangles there (a non-manifold edge). Among
// the valid triangulations, takes the one whose worst triangle is best.
}  // namespace

std::vector<std::array<int, 3>> triangulate_loop(const std::vector<int>& loop) {
  const int n = int(loop.size());
  // A diagonal between two points on one cube face costs 1; loop sides are free.
  auto cost = [&](int i, int j) {
    const int d = (j - i + n) % n;
    if (d == 1 || d == n - 1) return 0;
    return (edge_faces(loop[std::size_t(i)]) & edge_faces(loop[std::size_t(j)])) == 0 ? 0 : 1;
  };
  // Score of a triangulation: fewest in-face diagonals, then the best worst triangle.
  struct Score {
    int diagonals_in_faces = 1 << 20;
    double worst = -1.0;
    bool better_than(const Score& o) const {
      return diagonals_in_faces != o.diagonals_in_faces ? diagonals_in_faces < o.diagonals_in_faces : worst > o.worst;
    }
  };
  std::vector<std::vector<Score>> best(std::size_t(n), std::vector<Score>(std::size_t(n), Score{}));
  std::vector<std::vector<int>> split(std::size_t(n), std::vector<int>(std::size_t(n), -1));
  for (int len = 2; len < n; ++len) {
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      for (int k = i + 1; k < j; ++k) {
        const Score left = k - i == 1 ? Score{0, 2.0} : best[std::size_t(i)][std::size_t(k)];
        const Score right = j - k == 1 ? Score{0, 2.0} : best[std::size_t(k)][std::size_t(j)];
        const Score s{left.diagonals_in_faces + right.diagonals_in_faces + cost(i, j),
                      std::min({left.worst, right.worst, triangle_quality(loop[std::size_t(i)], loop[std::size_t(k)], loop[std::size_t(j)])})};
        if (s.better_than(best[std::size_t(i)][std::size_t(j)])) {
          best[std::size_t(i)][std::size_t(j)] = s;
          split[std::size_t(i)][std::size_t(j)] = k;
        }
      }
    }
  }
  std::vector<std::array<int, 3>> tris;
  std::vector<std::pair<int, int>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    const int k = split[std::size_t(i)][std::size_t(j)];
    tris.push_back({loop[std::size_t(i)], loop[std::size_t(k)], loop[std::size_t(j)]});
    if (k - i > 1) todo.emplace_back(i, k);
    if (j - k > 1) todo.emplace_back(k, j);
  }
  return tris;
}

std::vector<std::vector<int>> trace_loops(int index, unsigned joined_faces) {
  auto inside = [index](int c) { return ((index >> c) & 1) != 0; };
  // next[e] = edge that follows edge e along the surface's oriented boundary.
  std::array<int, 12> next;
  next.fill(-1);

  auto add_segment = [&](int ea, int eb, const P& away_from_inside, const P& face_normal) {
    // Orient so the tangent t satisfies t . (d x n_face) > 0: then the polygon
    // winds counter-clockwise seen from the outside (derivation: for a boundary
    // tangent t of a polygon with normal n, the interior lies along n x t; here
    // the interior is -n_face and n ~ d, which gives t = d x n_face).
    const P t = edge_midpoint(eb) - edge_midpoint(ea);
    if (glm::dot(t, glm::cross(away_from_inside, face_normal)) < 0.0) std::swap(ea, eb);
    if (next[std::size_t(ea)] != -1) throw std::logic_error("mc_table: edge leaves twice");
    next[std::size_t(ea)] = eb;
  };

  const auto faces = cube_faces();
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Face& face = faces[f];
    std::vector<int> crossed;
    for (int n = 0; n < 4; ++n) {
      const int a = face.corners[std::size_t(n)], b = face.corners[std::size_t((n + 1) % 4)];
      if (inside(a) != inside(b)) crossed.push_back(edge_between(a, b));
    }
    if (crossed.size() == 2) {
      P in(0.0), outp(0.0);
      int nin = 0, nout = 0;
      for (int c : face.corners) {
        if (inside(c)) {
          in += corner_position(c);
          ++nin;
        } else {
          outp += corner_position(c);
          ++nout;
        }
      }
      add_segment(crossed[0], crossed[1], outp / double(nout) - in / double(nin), face.normal);
    } else if (crossed.size() == 4) {
      // Ambiguous face: cut off the inside corners one by one, or, where the
      // face joins them (its centre is inside), the outside corners.
      const bool joined = (joined_faces >> f) & 1u;
      P center(0.0);
      for (int c : face.corners) center += 0.25 * corner_position(c);
      for (int n = 0; n < 4; ++n) {
        const int c = face.corners[std::size_t(n)];
        if (inside(c) == joined) continue;
        const int prev = face.corners[std::size_t((n + 3) % 4)], nxt = face.corners[std::size_t((n + 1) % 4)];
        const P away = joined ? corner_position(c) - center : center - corner_position(c);
        add_segment(edge_between(c, prev), edge_between(c, nxt), away, face.normal);
      }
    }
  }

  std::vector<std::vector<int>> loops;
  std::array<bool, 12> used{};
  for (int start = 0; start < 12; ++start) {
    if (next[std::size_t(start)] == -1 || used[std::size_t(start)]) continue;
    std::vector<int> loop;
    for (int e = start; !used[std::size_t(e)]; e = next[std::size_t(e)]) {
      if (e == -1) throw std::logic_error("mc_table: open loop");
      used[std::size_t(e)] = true;
      loop.push_back(e);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

unsigned ambiguous_faces(int index) {
  unsigned mask = 0;
  const auto faces = cube_faces();
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& c = faces[f].corners;
    auto in = [index](int k) { return (index >> k) & 1; };
    if (in(c[0]) == in(c[2]) && in(c[1]) == in(c[3]) && in(c[0]) != in(c[1])) mask |= 1u << f;
  }
  return mask;
}

const std::array<std::array<int, 4>, 6>& face_corners() {
  static const std::array<std::array<int, 4>, 6> corners = [] {
    std::array<std::array<int, 4>, 6> out{};
    const auto faces = cube_faces();
    for (std::size_t f = 0; f < 6; ++f) out[f] = faces[f].corners;
    return out;
  }();
  return corners;
}

namespace {

// VTK's triangles for one of the case's loops, wound as the loop, if they
// triangulate it and use no diagonal lying in a cube face; else empty.
std::vector<std::array<int, 3>> vtk_loop_triangles(const std::vector<int>& loop, const std::vector<std::array<int, 3>>& vtk) {
  auto at = [&](int e) { return int(std::find(loop.begin(), loop.end(), e) - loop.begin()); };
  const int n = int(loop.size());
  std::vector<std::array<int, 3>> out;
  for (const auto& t : vtk) {
    std::array<int, 3> pos{at(t[0]), at(t[1]), at(t[2])};
    if (pos[0] == n || pos[1] == n || pos[2] == n) continue;  // another loop's
    std::sort(pos.begin(), pos.end());  // the loop's cyclic order keeps its winding
    out.push_back({loop[std::size_t(pos[0])], loop[std::size_t(pos[1])], loop[std::size_t(pos[2])]});
  }
  if (int(out.size()) != n - 2) return {};
  // A triangulation of the loop: every side used once, every diagonal twice.
  std::vector<int> uses(std::size_t(n * n), 0);
  for (const auto& t : out)
    for (int k = 0; k < 3; ++k) {
      const int a = at(t[std::size_t(k)]), b = at(t[std::size_t((k + 1) % 3)]);
      ++uses[std::size_t(std::min(a, b) * n + std::max(a, b))];
      const bool side = (b - a + n) % n == 1 || (a - b + n) % n == 1;
      if (!side && (edge_faces(t[std::size_t(k)]) & edge_faces(t[std::size_t((k + 1) % 3)]))) return {};  // in a face
    }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const bool side = b - a == 1 || (a == 0 && b == n - 1);
      const int u = uses[std::size_t(a * n + b)];
      if (side ? u != 1 : (u != 0 && u != 2)) return {};
    }
  return out;
}

CellCase make_case(int index) {
  CellCase out;
  int written = 0;
  for (const auto& loop : trace_loops(index, 0)) {
    for (int e : loop) out.edge_mask = std::uint16_t(out.edge_mask | (1u << e));
    for (const auto& tri : triangulate_case_loop(index, loop)) {
      if (written + 3 > 15) throw std::logic_error("mc_table: more than 5 triangles");
      for (int e : tri) out.edges[std::size_t(written++)] = std::int8_t(e);
    }
  }
  for (int n = written; n < 15; ++n) out.edges[std::size_t(n)] = -1;
  out.triangle_count = std::uint8_t(written / 3);
  return out;
}

}  // namespace

std::vector<std::array<int, 3>> triangulate_case_loop(int case_index, const std::vector<int>& loop) {
  std::vector<std::array<int, 3>> tris = vtk_loop_triangles(loop, vtk_case_triangles(case_index));
  return tris.empty() ? triangulate_loop(loop) : tris;
}

const std::array<CellCase, 256>& case_table() {
  static const std::array<CellCase, 256> table = [] {
    std::array<CellCase, 256> t{};
    for (int i = 0; i < 256; ++i) t[std::size_t(i)] = make_case(i);
    return t;
  }();
  return table;
}

}  // namespace isomesh::mc
