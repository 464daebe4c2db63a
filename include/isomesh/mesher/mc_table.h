#pragma once
// The classic marching-cubes case table (Lorensen & Cline 1987): for each of the
// 256 inside/outside patterns of a cell's corners, the triangles to emit.
//
// Numbering. Corner c sits at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1).
// Edges 0-3 run along x at (y, z) = (0,0), (1,0), (0,1), (1,1); edges 4-7 along
// y at (x, z) = (0,0), (1,0), (0,1), (1,1); edges 8-11 along z at (x, y) = (0,0),
// (1,0), (0,1), (1,1). Bit c of a case index is set when corner c is inside
// (value >= iso).
//
// The table is generated, not typed in: on every face the crossing points are
// joined by segments (on a face with two diagonal inside corners, the inside
// corners are cut off separately, which makes neighbouring cells agree and the
// mesh crack-free), the segments are oriented so that the inside lies behind
// the surface, and chained into loops. Each loop is triangulated keeping its
// winding (counter-clockwise seen from the outside) and using no diagonal
// between two points on one cube face, which would lie in the face and be
// shared with the neighbouring cell (a non-manifold edge); of the
// triangulations that qualify, VTK's table's choice of diagonals is taken
// (so that the triangles are the same as VTK's filters give).
#include <array>
#include <cstdint>
#include <vector>

namespace isomesh::mc {

struct CellCase {
  std::uint8_t triangle_count = 0;
  std::array<std::int8_t, 15> edges{};  // 3 edges per triangle; -1 past the end
  std::uint16_t edge_mask = 0;          // bit e set when edge e is crossed
};

// The two corners of edge e (first at the lower coordinate).
std::array<int, 2> edge_corners(int edge);

// The generated 256-entry table (built once, thread-safe).
const std::array<CellCase, 256>& case_table();

// The pieces the tables are made of, shared with the topology-correct mesher.
// Faces 0..5 are x = 0, x = 1, y = 0, y = 1, z = 0, z = 1, corners in cyclic order.
const std::array<std::array<int, 4>, 6>& face_corners();
// The two faces that contain edge e (bit f for face f).
unsigned edge_faces(int edge);
// Faces whose corners alternate inside/outside (bit f for face f).
unsigned ambiguous_faces(int case_index);
// The oriented boundary loops of the surface in a cell, as lists of edges.
// Bit f of `joined_faces` makes ambiguous face f join its inside corners
// (its centre is inside) instead of separating them.
std::vector<std::vector<int>> trace_loops(int case_index, unsigned joined_faces);
// Triangles (edge triples, keeping the loop's winding) of one loop, with as
// few diagonals between two points on one cube face as the loop allows (none
// for every loop of the classic table), then the best worst triangle.
std::vector<std::array<int, 3>> triangulate_loop(const std::vector<int>& loop);
// The loop's triangles as VTK's case table (vtkMarchingCubesTriangleCases,
// behind vtkMarchingCubes and vtkFlyingEdges3D) gives them for this case,
// wound as the loop, when they triangulate exactly this loop with no
// diagonal in a cube face (every loop of every case, for the classic loops);
// else triangulate_loop's. mc's table is made of these, so its triangles
// are VTK's.
std::vector<std::array<int, 3>> triangulate_case_loop(int case_index, const std::vector<int>& loop);

}  // namespace isomesh::mc
