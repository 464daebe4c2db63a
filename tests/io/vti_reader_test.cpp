// VTK XML image data (.vti): volumes written by vtkXMLImageDataWriter in
// every data mode (compressed appended, raw appended, inline binary, ascii),
// with direction matrices and extents not starting at 0, read back exactly;
// the array chosen; and bad files.
#include "volume_test_util.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataWriter.h>

#include <cmath>

namespace isomesh::test {
namespace {

using Vti = VolumeFiles;

vtkSmartPointer<vtkImageData> vtk_volume(int vtk_type, const int extent[6]) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetExtent(const_cast<int*>(extent));
  img->SetSpacing(0.5, 0.25, 2.5);
  img->SetOrigin(-10.5, 20.25, 1e5);
  img->AllocateScalars(vtk_type, 1);
  for (vtkIdType n = 0; n < img->GetNumberOfPoints(); ++n) img->GetPointData()->GetScalars()->SetComponent(n, 0, double(n * 3 - 50));
  return img;
}

void write(vtkImageData* img, const fs::path& p, int mode) {
  auto w = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  w->SetInputData(img);
  w->SetFileName(p.c_str());
  switch (mode) {
    case 0: break;  // VTK's default: appended, base64, zlib-compressed
    case 1: w->SetDataModeToAppended(); w->EncodeAppendedDataOff(); w->SetCompressorTypeToNone(); break;
    case 2: w->SetDataModeToBinary(); w->SetCompressorTypeToNone(); break;
    case 3: w->SetDataModeToAscii(); break;
    case 4: w->SetDataModeToAppended(); w->EncodeAppendedDataOff(); w->SetCompressorTypeToLZ4(); break;
  }
  ASSERT_EQ(w->Write(), 1);
}

// Sample (i, j, k) of ours is VTK's point (extent_min + (i, j, k)), at
// VTK's physical position of that index.
void expect_matches(const DenseVolume& v, vtkImageData* img) {
  int dims[3];
  img->GetDimensions(dims);
  ASSERT_EQ(v.dims(), (Index3{dims[0], dims[1], dims[2]}));
  const int* e = img->GetExtent();
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        int ijk[3] = {e[0] + i, e[2] + j, e[4] + k};
        ASSERT_EQ(v.at(i, j, k), float(img->GetPointData()->GetScalars()->GetComponent(img->ComputePointId(ijk), 0)));
        double world[3];
        img->TransformIndexToPhysicalPoint(ijk[0], ijk[1], ijk[2], world);
        const Vec3 ours = v.geometry().world(i, j, k);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(ours[a], world[a], 1e-9 * (1 + std::abs(world[a]))) << i << j << k;
      }
    }
  }
}

TEST_F(Vti, VtkWriterRoundTripsEveryDataMode) {
  const int extent[6] = {0, 4, 0, 3, 0, 2};
  for (int type : {VTK_SHORT, VTK_FLOAT, VTK_DOUBLE, VTK_UNSIGNED_CHAR, VTK_INT}) {
    auto img = vtk_volume(type, extent);
    if (type == VTK_UNSIGNED_CHAR) {
      for (vtkIdType n = 0; n < 60; ++n) img->GetPointData()->GetScalars()->SetComponent(n, 0, double(n * 4));
    }
    for (int mode = 0; mode < 5; ++mode) {
      SCOPED_TRACE("type " + std::to_string(type) + " mode " + std::to_string(mode));
      write(img, path("v.vti"), mode);
      VolumeInfo info;
      const DenseVolume v = read_volume(path("v.vti"), {}, &info);
      expect_matches(v, img);
      EXPECT_EQ(v.geometry().spacing, Vec3(0.5, 0.25, 2.5));
      EXPECT_EQ(v.geometry().origin, Vec3(-10.5, 20.25, 1e5));
      EXPECT_TRUE(v.geometry().axis_aligned());
      EXPECT_EQ(info.format, "VTK image data");
    }
  }
}

