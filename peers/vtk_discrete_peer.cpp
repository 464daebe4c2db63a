#include "vtk_discrete_peer.h"

#include "isomesh/io/vtk_polydata.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkDiscreteMarchingCubes.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace isomesh::peers {

struct VtkDiscreteSurfaces::Impl {
  GridGeometry geometry;
  vtkSmartPointer<vtkImageData> image;
  vtkSmartPointer<vtkDiscreteFlyingEdges3D> flying;
  vtkSmartPointer<vtkDiscreteMarchingCubes> marching;
  vtkPolyData* output = nullptr;
  // The stored sample values VTK must contour for each label value: for
  // integers the stored s whose value (value_table) is the label, for floats
  // the label itself.
  std::map<float, std::vector<double>> stored_of_value;
  bool is_float = false;
  std::vector<std::int32_t> triangle_labels;
};

namespace {

// VTK's array over the stored samples, borrowed (save = 1: VTK must not free them).
template <typename T>
vtkSmartPointer<vtkDataArray> borrowed_array(const T* samples, std::size_t count) {
  auto array = vtkSmartPointer<vtkAOSDataArrayTemplate<T>>::New();
  array->SetArray(const_cast<T*>(samples), vtkIdType(count), 1);
  array->SetName("labels");
  return array;
}

}  // namespace

VtkDiscreteSurfaces::VtkDiscreteSurfaces(const SampleVolume& labels, VtkDiscreteFilter filter)
    : impl_(std::make_unique<Impl>()) {
  const GridGeometry& g = labels.geometry();
  for (const Index n : g.dims)
    if (n <= 0 || n > std::numeric_limits<int>::max()) throw std::invalid_argument("VTK discrete peer: bad volume dims");
  impl_->geometry = g;
  impl_->is_float = labels.is_float();
  // VTK works in index space (spacing 1, origin 0); mesh() maps its points
  // through the volume's geometry, so rotated and mirrored grids come out
  // right whatever these filters do with vtkImageData's direction matrix.
  impl_->image = vtkSmartPointer<vtkImageData>::New();
  impl_->image->SetDimensions(int(g.nx()), int(g.ny()), int(g.nz()));
  impl_->image->SetSpacing(1.0, 1.0, 1.0);
  impl_->image->SetOrigin(0.0, 0.0, 0.0);
  vtkSmartPointer<vtkDataArray> scalars = labels.visit([&](auto reader) {
    using T = std::remove_const_t<std::remove_pointer_t<decltype(reader.samples)>>;
    if constexpr (!std::is_same_v<T, float>) {
      constexpr int lowest = int(std::numeric_limits<T>::lowest());
      const std::vector<float>& table = labels.value_table();
      for (std::size_t i = 0; i < table.size(); ++i) impl_->stored_of_value[table[i]].push_back(double(int(i) + lowest));
    }
    return borrowed_array(reader.samples, labels.size());
  });
  impl_->image->GetPointData()->SetScalars(scalars);

  if (filter == VtkDiscreteFilter::flying_edges) {
    impl_->flying = vtkSmartPointer<vtkDiscreteFlyingEdges3D>::New();
    impl_->flying->SetInputData(impl_->image);
    impl_->flying->SetComputeNormals(false);
    impl_->flying->SetComputeGradients(false);
    impl_->flying->SetComputeScalars(true);
    impl_->flying->SetInterpolateAttributes(false);
  } else {
    impl_->marching = vtkSmartPointer<vtkDiscreteMarchingCubes>::New();
    impl_->marching->SetInputData(impl_->image);
    impl_->marching->SetComputeNormals(false);
    impl_->marching->SetComputeGradients(false);
    impl_->marching->SetComputeScalars(true);
    impl_->marching->SetComputeAdjacentScalars(false);
  }
}

VtkDiscreteSurfaces::~VtkDiscreteSurfaces() = default;

