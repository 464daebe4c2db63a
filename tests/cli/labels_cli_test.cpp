// isomesh labels as a user runs it: the AAL atlas (mricron-data, 116 labels)
// and label volumes written here, every output form, the figures, the errors.
#include "cli_runner.h"

#include "isomesh/io/nrrd.h"
#include "test_data.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>

namespace isomesh::test {
namespace {

class Labels : public CliTest {
 protected:
  nlohmann::json stats(const std::string& name) const { return nlohmann::json::parse(slurp(dir_ / name)); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A float NRRD of labels: a ball of 1 holding a ball of 2, a box of 3 touching it.
  std::string write_labels(const std::string& name, float odd = 0.0f) const {
    GridGeometry g;
    g.dims = {20, 18, 16};
    g.spacing = Vec3(0.5, 0.75, 1.0);
    DenseVolume v(g);
    for (Index k = 0; k < 16; ++k)
      for (Index j = 0; j < 18; ++j)
        for (Index i = 0; i < 20; ++i) {
          const double r2 = (i - 8.2) * (i - 8.2) + (j - 8.7) * (j - 8.7) + (k - 7.9) * (k - 7.9);
          v.at(i, j, k) = r2 < 9.0 ? 2.0f : r2 < 36.0 ? 1.0f : (i >= 15 && i <= 17 && j >= 3 && j <= 12 && k >= 3 && k <= 12) ? 3.0f : 0.0f;
        }
    if (odd != 0.0f) v.at(1, 1, 1) = odd;
    write_nrrd(dir_ / name, v);
    return path(name);
  }
};

// Face counts per label of a binary PLY whose faces end with int properties.
std::map<int, std::size_t> ply_face_labels(const std::string& bytes, int properties) {
  const std::size_t end = bytes.find("end_header\n");
  const std::string header = bytes.substr(0, end);
  auto count_of = [&](const std::string& element) {
    const std::size_t at = header.find("element " + element + " ");
    return std::stoull(header.substr(at + element.size() + 9));
  };
  const std::size_t nv = count_of("vertex"), nf = count_of("face");
  const std::size_t vertex_bytes = header.find("property float nx") != std::string::npos ? 24 : 12;
  std::size_t at = end + 11 + nv * vertex_bytes;
  std::map<int, std::size_t> faces;
  for (std::size_t f = 0; f < nf; ++f) {
    std::int32_t label;
    std::memcpy(&label, bytes.data() + at + 13, 4);
    ++faces[label];
    at += 13 + 4 * std::size_t(properties);
  }
  EXPECT_EQ(at, bytes.size());
  return faces;
}

TEST_F(Labels, AtlasEveryLabelInOnePassWithItsName) {
  ISOMESH_REQUIRE_DATA(atlas, "aal.nii.gz");
  const CliResult r = run("labels " + atlas.string() + " -o " + path("aal.ply") + " --stats " + path("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Precentral_L"), std::string::npos);
  const nlohmann::json s = stats("s.json");
  ASSERT_EQ(s["labels"].size(), 116u);
  EXPECT_EQ(s["labels"][0]["name"], "Precentral_L");
  std::size_t sum = 0;
  for (const auto& row : s["labels"]) {
    sum += row["triangles"].get<std::size_t>();
    EXPECT_TRUE(row["closed"].get<bool>()) << row["label"];
    EXPECT_TRUE(row["manifold"].get<bool>()) << row["label"];
    // Marching cubes cuts the voxels' corners: a little under their volume.
    EXPECT_GT(row["volume_ratio"].get<double>(), 0.95) << row["label"];
    EXPECT_LT(row["volume_ratio"].get<double>(), 1.0) << row["label"];
  }
  EXPECT_EQ(sum, s["triangles"].get<std::size_t>());
  // The file holds a label per face, and the names as comments.
  const std::string ply = slurp(dir_ / "aal.ply");
  EXPECT_NE(ply.find("property int label\n"), std::string::npos);
  EXPECT_NE(ply.find("comment label 1 Precentral_L color "), std::string::npos);
  const std::map<int, std::size_t> faces = ply_face_labels(ply, 1);
  ASSERT_EQ(faces.size(), 116u);
  for (const auto& row : s["labels"]) EXPECT_EQ(faces.at(row["label"].get<int>()), row["triangles"].get<std::size_t>());
}

TEST_F(Labels, AtlasInterfacesEncloseEachLabelsVoxelsAndSmoothingKeepsThem) {
  ISOMESH_REQUIRE_DATA(atlas, "aal.nii.gz");
  CliResult r = run("labels " + atlas.string() + " --multi-material -o " + path("mm.ply") + " --stats " + path("mm.json") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json mm = stats("mm.json");
  EXPECT_GT(mm["non_manifold_edges"].get<std::size_t>(), 0u);  // junction curves
  ASSERT_EQ(mm["labels"].size(), 116u);
  for (const auto& row : mm["labels"]) {
    ASSERT_TRUE(row["closed"].get<bool>()) << row["label"];
    // Exactly, up to the rounding of the divergence theorem's sum.
    EXPECT_NEAR(row["volume"].get<double>() / row["voxel_volume"].get<double>(), 1.0, 1e-9) << row["label"];
  }
  const std::string ply = slurp(dir_ / "mm.ply");
  EXPECT_NE(ply.find("property int inside_label\nproperty int outside_label\n"), std::string::npos);

  r = run("labels " + atlas.string() + " --smooth 20 -o " + path("smooth.vtp") + " --stats " + path("smooth.json") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json sm = stats("smooth.json");
  double worst = 0.0;
  for (const auto& row : sm["labels"]) worst = std::max(worst, std::abs(row["volume_ratio"].get<double>() - 1.0));
  EXPECT_LT(worst, 0.015);  // measured: 0.70% at worst (label 107, Cerebelum_10_L), 0.18% on average
}

TEST_F(Labels, SplitWritesOneFilePerLabelNamedAfterIt) {
  ISOMESH_REQUIRE_DATA(atlas, "aal.nii.gz");
  const CliResult r = run("labels " + atlas.string() + " --labels 1-2,5 --split -o " + path("aal.stl") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"aal_1_Precentral_L.stl", "aal_2_Precentral_R.stl", "aal_5_Frontal_Sup_Orb_L.stl"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / f)) << f;
  EXPECT_EQ(file_count(), 3u);
}

TEST_F(Labels, ObjGroupsEachLabelOnce) {
  const std::string in = write_labels("l.nrrd");
  const CliResult r = run("labels " + in + " -o " + path("l.obj") + " --stats " + path("s.json") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string obj = slurp(dir_ / "l.obj");
  std::size_t groups = 0;
  for (std::size_t at = obj.find("\ng "); at != std::string::npos; at = obj.find("\ng ", at + 1)) ++groups;
  EXPECT_EQ(groups, 3u);
  EXPECT_NE(obj.find("\ng 3\n"), std::string::npos);
}

TEST_F(Labels, SmallLabelMapFiguresAndTopology) {
  const std::string in = write_labels("l.nrrd");
  CliResult r = run("labels " + in + " -o " + path("l.ply") + " --stats " + path("s.json") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json s = stats("s.json");
  ASSERT_EQ(s["labels"].size(), 3u);
  // Label 1 is a shell (two surfaces: Euler 4); 2 and 3 are balls.
  EXPECT_EQ(s["labels"][0]["euler"], 4);
  EXPECT_EQ(s["labels"][1]["euler"], 2);
  EXPECT_EQ(s["labels"][2]["euler"], 2);
  r = run("labels " + in + " --multi-material --background 3 -o " + path("m.ply") + " --stats " + path("m.json") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  s = stats("m.json");
  // Background 3: labels 0, 1 and 2 meshed. Label 0 fills the border,
  // where interfaces stop: its surface is that of the holes in it (closed,
  // negative volume).
  ASSERT_EQ(s["labels"].size(), 3u);
  EXPECT_EQ(s["labels"][0]["label"], 0);
  EXPECT_TRUE(s["labels"][0]["closed"].get<bool>());
  EXPECT_LT(s["labels"][0]["volume"].get<double>(), 0.0);
  EXPECT_NEAR(s["labels"][2]["volume"].get<double>() / s["labels"][2]["voxel_volume"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(s["interfaces"], 4);  // 0|1, 1|2, 0|3 and 1|3 (the box touches the shell)
}

// A 3D Slicer segmentation: names, colours and label values from its header.
TEST_F(Labels, SlicerSegmentationNamesItsLabels) {
  std::string header =
      "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 8\nencoding: raw\nspace: left-posterior-superior\n"
      "space directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (0,0,0)\n"
      "Segment0_Name:=Liver\nSegment0_Color:=0.5 0.25 0\nSegment0_LabelValue:=4\nSegment0_Layer:=0\n"
      "Segment1_Name:=Left kidney\nSegment1_Color:=0 0 1\nSegment1_LabelValue:=9\nSegment1_Layer:=0\n\n";
  std::string samples(512, '\0');
  for (int k = 2; k < 6; ++k)
    for (int j = 2; j < 6; ++j)
      for (int i = 1; i < 7; ++i) samples[std::size_t(i + 8 * (j + 8 * k))] = i < 4 ? 4 : 9;
  {
    std::ofstream f(dir_ / "seg.seg.nrrd", std::ios::binary);
    f << header << samples;
  }
  const CliResult r = run("labels " + path("seg.seg.nrrd") + " --split -o " + path("organ.ply") + " --stats " + path("s.json") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "organ_4_Liver.ply"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "organ_9_Left_kidney.ply"));
  const nlohmann::json s = stats("s.json");
  ASSERT_EQ(s["labels"].size(), 2u);
  EXPECT_EQ(s["labels"][1]["name"], "Left kidney");
  EXPECT_NE(slurp(dir_ / "organ_4_Liver.ply").find("comment label 4 Liver color 128 64 0\n"), std::string::npos);
}

// Smoothed per-label surfaces are the interfaces' triangles, label by label.
TEST_F(Labels, SmoothedSurfacesAreTheSharedInterfaces) {
  const std::string in = write_labels("l.nrrd");
  ASSERT_EQ(run("labels " + in + " --smooth 5 -o " + path("a.ply") + " --stats " + path("a.json") + " -q").exit_code, 0);
  ASSERT_EQ(run("labels " + in + " --smooth 5 --multi-material -o " + path("b.ply") + " --stats " + path("b.json") + " -q").exit_code, 0);
  const nlohmann::json a = stats("a.json"), b = stats("b.json");
  ASSERT_EQ(a["labels"].size(), b["labels"].size());
  std::size_t sum = 0;
  for (std::size_t n = 0; n < a["labels"].size(); ++n) {
    EXPECT_EQ(a["labels"][n]["triangles"], b["labels"][n]["triangles"]) << n;
    EXPECT_NEAR(a["labels"][n]["volume"].get<double>(), b["labels"][n]["volume"].get<double>(), 1e-9) << n;
    sum += a["labels"][n]["triangles"].get<std::size_t>();
  }
  // Each label's own copy: the interfaces between two labels twice, those with the background once.
  EXPECT_EQ(ply_face_labels(slurp(dir_ / "a.ply"), 1).size(), a["labels"].size());
  EXPECT_GT(sum, b["triangles"].get<std::size_t>());
}

TEST_F(Labels, ErrorsNameTheProblem) {
  const std::string in = write_labels("l.nrrd");
  auto expect_error = [&](const std::string& args, const std::string& message) {
    const CliResult r = run("labels " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
  };
  expect_error(in + " -o " + path("x.stl"), "STL cannot hold per-face labels: write .ply, .vtp or .obj, or one file per label with --split");
  expect_error(in + " -o " + path("x.ply") + " --labels 5-2", "--labels: '5-2' is a range that ends before it starts");
  expect_error(in + " -o " + path("x.ply") + " --labels 1,x", "--labels: 'x' is not a label");
  expect_error("sphere -o " + path("x.ply"), "labels meshes a label map (a volume file of integer labels), not a procedural scene");
  expect_error(in + " -o " + path("x.ply") + " --downsample 2", "--downsample: labels cannot be averaged");
  expect_error(write_labels("odd.nrrd", 0.5f) + " -o " + path("x.ply"), "labels: sample (1, 1, 1) is 0.5, not an integer label");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.ply"));
}

}  // namespace
}  // namespace isomesh::test
