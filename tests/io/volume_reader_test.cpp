// The dispatcher: extensions, folders (DICOM series), the hooks for formats read elsewhere,
// and NRRD through read_volume.
#include "isomesh/io/input_source.h"
#include "isomesh/io/nrrd.h"

#include "volume_test_util.h"

namespace isomesh::test {
namespace {

using Dispatch = VolumeFiles;

TEST_F(Dispatch, ExtensionsAreLowerCaseWithTwoPartGzipNames) {
  EXPECT_EQ(volume_file_extension("a/b/Scan.NII.GZ"), ".nii.gz");
  EXPECT_EQ(volume_file_extension("skull.inr.gz"), ".inr.gz");
  EXPECT_EQ(volume_file_extension("x.tar.gz"), ".gz");
  EXPECT_EQ(volume_file_extension("HEAD.MHD"), ".mhd");
  EXPECT_EQ(volume_file_extension("noext"), "");
  EXPECT_EQ(volume_file_extension(".nii"), "");  // a hidden file named "nii"
  const std::vector<std::string> expected = {".nrrd", ".nhdr", ".mha", ".mhd", ".vti", ".vtk",   ".nii",
                                             ".nii.gz", ".raw", ".bin", ".inr", ".inr.gz", ".vdb"};
  EXPECT_EQ(volume_file_extensions(), expected);
  for (const std::string& e : expected) EXPECT_TRUE(is_volume_path("volume" + e)) << e;
  EXPECT_TRUE(is_volume_path("CT.Nrrd"));
  EXPECT_FALSE(is_volume_path("scene.json"));
  EXPECT_FALSE(is_volume_path("mesh.ply"));
  EXPECT_FALSE(is_volume_path(path("no-such-folder")));
  fs::create_directories(path("series"));
  EXPECT_TRUE(is_volume_path(path("series")));  // a folder: a DICOM series
}

TEST_F(Dispatch, InrimageAndOpenVdbGoToTheirReaders) {
  expect_error(file("skull.inr", "#INRIMAGE-4#{\n"), "skull.inr");
  expect_error(file("skull.INR.gz", Bytes(10, '\0')), "skull.INR.gz");
  expect_error(file("cloud.vdb", Bytes(10, '\0')), "cloud.vdb");
}

TEST_F(Dispatch, AFolderIsReadAsADicomSeries) {
  fs::create_directories(path("series"));
  expect_error(path("series"), "empty folder (no files to read as a DICOM series)");
  file("series/notes.txt", "not DICOM");
  expect_error(path("series"), "no DICOM images among its 1 files");
}

TEST_F(Dispatch, MissingAndUnknownFiles) {
  expect_error(path("missing.nii"), "no such file");
  expect_error(path("missing.unknown"), "no such file");
  expect_error(file("mesh.ply", "ply\n"), "unknown volume file type '.ply' (known: .nrrd .nhdr .mha");
  expect_error(file("README", "text"), "unknown volume file type (no extension)");
}

TEST_F(Dispatch, NrrdThroughReadVolumeFillsTheInfo) {
  GridGeometry g;
  g.dims = {3, 2, 2};
  g.spacing = Vec3(0.5, 1.0, 2.0);
  g.origin = Vec3(1, 2, 3);
  g.axes = glm::dmat3(Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1));
  DenseVolume v(g);
  for (std::size_t n = 0; n < v.size(); ++n) v.data()[n] = float(n);
  write_nrrd(path("v.NRRD"), v);
  VolumeInfo info;
  const DenseVolume r = read_volume(path("v.NRRD"), {}, &info);
  EXPECT_EQ(r.geometry().axes, g.axes);
  EXPECT_EQ(r.geometry().spacing, g.spacing);
  EXPECT_EQ(r.at(2, 1, 1), 11.0f);
  EXPECT_EQ(info.format, "NRRD");
  EXPECT_EQ(info.sample_type, "float32");
  EXPECT_EQ(info.files, std::vector<fs::path>{path("v.NRRD")});
  ASSERT_EQ(info.notes.size(), 1u);
  EXPECT_EQ(info.notes[0], "world frame: 3D-right-handed (the file's space)");
  expect_error(file("bad.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 0\nencoding: raw\n\n"), "axis 2 has size 0");
}

// load_input keeps 8- and 16-bit integer files at their type only when asked
// (then the float volume stays empty), and gives floats otherwise; float
// files are floats either way.
TEST_F(Dispatch, LoadInputKeepsIntegersAtTheirTypeWhenAsked) {
  RawLayout layout;
  layout.dims = {3, 2, 1};
  layout.type = RawSampleType::int16;
  ReadOptions read;
  read.raw = layout;
  const std::string p = file("s.raw", bytes_of(std::vector<std::int16_t>{-5, 0, 7, 300, -300, 1})).string();
  const LoadedInput kept = load_input(p, {}, read, true);
  ASSERT_TRUE(kept.stored.has_value());
  EXPECT_EQ(kept.stored->type(), StoredType::int16);
  EXPECT_EQ(kept.volume.size(), 0u);
  EXPECT_EQ(kept.geometry().dims, layout.dims);
  EXPECT_EQ(kept.range().min, -300.0f);
  const LoadedInput floats = load_input(p, {}, read, false);
  EXPECT_FALSE(floats.stored.has_value());
  ASSERT_EQ(floats.volume.size(), 6u);
  EXPECT_EQ(floats.volume.at(0, 1, 0), 300.0f);

  read.raw->type = RawSampleType::float32;
  const std::string f = file("f.raw", bytes_of(std::vector<float>{1, 2, 3, 4, 5, 6})).string();
  const LoadedInput f_kept = load_input(f, {}, read, true);
  EXPECT_FALSE(f_kept.stored.has_value());
  EXPECT_EQ(f_kept.volume.size(), 6u);
}

}  // namespace
}  // namespace isomesh::test
