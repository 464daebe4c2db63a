#include "isomesh/io/vtk_polydata.h"

#include "isomesh/core/error.h"
#include "isomesh/field/scene.h"
#include "isomesh/io/mesh_writer.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/voxelizer.h"
#include "scratch_folder.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

using namespace isomesh;

namespace {

IndexedMesh torus_mesh() {
  const Scene s = builtin_scene("torus");
  return extract_isosurface(voxelize(*s.field, s.bounds, {24, 0.0}), s.iso, MeshMethod::mc33);
}

void expect_same(const IndexedMesh& a, const IndexedMesh& b, bool normals) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t v = 0; v < a.positions.size(); ++v) EXPECT_EQ(a.positions[v], b.positions[v]) << v;
  for (std::size_t t = 0; t < a.triangles.size(); ++t) EXPECT_EQ(a.triangles[t], b.triangles[t]) << t;
  ASSERT_EQ(b.normals.size(), normals ? a.normals.size() : 0u);
  for (std::size_t v = 0; v < b.normals.size(); ++v) EXPECT_EQ(a.normals[v], b.normals[v]) << v;
}

}  // namespace

TEST(VtkPolyData, IndexedAndOpenMeshMeshesRoundTripExactly) {
  IndexedMesh m = torus_mesh();
  ASSERT_GT(m.triangles.size(), 500u);
  m.positions[0] += Vec3f(1e6f);  // a large coordinate keeps every bit of its float
  vtkSmartPointer<vtkPolyData> pd = to_polydata(m);
  EXPECT_EQ(pd->GetNumberOfPoints(), vtkIdType(m.positions.size()));
  EXPECT_EQ(pd->GetNumberOfPolys(), vtkIdType(m.triangles.size()));
  EXPECT_EQ(pd->GetPoints()->GetDataType(), VTK_FLOAT);  // the positions as stored
  expect_same(m, indexed_from_polydata(*pd), true);
  // The OpenMesh mesh gives the same polydata.
  const TriMesh tm = to_trimesh(m);
  const IndexedMesh back = indexed_from_polydata(*to_polydata(tm));
  ASSERT_EQ(back.triangles.size(), m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) EXPECT_EQ(back.triangles[t], m.triangles[t]);
  for (std::size_t v = 0; v < m.positions.size(); ++v) EXPECT_EQ(back.positions[v], m.positions[v]);
}

TEST(VtkPolyData, NonTrianglesAreRejected) {
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 4; ++i) pts->InsertNextPoint(i, i * i, 0);
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> quads;
  const vtkIdType quad[4] = {0, 1, 2, 3};
  quads->InsertNextCell(4, quad);
  pd->SetPolys(quads);
  EXPECT_THROW(indexed_from_polydata(*pd), InputError);
}

TEST(VtkPolyData, VtpFilesReadBackThroughVtk) {
  test::ScratchFolder dir("vtp");
  const IndexedMesh m = torus_mesh();
  const TriMesh tm = to_trimesh(m);
  for (const bool ascii : {false, true})
    for (const bool normals : {true, false}) {
      const auto path = dir.dir() / "t.vtp";
      write_mesh(path, tm, {ascii, normals});
      vtkNew<vtkXMLPolyDataReader> reader;
      reader->SetFileName(path.string().c_str());
      reader->Update();
      vtkPolyData* pd = reader->GetOutput();
      const IndexedMesh back = indexed_from_polydata(*pd);
      ASSERT_EQ(back.triangles.size(), m.triangles.size());
      for (std::size_t t = 0; t < m.triangles.size(); ++t) ASSERT_EQ(back.triangles[t], m.triangles[t]);
      for (std::size_t v = 0; v < m.positions.size(); ++v) {
        // Text keeps VTK's printed precision; binary every bit.
        if (ascii) ASSERT_NEAR(glm::length(Vec3(back.positions[v]) - Vec3(m.positions[v])), 0.0, 1e-9);
        else ASSERT_EQ(back.positions[v], m.positions[v]);
      }
      EXPECT_EQ(back.normals.size(), normals ? m.positions.size() : 0u) << ascii;
      std::filesystem::remove(path);
    }
  EXPECT_THROW(write_mesh(dir.dir() / "missing" / "t.vtp", tm), OutputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.dir()));
}