TEST_F(Vti, DirectionsAndExtentsNotAtZero) {
  const int extent[6] = {2, 6, -1, 2, 5, 7};
  auto img = vtk_volume(VTK_SHORT, extent);
  const double c = std::cos(0.3), s = std::sin(0.3);
  const double frames[3][9] = {
      {0, -1, 0, 1, 0, 0, 0, 0, 1},   // i along +y, j along -x (columns are the axes)
      {-1, 0, 0, 0, 1, 0, 0, 0, 1},   // mirrored
      {c, -s, 0, s, c, 0, 0, 0, 1},   // rotated about z
  };
  for (const auto& frame : frames) {
    img->SetDirectionMatrix(frame);
    write(img, path("d.vti"), 0);
    VolumeInfo info;
    const DenseVolume v = read_volume(path("d.vti"), {}, &info);
    expect_matches(v, img);
    for (int a = 0; a < 3; ++a) {
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(v.geometry().axes[a][r], frame[3 * r + a], 1e-15);
    }
  }
  // Exact frames stay exact.
  img->SetDirectionMatrix(frames[0]);
  write(img, path("e.vti"), 1);
  EXPECT_EQ(read_volume(path("e.vti")).geometry().axes, glm::dmat3(Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, 0, 1)));
}

TEST_F(Vti, ActiveScalarsOrTheFirstArray) {
  const int extent[6] = {0, 2, 0, 1, 0, 1};
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetExtent(const_cast<int*>(extent));
  auto first = vtkSmartPointer<vtkFloatArray>::New();
  first->SetName("first");
  auto second = vtkSmartPointer<vtkShortArray>::New();
  second->SetName("density");
  auto vectors = vtkSmartPointer<vtkFloatArray>::New();
  vectors->SetName("velocity");
  vectors->SetNumberOfComponents(3);
  for (vtkIdType n = 0; n < 12; ++n) {
    first->InsertNextValue(float(n) + 0.5f);
    second->InsertNextValue(short(100 + n));
    vectors->InsertNextTuple3(1, 2, 3);
  }
  img->GetPointData()->AddArray(vectors);
  img->GetPointData()->AddArray(first);
  img->GetPointData()->AddArray(second);
  img->GetPointData()->SetActiveScalars("density");
  write(img, path("a.vti"), 0);
  VolumeInfo info;
  const DenseVolume v = read_volume(path("a.vti"), {}, &info);
  EXPECT_EQ(v.at(2, 1, 1), 111.0f);
  EXPECT_EQ(info.sample_type, "int16");
  EXPECT_NE(std::find(info.notes.begin(), info.notes.end(), "point data array 'density'"), info.notes.end());

  // No active scalars: the first array, which has 3 components here.
  img->GetPointData()->SetActiveScalars(nullptr);
  write(img, path("b.vti"), 0);
  expect_error(path("b.vti"), "point data array 'velocity' has 3 components (one expected)");
}

