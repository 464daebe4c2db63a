#pragma once
// Surfaces of a label map (a segmentation: an integer per sample), every
// label at once in one pass over the volume.
//
// label_surfaces: discrete marching cubes. Each selected label L gets the
// classic marching-cubes surface of the samples equal to L (mc's table, so
// the triangles of vtkDiscreteFlyingEdges3D and of mc on the 0/1 field of L
// at 0.5), vertices at edge midpoints, closed and manifold where L does not
// reach the volume's border. Two labels that touch each get their own copy of
// the interface, with their own vertices.
//
// label_interfaces: the interfaces between materials (the selected labels,
// and everything else as the background), each emitted once, as
// SurfaceNets make them (Gibson 1998; Frisken 2022, "SurfaceNets for
// multi-label segmentations with preservation of sharp boundaries"): one
// vertex in every cell whose corners hold two or more materials, one quad
// (two triangles) across every grid edge between two materials, joining the
// vertices of the four cells around it. Unsmoothed, each vertex sits at its
// cell's centre and the quads are the faces between the voxels: each
// material's surface encloses exactly its voxels. Junction curves where three
// or more materials meet are edges shared by their interfaces (non-manifold
// there, by nature). Smoothing relaxes the vertices, each kept inside its own
// cell: vertices with two materials in their cell move towards their
// neighbours; those on a junction (three or more) only along it, towards
// neighbours with as many materials; corners of four or more stay.
//
// Samples are read at their stored type; float samples must hold integers.
// Throws InputError for samples that are not integer labels.
#include "isomesh/core/progress.h"
#include "isomesh/mesh/labeled_mesh.h"
#include "isomesh/volume/sample_volume.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace isomesh {

struct LabelOptions {
  // The labels to mesh; nullopt: every label the volume holds but the background.
  std::optional<std::vector<Label>> labels;
  Label background = 0;
  ProgressCallback progress;
};

LabeledMesh label_surfaces(const SampleVolume& volume, const LabelOptions& options = {});

struct InterfaceOptions {
  int smoothing_iterations = 0;  // 0: unsmoothed (voxel faces)
  double relaxation = 0.5;       // fraction of the way to the neighbours' mean per iteration, in (0, 1]
};

// Figures of the interface mesh known from the volume, without measuring
// the mesh (which takes a few times its memory).
struct InterfaceCounts {
  // Mesh edges shared by three or more triangles: where three or more
  // materials meet (junction curves), or two meet diagonally across a cell
  // face (a checkerboard face). measure_mesh's non_manifold_edges.
  std::size_t junction_edges = 0;
};

LabeledMesh label_interfaces(const SampleVolume& volume, const LabelOptions& options = {},
                             const InterfaceOptions& interface = {}, InterfaceCounts* counts = nullptr);

// How many samples hold each label, ascending by label (every label present,
// selected or not).
struct LabelCount {
  Label label = 0;
  std::uint64_t samples = 0;
};
std::vector<LabelCount> label_counts(const SampleVolume& volume);

}  // namespace isomesh
