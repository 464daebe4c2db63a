#include "isomesh/io/vtk_polydata.h"

#include "isomesh/core/error.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <string>

namespace isomesh {
namespace {

// Builds the polydata from per-vertex and per-triangle accessors; the points
// at the source's own precision (VTK_FLOAT or VTK_DOUBLE).
template <typename Point, typename Normal, typename Corner>
vtkSmartPointer<vtkPolyData> make_polydata(std::size_t nv, std::size_t nt, int point_type, bool normals, Point point, Normal normal,
                                           Corner corner) {
  vtkNew<vtkPoints> points;
  points->SetDataType(point_type);
  points->SetNumberOfPoints(vtkIdType(nv));
  vtkNew<vtkFloatArray> nrm;
  if (normals) {
    nrm->SetName("Normals");
    nrm->SetNumberOfComponents(3);
    nrm->SetNumberOfTuples(vtkIdType(nv));
  }
  for (std::size_t v = 0; v < nv; ++v) {
    const Vec3 p = point(v);
    points->SetPoint(vtkIdType(v), p.x, p.y, p.z);
    if (normals) {
      const Vec3f n = normal(v);
      nrm->SetTypedTuple(vtkIdType(v), &n.x);
    }
  }
  // Offsets and connectivity in VTK 9's layout: triangle t has corners 3t..3t+2.
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(vtkIdType(nt + 1));
  connectivity->SetNumberOfValues(vtkIdType(3 * nt));
  for (std::size_t t = 0; t <= nt; ++t) offsets->SetValue(vtkIdType(t), vtkIdType(3 * t));
  for (std::size_t t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c) connectivity->SetValue(vtkIdType(3 * t + std::size_t(c)), vtkIdType(corner(t, c)));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(cells);
  if (normals) pd->GetPointData()->SetNormals(nrm);
  return pd;
}

}  // namespace

vtkSmartPointer<vtkPolyData> to_polydata(const IndexedMesh& mesh) {
  return make_polydata(
      mesh.positions.size(), mesh.triangles.size(), VTK_FLOAT, mesh.normals.size() == mesh.positions.size() && !mesh.normals.empty(),
      [&](std::size_t v) { return Vec3(mesh.positions[v]); }, [&](std::size_t v) { return mesh.normals[v]; },
      [&](std::size_t t, int c) { return mesh.triangles[t][std::size_t(c)]; });
}

vtkSmartPointer<vtkPolyData> to_polydata(const TriMesh& mesh) {
  std::vector<std::array<int, 3>> faces;
  faces.reserve(mesh.n_faces());
  for (const auto f : mesh.faces()) {
    std::array<int, 3> tri{};
    int c = 0;
    for (const auto v : f.vertices()) tri[std::size_t(c++)] = v.idx();
    faces.push_back(tri);
  }
  return make_polydata(
      mesh.n_vertices(), faces.size(), VTK_DOUBLE, mesh.has_vertex_normals(),
      [&](std::size_t v) {
        const auto& p = mesh.point(OpenMesh::VertexHandle(int(v)));
        return Vec3(p[0], p[1], p[2]);
      },
      [&](std::size_t v) {
        const auto& n = mesh.normal(OpenMesh::VertexHandle(int(v)));
        return Vec3f(float(n[0]), float(n[1]), float(n[2]));
      },
      [&](std::size_t t, int c) { return faces[t][std::size_t(c)]; });
}

IndexedMesh indexed_from_polydata(vtkPolyData& pd) {
  IndexedMesh mesh;
  const vtkIdType np = pd.GetNumberOfPoints();
  mesh.positions.resize(std::size_t(np));
  for (vtkIdType v = 0; v < np; ++v) {
    double p[3];
    pd.GetPoint(v, p);
    mesh.positions[std::size_t(v)] = Vec3f(float(p[0]), float(p[1]), float(p[2]));
  }
  vtkDataArray* n = pd.GetPointData()->GetNormals();
  if (n && n->GetNumberOfComponents() == 3 && n->GetNumberOfTuples() == np) {
    mesh.normals.resize(std::size_t(np));
    for (vtkIdType v = 0; v < np; ++v) {
      double t[3];
      n->GetTuple(v, t);
      mesh.normals[std::size_t(v)] = Vec3f(float(t[0]), float(t[1]), float(t[2]));
    }
  }
  if (pd.GetNumberOfVerts() || pd.GetNumberOfLines() || pd.GetNumberOfStrips())
    throw InputError("polydata: only triangles are supported (found vertices, lines or strips)");
  vtkCellArray* polys = pd.GetPolys();
  mesh.triangles.resize(std::size_t(polys->GetNumberOfCells()));
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  std::size_t t = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++t) {
    if (npts != 3) throw InputError("polydata: cell " + std::to_string(t) + " has " + std::to_string(npts) + " points, not 3");
    mesh.triangles[t] = {VertexId(ids[0]), VertexId(ids[1]), VertexId(ids[2])};
  }
  return mesh;
}

}  // namespace isomesh