DiscreteResult VtkDiscreteSurfaces::run(const std::vector<std::int32_t>& labels) {
  DiscreteResult result;
  impl_->output = nullptr;
  impl_->triangle_labels.clear();

  // Contour values: the stored values of each label, each label once.
  std::map<double, std::int32_t> label_of_stored;
  for (const std::int32_t label : labels) {
    result.triangles_per_label[label] = 0;
    if (impl_->is_float) {
      label_of_stored.emplace(double(float(label)), label);
    } else {
      const auto it = impl_->stored_of_value.find(float(label));
      if (it == impl_->stored_of_value.end()) continue;  // no sample can hold it
      for (const double s : it->second) label_of_stored.emplace(s, label);
    }
  }
  if (label_of_stored.empty()) return result;

  vtkPolyDataAlgorithm* algorithm = impl_->flying ? static_cast<vtkPolyDataAlgorithm*>(impl_->flying)
                                                  : static_cast<vtkPolyDataAlgorithm*>(impl_->marching);
  int i = 0;
  if (impl_->flying) {
    impl_->flying->SetNumberOfContours(int(label_of_stored.size()));
    for (const auto& entry : label_of_stored) impl_->flying->SetValue(i++, entry.first);
  } else {
    impl_->marching->SetNumberOfContours(int(label_of_stored.size()));
    for (const auto& entry : label_of_stored) impl_->marching->SetValue(i++, entry.first);
  }
  algorithm->Modified();
  const auto start = std::chrono::steady_clock::now();
  algorithm->Update();
  result.filter_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  impl_->output = algorithm->GetOutput();

  // Which label a triangle belongs to, with ComputeScalars on:
  // vtkDiscreteMarchingCubes writes each triangle's label as cell data (its
  // points are merged, so one point can sit on surfaces of two labels);
  // vtkDiscreteFlyingEdges3D writes it as point data, each label having its
  // own points, so a triangle's label is that of any of its vertices (all
  // three are checked to agree).
  vtkPolyData* out = impl_->output;
  vtkCellArray* polys = out->GetPolys();
  const vtkIdType count = polys->GetNumberOfCells();
  vtkDataArray* cell_scalars = out->GetCellData()->GetScalars();
  vtkDataArray* point_scalars = out->GetPointData()->GetScalars();
  if (cell_scalars && cell_scalars->GetNumberOfTuples() != count) cell_scalars = nullptr;
  if (count > 0 && !cell_scalars && !point_scalars)
    throw std::runtime_error("VTK discrete peer: no label scalars on the output");
  auto label_of = [&](double stored) {
    const auto it = label_of_stored.find(stored);
    if (it == label_of_stored.end()) throw std::runtime_error("VTK discrete peer: a triangle of a label not asked for");
    return it->second;
  };
  impl_->triangle_labels.reserve(std::size_t(count));
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids); ++cell) {
    if (n != 3) throw std::runtime_error("VTK discrete peer: non-triangle cell");
    std::int32_t label = 0;
    if (cell_scalars) {
      label = label_of(cell_scalars->GetTuple1(cell));
    } else {
      const double s = point_scalars->GetTuple1(ids[0]);
      if (point_scalars->GetTuple1(ids[1]) != s || point_scalars->GetTuple1(ids[2]) != s)
        throw std::runtime_error("VTK discrete peer: a triangle's vertices carry different labels");
      label = label_of(s);
    }
    impl_->triangle_labels.push_back(label);
    ++result.triangles_per_label[label];
  }
  result.triangles = std::size_t(count);
  return result;
}

IndexedMesh VtkDiscreteSurfaces::mesh() const {
  if (!impl_->output) return {};
  // io's conversion back from VTK (triangles only), then into the world.
  IndexedMesh m = indexed_from_polydata(*impl_->output);
  const GridGeometry& g = impl_->geometry;
  for (Vec3f& p : m.positions) p = Vec3f(g.world(p.x, p.y, p.z));
  // VTK's triangles face out of their label in index space (as ours do); a
  // mirrored grid turns that inward in the world, so the winding is flipped
  // there to keep them outward.
  if (glm::determinant(g.axes) < 0.0)
    for (Triangle& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

const std::vector<std::int32_t>& VtkDiscreteSurfaces::triangle_labels() const { return impl_->triangle_labels; }

}  // namespace isomesh::peers
