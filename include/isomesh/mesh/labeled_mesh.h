#pragma once
// A mesh whose triangles belong to labels of a label map: the surfaces of
// several labels in one mesh (a triangle of label L winds counter-clockwise
// seen from outside L), or the interfaces between labels (a triangle between
// L and M winds so that its normal points from L into M, and is the surface
// of both: of L as it is, of M reversed).
#include "isomesh/mesh/indexed_mesh.h"

#include <cstdint>
#include <vector>

namespace isomesh {

using Label = std::int32_t;

struct LabeledMesh {
  IndexedMesh mesh;
  // Per triangle: the label behind it (its normal points out of this label).
  MeshBuffer<Label> inside;
  // Interfaces only, per triangle: the label in front of it. Empty for the
  // surfaces of single labels.
  MeshBuffer<Label> outside;

  bool interfaces() const { return !outside.empty(); }
};

// The surface of one label taken out of the mesh: its triangles, wound
// outward from it (interface triangles with the label in front reversed),
// with only the vertices they use, in their first-use order.
IndexedMesh label_surface(const LabeledMesh& mesh, Label label);

// Every label the triangles name (inside and outside), ascending.
std::vector<Label> labels_in(const LabeledMesh& mesh);

// Per label: triangles, area, and the volume its surface encloses (signed,
// by the divergence theorem about `centre`, interface triangles counted for
// both of their labels with opposite signs): the figures of label_surface
// without building it.
struct LabelFigures {
  Label label = 0;
  std::size_t triangles = 0;
  double area = 0.0;
  double volume = 0.0;
};
std::vector<LabelFigures> label_figures(const LabeledMesh& mesh, const Vec3& centre);

// Which triangles make each label's surface, found in one pass: labels[n]'s
// are triangles[start[n] .. start[n + 1]), each a triangle index with bit 31
// set where it is reversed (an interface triangle with the label in front).
struct LabelTriangles {
  std::vector<Label> labels;  // ascending
  std::vector<std::size_t> start;
  MeshBuffer<std::uint32_t> triangles;
  static constexpr std::uint32_t kReversed = 1u << 31;
};
LabelTriangles triangles_by_label(const LabeledMesh& mesh);
// The surface of labels[n], as label_surface gives it.
IndexedMesh label_surface(const LabeledMesh& mesh, const LabelTriangles& index, std::size_t n);

// The triangles reordered by their labels (inside, then outside), keeping
// their order within a pair: files that group faces (OBJ) then name each
// group once.
void sort_by_label(LabeledMesh& mesh);

}  // namespace isomesh
