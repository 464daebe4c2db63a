// MetaImage: volumes written by VTK's vtkMetaImageWriter (.mha, .mhd + .raw,
// .mhd + .zraw) read back exactly; hand-written headers for what that writer
// cannot set (TransformMatrix, big-endian data, HeaderSize, scaling); and
// every kind of bad file.
#include "volume_test_util.h"

#include <limits>
#include "vtk_image_match.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkMetaImageWriter.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <cstdint>

namespace isomesh::test {
namespace {

using MetaImage = VolumeFiles;

// A 5 x 4 x 3 volume of distinct values, spacing and origin not 1 and 0.
vtkSmartPointer<vtkImageData> vtk_volume(int vtk_type) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(5, 4, 3);
  img->SetSpacing(0.5, 0.25, 2.5);
  img->SetOrigin(-10.5, 20.25, 1e5);
  img->AllocateScalars(vtk_type, 1);
  for (vtkIdType n = 0; n < 60; ++n) img->GetPointData()->GetScalars()->SetComponent(n, 0, double(n * 7 - 100));
  return img;
}

TEST_F(MetaImage, VtkWriterRoundTripsMhaMhdAndCompressed) {
  struct Case {
    int type;
    const char* sample_type;
  };
  for (const Case c : {Case{VTK_SHORT, "int16"}, Case{VTK_FLOAT, "float32"}, Case{VTK_UNSIGNED_CHAR, "uint8"},
                       Case{VTK_DOUBLE, "float64"}, Case{VTK_UNSIGNED_SHORT, "uint16"}, Case{VTK_INT, "int32"}}) {
    SCOPED_TRACE(c.sample_type);
    auto img = vtk_volume(c.type);
    if (c.type == VTK_UNSIGNED_CHAR || c.type == VTK_UNSIGNED_SHORT) {
      for (vtkIdType n = 0; n < 60; ++n) img->GetPointData()->GetScalars()->SetComponent(n, 0, double(n * 4));
    }
    auto w = vtkSmartPointer<vtkMetaImageWriter>::New();
    w->SetInputData(img);
    w->SetCompression(false);
    w->SetFileName(path("a.mha").c_str());
    w->Write();
    w->SetFileName(path("b.mhd").c_str());
    w->SetRAWFileName(path("b.raw").c_str());
    w->Write();
    w->SetCompression(true);
    w->SetFileName(path("c.mhd").c_str());
    w->SetRAWFileName(path("c.zraw").c_str());
    w->Write();

    VolumeInfo info;
    expect_matches(read_volume(path("a.mha"), {}, &info), img);
    EXPECT_EQ(info.format, "MetaImage");
    EXPECT_EQ(info.sample_type, c.sample_type);
    EXPECT_EQ(info.files, std::vector<fs::path>{path("a.mha")});
    expect_matches(read_volume(path("b.mhd"), {}, &info), img);
    EXPECT_EQ(info.files, (std::vector<fs::path>{path("b.mhd"), path("b.raw")}));
    expect_matches(read_volume(path("c.mhd"), {}, &info), img);
    EXPECT_EQ(info.files, (std::vector<fs::path>{path("c.mhd"), path("c.zraw")}));
  }
}

// A header by hand: 3 x 2 x 2 samples.
std::string header(const std::string& extra, const std::string& type = "MET_SHORT", const std::string& data = "LOCAL") {
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nDimSize = 3 2 2\nElementSpacing = 0.5 0.75 2\n"
         "Offset = 1 2 3\n" + extra + "ElementType = " + type + "\nElementDataFile = " + data + "\n";
}

std::vector<std::int16_t> twelve() {
  std::vector<std::int16_t> v(12);
  for (std::size_t n = 0; n < 12; ++n) v[n] = std::int16_t(int(n) * 1000 - 5000);
  return v;
}

TEST_F(MetaImage, TransformMatrixRowsAreTheIndexAxes) {
  // Row r of TransformMatrix is index axis r's direction (as ITK reads it):
  // i along -y, j along +x, k along +z.
  const fs::path p = file("rot.mha", header("TransformMatrix = 0 -1 0 1 0 0 0 0 1\nCenterOfRotation = 0 0 0\n"
                                            "AnatomicalOrientation = RAI\n") +
                                         bytes_of(twelve()));
  VolumeInfo info;
  ReadOptions as_stored;
  as_stored.frame = FrameChoice::lps;  // ITK's MetaImage world, which AnatomicalOrientation marks
  const DenseVolume v = read_volume(p, as_stored, &info);
  const GridGeometry& g = v.geometry();
  EXPECT_EQ(info.file_frame, "LPS");
  EXPECT_EQ(g.axes, glm::dmat3(Vec3(0, -1, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)));
  EXPECT_EQ(g.spacing, Vec3(0.5, 0.75, 2));
  EXPECT_EQ(g.world(2, 1, 1), Vec3(1 + 0.75, 2 - 2 * 0.5, 3 + 2));
  // By default in RAS+: x and y negated.
  EXPECT_EQ(read_volume(p).geometry().world(2, 1, 1), Vec3(-(1 + 0.75), -(2 - 2 * 0.5), 3 + 2));
  EXPECT_EQ(v.at(2, 1, 1), float(11 * 1000 - 5000));
  EXPECT_EQ(info.notes, std::vector<std::string>{"anatomical orientation RAI"});

  // A mirrored frame (determinant -1) and a rotation about z by 30 degrees.
  const fs::path m = file("mirror.mha", header("TransformMatrix = -1 0 0 0 1 0 0 0 1\n") + bytes_of(twelve()));
  EXPECT_EQ(read_volume(m).geometry().axes, glm::dmat3(Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)));
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  std::ostringstream t;
  t.precision(17);
  t << "TransformMatrix = " << c << " " << s << " 0 " << -s << " " << c << " 0 0 0 1\n";
  const GridGeometry r = read_volume(file("r.mha", header(t.str()) + bytes_of(twelve()))).geometry();
  EXPECT_NEAR(r.axes[0].x, c, 1e-15);
  EXPECT_NEAR(r.axes[0].y, s, 1e-15);
  EXPECT_NEAR(r.axes[1].x, -s, 1e-15);
  EXPECT_NEAR(r.axes[1].y, c, 1e-15);
  EXPECT_EQ(r.axes[2], Vec3(0, 0, 1));