TEST_F(Vti, BadFiles) {
  const int extent[6] = {0, 4, 0, 3, 0, 2};
  write(vtk_volume(VTK_FLOAT, extent), path("raw.vti"), 1);
  write(vtk_volume(VTK_FLOAT, extent), path("zlib.vti"), 0);
  const Bytes raw = read_bytes(path("raw.vti")), packed = read_bytes(path("zlib.vti"));
  auto replaced = [](Bytes b, const std::string& from, const std::string& to) {
    const std::size_t at = b.find(from);
    EXPECT_NE(at, Bytes::npos) << from;
    if (at != Bytes::npos) b.replace(at, from.size(), to);
    return b;
  };
  // Both the WholeExtent and the piece's Extent.
  auto with_extent = [](Bytes b, const std::string& to) {
    for (std::size_t at = b.find("\"0 4 0 3 0 2\""); at != Bytes::npos; at = b.find("\"0 4 0 3 0 2\"", at + 1)) {
      b.replace(at, 13, "\"" + to + "\"");
    }
    return b;
  };
  expect_error(path("missing.vti"), "no such file");
  expect_error(file("empty.vti", ""), "empty file");
  expect_error(file("text.vti", "hello\n"), "not a VTK XML file");
  expect_error(file("poly.vti", replaced(raw, "type=\"ImageData\"", "type=\"PolyData\"")), "a VTK XML file of type 'PolyData', not ImageData");
  expect_error(file("huge.vti", replaced(raw, "WholeExtent=\"0 4 0 3 0 2\"", "WholeExtent=\"0 99999 0 99999 0 99999\"")),
               "is more than 2^36 samples");
  expect_error(file("big.vti", with_extent(raw, "0 4000 0 3000 0 200")),
               "more than the");
  expect_error(file("bigz.vti", with_extent(packed, "0 4000 0 3000 0 200")),
               "more than the");
  expect_error(file("int.vti", replaced(raw, "WholeExtent=\"0 4 0 3 0 2\"", "WholeExtent=\"0 4 0 3 0 99999999999\"")),
               "expected 6 integers");
  expect_error(file("hollow.vti", replaced(raw, "WholeExtent=\"0 4 0 3 0 2\"", "WholeExtent=\"0 4 3 0 0 2\"")), "axis 1 is empty");
  expect_error(file("cut.vti", raw.substr(0, raw.size() - 100)), "expected 240 bytes of data, found");
  expect_error(file("cutz.vti", packed.substr(0, packed.size() - 60)), "characters of compressed data, found");
  expect_error(file("head.vti", raw.substr(0, 200)), "");
  expect_error(file("type.vti", replaced(raw, "type=\"Float32\"", "type=\"String\"")), "type 'String' is not supported");
  expect_error(file("comp.vti", replaced(packed, "vtkZLibDataCompressor", "vtkBogusCompressor")), "unknown compressor");
  expect_error(file("count.vti", with_extent(raw, "0 4 0 3 0 1")),
               "its data header says 240 bytes, the extent and type 160");
  expect_error(file("countz.vti", with_extent(packed, "0 4 0 3 0 1")),
               "its compressed blocks hold 240 bytes, the extent and type 160");
  expect_error(file("offset.vti", replaced(raw, "offset=\"0\"", "offset=\"100000\"")), "is past the end of the file");
  expect_error(file("nodata.vti", replaced(raw, "<DataArray", "<NotAnArray")), "no point data array");
  expect_error(file("piece.vti", replaced(raw, "<Piece Extent=\"0 4 0 3 0 2\"", "<Piece Extent=\"0 4 0 3 0 1\"")),
               "the piece's Extent '0 4 0 3 0 1' is not the WholeExtent '0 4 0 3 0 2'");
  expect_error(file("pieces.vti", replaced(raw, "</Piece>", "</Piece><Piece Extent=\"0 4 0 3 0 2\"></Piece>")),
               "several pieces");
  expect_error(file("endian.vti", replaced(raw, "LittleEndian", "MiddleEndian")), "unknown byte_order 'MiddleEndian'");
  expect_error(file("header.vti", replaced(raw, "UInt32", "UInt16")), "unknown header_type 'UInt16'");
  // Compressed data whose blocks are damaged: zlib fails inside VTK.
  Bytes damaged = packed;
  const std::size_t start = damaged.find("_", damaged.find("<AppendedData")) + 40;
  for (std::size_t n = start; n < start + 40 && n < damaged.size() - 20; ++n) damaged[n] = 'A';
  expect_error(file("damaged.vti", damaged), "Zlib error while uncompressing data. (VTK's vtkXMLImageDataReader)");
}

TEST_F(Vti, DamagedFilesOnlyEverThrowInputError) {
  const int extent[6] = {0, 4, 0, 3, 0, 2};
  write(vtk_volume(VTK_SHORT, extent), path("valid.vti"), 0);
  expect_damage_is_input_error(path("valid.vti"), 300, 3);
  write(vtk_volume(VTK_SHORT, extent), path("validraw.vti"), 1);
  expect_damage_is_input_error(path("validraw.vti"), 300, 4);
  write(vtk_volume(VTK_FLOAT, extent), path("validinline.vti"), 2);
  expect_damage_is_input_error(path("validinline.vti"), 300, 5);
  write(vtk_volume(VTK_FLOAT, extent), path("validascii.vti"), 3);
  expect_damage_is_input_error(path("validascii.vti"), 300, 6);
}

}  // namespace
}  // namespace isomesh::test

namespace isomesh::test {
namespace {

TEST_F(Vti, InlineDataThatDisagreesWithTheExtent) {
  const int extent[6] = {0, 4, 0, 3, 0, 2};
  write(vtk_volume(VTK_SHORT, extent), path("ascii.vti"), 3);
  write(vtk_volume(VTK_SHORT, extent), path("binary.vti"), 2);
  Bytes ascii = read_bytes(path("ascii.vti"));
  // Drop the last value ("127", the 60th: 59 * 3 - 50).
  const std::size_t last = ascii.rfind("127");
  ASSERT_NE(last, Bytes::npos);
  ascii.erase(last, 3);
  expect_error(file("ascii-short.vti", ascii), "point data array 'ImageScalars': the text data holds 59 values, expected 60");
  Bytes binary = read_bytes(path("binary.vti"));
  const std::size_t end = binary.find("</DataArray>");
  ASSERT_NE(end, Bytes::npos);
  std::size_t cut = end;
  while (cut > 0 && (binary[cut - 1] == ' ' || binary[cut - 1] == '\n')) --cut;
  binary.erase(cut - 8, 8);  // 8 base64 characters: 6 bytes, 3 samples
  expect_error(file("binary-short.vti", binary), "characters of base64 data, found");
}

}  // namespace
}  // namespace isomesh::test
