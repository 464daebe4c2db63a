// Legacy VTK STRUCTURED_POINTS (.vtk): volumes written by VTK's
// vtkStructuredPointsWriter and vtkDataSetWriter (binary and ASCII) read
// back exactly; hand-written headers; and bad files.
#include "volume_test_util.h"
#include "vtk_image_match.h"

#include <vtkDataArray.h>
#include <vtkDataSetWriter.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredPoints.h>
#include <vtkStructuredPointsWriter.h>

namespace isomesh::test {
namespace {

using VtkLegacy = VolumeFiles;

vtkSmartPointer<vtkStructuredPoints> vtk_volume(int vtk_type) {
  auto img = vtkSmartPointer<vtkStructuredPoints>::New();
  img->SetDimensions(5, 4, 3);
  img->SetSpacing(0.5, 0.25, 2.5);
  img->SetOrigin(-10.5, 20.25, 1e5);
  img->AllocateScalars(vtk_type, 1);
  for (vtkIdType n = 0; n < 60; ++n) img->GetPointData()->GetScalars()->SetComponent(n, 0, double(n * 3 - 50));
  return img;
}

TEST_F(VtkLegacy, VtkWritersRoundTripBinaryAndAscii) {
  for (int type : {VTK_SHORT, VTK_FLOAT, VTK_DOUBLE, VTK_UNSIGNED_CHAR, VTK_INT, VTK_UNSIGNED_SHORT}) {
    auto img = vtk_volume(type);
    if (type == VTK_UNSIGNED_CHAR || type == VTK_UNSIGNED_SHORT) {
      for (vtkIdType n = 0; n < 60; ++n) img->GetPointData()->GetScalars()->SetComponent(n, 0, double(n * 4));
    }
    for (bool binary : {true, false}) {
      SCOPED_TRACE("type " + std::to_string(type) + (binary ? " binary" : " ascii"));
      auto w = vtkSmartPointer<vtkStructuredPointsWriter>::New();
      w->SetInputData(img);
      w->SetFileName(path("sp.vtk").c_str());
      if (binary) w->SetFileTypeToBinary();
      ASSERT_EQ(w->Write(), 1);
      VolumeInfo info;
      expect_matches(read_volume(path("sp.vtk"), {}, &info), img);
      EXPECT_EQ(info.format, "VTK legacy");
      auto d = vtkSmartPointer<vtkDataSetWriter>::New();
      d->SetInputData(img);
      d->SetFileName(path("ds.vtk").c_str());
      if (binary) d->SetFileTypeToBinary();
      ASSERT_EQ(d->Write(), 1);
      expect_matches(read_volume(path("ds.vtk")), img);
    }
  }
}

const std::string kHead = "# vtk DataFile Version 3.0\nmade by hand\nBINARY\nDATASET STRUCTURED_POINTS\n";

TEST_F(VtkLegacy, HandWrittenHeaders) {
  // Big-endian shorts, ASPECT_RATIO for SPACING, a negative spacing mirrors.
  const std::vector<std::int16_t> values = {-300, -1, 0, 1, 2, 32767};
  const fs::path p = file("h.vtk", kHead + "DIMENSIONS 3 2 1\nASPECT_RATIO 0.5 -2 1\nORIGIN 1 2 3\nPOINT_DATA 6\n"
                                           "SCALARS density short 1\nLOOKUP_TABLE default\n" + bytes_of(values, std::endian::big));
  VolumeInfo info;
  const DenseVolume v = read_volume(p, {}, &info);
  EXPECT_EQ(v.dims(), (Index3{3, 2, 1}));
  for (std::size_t n = 0; n < 6; ++n) EXPECT_EQ(v.data()[n], float(values[n]));
  EXPECT_EQ(v.geometry().spacing, Vec3(0.5, 2, 1));
  EXPECT_EQ(v.geometry().axes, glm::dmat3(Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)));
  EXPECT_EQ(v.geometry().world(2, 1, 0), Vec3(2, 0, 3));
  EXPECT_EQ(info.sample_type, "int16");
  EXPECT_NE(std::find(info.notes.begin(), info.notes.end(), "point data scalars 'density'"), info.notes.end());
}

TEST_F(VtkLegacy, BadFiles) {
  const Bytes eight = bytes_of(std::vector<float>(8, 1.5f), std::endian::big);
  auto head = [](const std::string& dims, const std::string& points, const std::string& scalars) {
    return kHead + "DIMENSIONS " + dims + "\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA " + points + "\n" + scalars + "\n";
  };
  const std::string floats = "SCALARS s float\nLOOKUP_TABLE default";
  expect_error(path("missing.vtk"), "no such file");
  expect_error(file("empty.vtk", ""), "empty file");
  expect_error(file("text.vtk", "hello\nworld\n"), "not a legacy VTK file");
  expect_error(file("poly.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 0 float\n"),
               "a legacy VTK POLYDATA file, not STRUCTURED_POINTS");
  expect_error(file("enc.vtk", "# vtk DataFile Version 3.0\nx\nHEX\nDATASET STRUCTURED_POINTS\n"), "expected ASCII or BINARY, found 'HEX'");
  expect_error(file("zero.vtk", head("2 0 2", "0", floats)), "DIMENSIONS: axis 1 has size 0");
  expect_error(file("neg.vtk", head("2 -2 2", "8", floats)), "DIMENSIONS: bad size '-2'");
  expect_error(file("huge.vtk", head("100000 100000 100000", "1000000000000000", floats)), "is more than 2^36 samples");
  expect_error(file("over.vtk", head("3000000000 1 1", "3000000000", floats)), "DIMENSIONS: bad size");
  expect_error(file("count.vtk", head("2 2 2", "9", floats) + eight), "POINT_DATA 9 does not match DIMENSIONS (8 points)");
  expect_error(file("short.vtk", head("2 2 2", "8", floats) + eight.substr(0, 20)), "expected 32 bytes of data (2 x 2 x 2 float), found 20");
  expect_error(file("big.vtk", head("200 200 200", "8000000", floats) + eight), "expected 32000000 bytes of data");
  expect_error(file("type.vtk", head("2 2 2", "8", "SCALARS s bit\nLOOKUP_TABLE default") + eight), "SCALARS type 'bit' is not supported");
  expect_error(file("comp.vtk", head("2 2 2", "8", "SCALARS s float 3\nLOOKUP_TABLE default") + eight), "has 3 components (one expected)");
  expect_error(file("vec.vtk", head("2 2 2", "8", "VECTORS v float") + eight), "the first point data is 'VECTORS', expected SCALARS");
  expect_error(file("lut.vtk", head("2 2 2", "8", "SCALARS s float\nCOLOR_SCALARS c 3") + eight), "expected LOOKUP_TABLE");
  expect_error(file("rgb.vtk", head("2 2 2", "8", "COLOR_SCALARS c 3") + eight), "COLOR_SCALARS 'c' has 3 components");
  expect_error(file("rgbshort.vtk", head("2 2 2", "8", "COLOR_SCALARS c 1") + Bytes(7, '\x01')), "expected 8 bytes of data");
  expect_error(file("field.vtk", kHead + "FIELD FieldData 1\nTIME 1 1 double\n" + eight), "FIELD before the point data is not supported");
  expect_error(file("nodims.vtk", kHead + "SPACING 1 1 1\nPOINT_DATA 8\n" + floats + "\n" + eight), "no DIMENSIONS before POINT_DATA");
  expect_error(file("spacing.vtk", kHead + "DIMENSIONS 2 2 2\nSPACING 1 0 1\n"), "SPACING: a spacing of 0");
  expect_error(file("cut.vtk", kHead + "DIMENSIONS 2 2 2\n"), "the header ends before POINT_DATA");
  // ASCII data: too short for the count, and values that do not parse.
  const std::string ascii_head = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                                 "SPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE default\n";
  expect_error(file("few.vtk", ascii_head + "1 2 3\n"), "too short for 2 x 2 x 2 float values");
  // Long enough, but seven values (VTK only warns and fills in zeros), or words.
  expect_error(file("seven.vtk", ascii_head + "1 2 3 4 5 6 7" + std::string(20, ' ') + "\n"), "the text data holds 7 values, expected 8");
  expect_error(file("words.vtk", ascii_head + "1 2 3 4 five six seven eight\n"), "value 4 'five' is not a number (float)");
}

TEST_F(VtkLegacy, DamagedFilesOnlyEverThrowInputError) {
  for (bool binary : {true, false}) {
    auto w = vtkSmartPointer<vtkStructuredPointsWriter>::New();
    w->SetInputData(vtk_volume(VTK_FLOAT));
    const fs::path p = path(binary ? "valid-binary.vtk" : "valid-ascii.vtk");
    w->SetFileName(p.c_str());
    if (binary) w->SetFileTypeToBinary();
    ASSERT_EQ(w->Write(), 1);
    expect_damage_is_input_error(p, 300, binary ? 7 : 8);
  }
}

}  // namespace
}  // namespace isomesh::test