  // Sheared rows: orientation dropped, with a note.
  VolumeInfo sheared;
  const GridGeometry h = read_volume(file("shear.mha", header("TransformMatrix = 1 0 0 1 1 0 0 0 1\n") + bytes_of(twelve())), {},
                                     &sheared).geometry();
  EXPECT_TRUE(h.axis_aligned());
  ASSERT_EQ(sheared.notes.size(), 1u);
  EXPECT_NE(sheared.notes[0].find("not orthogonal"), std::string::npos);
}

TEST_F(MetaImage, BigEndianDataAndTwoDimensions) {
  const fs::path p = file("be.mha", header("BinaryDataByteOrderMSB = True\n") + bytes_of(twelve(), std::endian::big));
  const DenseVolume v = read_volume(p);
  for (std::size_t n = 0; n < 12; ++n) EXPECT_EQ(v.data()[n], float(twelve()[n]));
  const fs::path e = file("eo.mha", header("ElementByteOrderMSB = False\n") + bytes_of(twelve(), std::endian::little));
  EXPECT_EQ(read_volume(e).data()[11], float(twelve()[11]));

  const fs::path two = file("2d.mha", "NDims = 2\nDimSize = 4 3\nElementSpacing = 0.5 2\nOffset = 7 8\n"
                                      "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + Bytes("\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c", 12));
  const DenseVolume d = read_volume(two);
  EXPECT_EQ(d.dims(), (Index3{4, 3, 1}));
  EXPECT_EQ(d.geometry().spacing, Vec3(0.5, 2, 1));
  EXPECT_EQ(d.geometry().origin, Vec3(7, 8, 0));
  EXPECT_EQ(d.at(3, 2, 0), 12.0f);
}

// Doubles beyond float's range read as infinity with their sign (VTK decodes,
// this project converts).
TEST_F(MetaImage, DoublesBeyondFloatRangeAreInfinity) {
  const fs::path p = file("big.mha", "NDims = 3\nDimSize = 4 1 1\nElementType = MET_DOUBLE\nElementDataFile = LOCAL\n" +
                                         bytes_of(std::vector<double>{1e300, -1e300, 3.4e38, -2.5}, std::endian::little));
  const DenseVolume v = read_volume(p);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(v.data()[0], inf);
  EXPECT_EQ(v.data()[1], -inf);
  EXPECT_EQ(v.data()[2], 3.4e38f);
  EXPECT_EQ(v.data()[3], -2.5f);
}

TEST_F(MetaImage, DetachedDataWithHeaderSizeCompressedLocalAndScaling) {
  file("skip.raw", "0123456789" + bytes_of(twelve()));
  const DenseVolume a = read_volume(file("skip.mhd", header("HeaderSize = 10\n", "MET_SHORT", "skip.raw")));
  EXPECT_EQ(a.data()[5], float(twelve()[5]));
  file("tail.raw", "any preamble" + bytes_of(twelve()));
  const DenseVolume b = read_volume(file("tail.mhd", header("HeaderSize = -1\n", "MET_SHORT", "tail.raw")));
  EXPECT_EQ(b.data()[0], float(twelve()[0]));

  const Bytes packed = zlib(bytes_of(twelve()));
  file("nosize.zraw", packed);  // detached: CompressedDataSize may be left out
  const DenseVolume d = read_volume(file("nosize.mhd", header("CompressedData = True\n", "MET_SHORT", "nosize.zraw")));
  EXPECT_EQ(d.data()[7], float(twelve()[7]));
  const fs::path c = file("z.mha", header("CompressedData = True\nCompressedDataSize = " + std::to_string(packed.size()) + "\n") + packed);
  const DenseVolume z = read_volume(c);
  for (std::size_t n = 0; n < 12; ++n) EXPECT_EQ(z.data()[n], float(twelve()[n]));

  VolumeInfo info;
  const fs::path s = file("ct.mha", header("Modality = MET_MOD_CT\nElementToIntensityFunctionSlope = 2\n"
                                           "ElementToIntensityFunctionOffset = -1024\n") + bytes_of(twelve()));
  const DenseVolume ct = read_volume(s, {}, &info);
  EXPECT_EQ(ct.data()[3], float(2 * (3 * 1000 - 5000) - 1024));
  EXPECT_EQ(info.modality, "CT");
  EXPECT_EQ(info.rescale_slope, 2.0);
  EXPECT_EQ(info.rescale_intercept, -1024.0);
}

TEST_F(MetaImage, BadFiles) {
  const Bytes data = bytes_of(twelve());
  expect_error(path("missing.mha"), "no such file");
  expect_error(file("empty.mha", ""), "empty file");
  expect_error(file("text.mha", "this is not a volume\n"), "not a MetaImage file");
  expect_error(file("binary.mha", Bytes(70000, '\x01')), "not a MetaImage file");
  expect_error(file("noend.mha", "NDims = 3\nDimSize = 3 2 2\nElementType = MET_SHORT\n"), "no ElementDataFile line");
  expect_error(file("trunc.mha", header("") + data.substr(0, 10)), "expected 24 bytes of data (3 x 2 x 2 MET_SHORT), found 10");
  expect_error(file("nodata.mha", header("")), "expected 24 bytes of data");
  expect_error(file("lost.mhd", header("", "MET_SHORT", "nowhere.raw")), "data file " + path("nowhere.raw").string() + ": no such file");
  file("small.raw", data.substr(0, 23));
  expect_error(file("small.mhd", header("", "MET_SHORT", "small.raw")),
               "data file " + path("small.raw").string() + ": expected 24 bytes of data");
  expect_error(file("skip.mhd", header("HeaderSize = 100\n", "MET_SHORT", "small.raw")), "HeaderSize 100 runs past the end");
  expect_error(file("localskip.mha", header("HeaderSize = 4\n") + data), "HeaderSize with LOCAL data is not supported");
  expect_error(file("type.mha", header("", "MET_QUATERNION") + data), "unknown element type 'MET_QUATERNION'");
  expect_error(file("long.mha", header("", "MET_LONG") + data), "MET_LONG is not supported");
  expect_error(file("vec.mha", header("", "MET_FLOAT_ARRAY") + data), "MET_FLOAT_ARRAY is not supported");
  expect_error(file("rgb.mha", header("ElementNumberOfChannels = 3\n") + data), "3 channels are not supported");
  expect_error(file("endian.mha", header("BinaryDataByteOrderMSB = Maybe\n") + data), "BinaryDataByteOrderMSB: expected True or False, found 'Maybe'");
  expect_error(file("ascii.mha", header("BinaryData = False\n") + data), "text (ASCII) data is not supported");
  expect_error(file("list.mhd", header("", "MET_SHORT", "LIST")), "multi-file data is not supported");
  expect_error(file("ndims.mha", "NDims = 4\nDimSize = 2 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + Bytes(16, '\0')),
               "4 dimensions are not supported");
  expect_error(file("nodims.mha", "NDims = 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"), "missing field DimSize");
  expect_error(file("zero.mha", "NDims = 3\nDimSize = 3 0 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"),
               "DimSize: axis 1 has size 0");
  expect_error(file("count.mha", "NDims = 3\nDimSize = 3 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"),
               "DimSize: expected 3 sizes, found 2");
  expect_error(file("huge.mha", "NDims = 3\nDimSize = 100000 100000 100000\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"),
               "is more than 2^36 samples");
  expect_error(file("over.mha", "NDims = 3\nDimSize = 99999999999999999999 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"),
               "bad size");
  expect_error(file("bigdim.mha", "NDims = 3\nDimSize = 4294967296 1 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"),
               "is too large");
  expect_error(file("neg.mha", "NDims = 3\nDimSize = 3 -2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"), "bad size '-2'");
  expect_error(file("spacing.mha", header("ElementSpacing = 1 0 1\n") + data), "is not positive");
  expect_error(file("matrix.mha", header("TransformMatrix = 1 0 0\n") + data), "expected 9 numbers, found 3");
  Bytes mesh = header("");
  mesh.replace(mesh.find("Image"), 5, "Mesh");
  expect_error(file("object.mha", mesh + data), "expected Image, found 'Mesh'");

  // Compressed data: corrupt, cut short, holding too little, size larger than the file.
  const Bytes packed = zlib(data);
  auto compressed = [&](const std::string& name, const Bytes& payload, std::size_t declared) {
    return file(name, header("CompressedData = True\nCompressedDataSize = " + std::to_string(declared) + "\n") + payload);
  };
  Bytes corrupt = packed;
  for (std::size_t n = 2; n < corrupt.size(); ++n) corrupt[n] = char(~corrupt[n]);
  expect_error(compressed("corrupt.mha", corrupt, corrupt.size()), "corrupt zlib data");
  expect_error(compressed("cut.mha", packed.substr(0, packed.size() / 2), packed.size() / 2), "compressed data holds");
  expect_error(compressed("less.mha", zlib(data.substr(0, 20)), zlib(data.substr(0, 20)).size()),
               "compressed data holds 20 bytes, expected 24");
  expect_error(compressed("claim.mha", packed, packed.size() + 100), "CompressedDataSize " + std::to_string(packed.size() + 100));
  expect_error(compressed("notz.mha", Bytes(40, 'x'), 40), "corrupt zlib data");
  expect_error(file("nosize.mha", header("CompressedData = True\n") + packed), "compressed LOCAL data without CompressedDataSize");
  file("bad.zraw", corrupt);
  expect_error(file("bad.mhd", header("CompressedData = True\n", "MET_SHORT", "bad.zraw")), "corrupt zlib data");
}

TEST_F(MetaImage, DamagedFilesOnlyEverThrowInputError) {
  auto w = vtkSmartPointer<vtkMetaImageWriter>::New();
  w->SetInputData(vtk_volume(VTK_SHORT));
  w->SetCompression(false);
  w->SetFileName(path("valid.mha").c_str());
  w->Write();
  expect_damage_is_input_error(path("valid.mha"), 400, 1);
  w->SetCompression(true);
  w->SetFileName(path("validz.mha").c_str());
  w->Write();
  expect_damage_is_input_error(path("validz.mha"), 400, 2);
}

}  // namespace
}  // namespace isomesh::test
