// in_frame: scans moved between patient frames keep every sample at the same
// physical place (the world position changes only by the frames' signs), and
// frames are refused where the file names none.
#include "isomesh/io/world_frame.h"

#include "isomesh/core/error.h"
#include "isomesh/core/patient_frame.h"

#include <gtest/gtest.h>

#include <glm/mat3x3.hpp>

#include <cmath>

namespace isomesh {
namespace {

GridGeometry oblique() {
  GridGeometry g;
  g.dims = {7, 5, 3};
  g.spacing = Vec3(0.5, 0.75, 2.0);
  g.origin = Vec3(10.0, -20.0, 30.0);
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.axes = glm::dmat3(Vec3(c, s, 0.0), Vec3(-s, c, 0.0), Vec3(0.0, 0.0, 1.0));
  return g;
}

TEST(WorldFrame, LpsToRasNegatesXAndYOfEveryPosition) {
  const GridGeometry g = oblique();
  std::string frame;
  const GridGeometry r = in_frame(g, "LPS", FrameChoice::automatic, frame, "f");
  EXPECT_EQ(frame, "RAS");
  for (double i : {0.0, 3.0, 6.0})
    for (double k : {0.0, 2.0}) {
      const Vec3 p = g.world(i, 1.0, k), q = r.world(i, 1.0, k);
      EXPECT_DOUBLE_EQ(q.x, -p.x);
      EXPECT_DOUBLE_EQ(q.y, -p.y);
      EXPECT_DOUBLE_EQ(q.z, p.z);
    }
  EXPECT_NEAR(glm::determinant(r.axes), glm::determinant(g.axes), 1e-12);  // a turn, not a mirror
  // And back.
  const GridGeometry back = in_frame(r, "RAS", FrameChoice::lps, frame, "f");
  EXPECT_EQ(frame, "LPS");
  EXPECT_EQ(back.origin, g.origin);
  EXPECT_EQ(back.axes, g.axes);
}

TEST(WorldFrame, TheFilesOwnFrameIsKeptAsIs) {
  const GridGeometry g = oblique();
  std::string frame;
  for (const char* f : {"RAS", "LPS"}) {
    const FrameChoice same = std::string(f) == "RAS" ? FrameChoice::ras : FrameChoice::lps;
    const GridGeometry r = in_frame(g, f, same, frame, "f");
    EXPECT_EQ(frame, f);
    EXPECT_EQ(r.origin, g.origin);
    EXPECT_EQ(r.axes, g.axes);
  }
}

TEST(WorldFrame, LasToRasIsAMirror) {
  const GridGeometry g = oblique();
  std::string frame;
  const GridGeometry r = in_frame(g, "LAS", FrameChoice::automatic, frame, "f");
  EXPECT_EQ(frame, "RAS");
  EXPECT_DOUBLE_EQ(r.world(2, 3, 1).x, -g.world(2, 3, 1).x);
  EXPECT_DOUBLE_EQ(r.world(2, 3, 1).y, g.world(2, 3, 1).y);
  EXPECT_NEAR(glm::determinant(r.axes), -glm::determinant(g.axes), 1e-12);
}

TEST(WorldFrame, IndexFrameIsSampleIndices) {
  std::string frame;
  for (const char* f : {"LPS", ""}) {
    const GridGeometry r = in_frame(oblique(), f, FrameChoice::index, frame, "f");
    EXPECT_EQ(frame, "index");
    EXPECT_EQ(r.world(4, 2, 1), Vec3(4, 2, 1));
    EXPECT_EQ(r.dims, oblique().dims);
  }
}

TEST(WorldFrame, NoPatientFrameKeepsTheWorldAndRefusesRasOrLps) {
  const GridGeometry g = oblique();
  std::string frame = "x";
  const GridGeometry r = in_frame(g, "", FrameChoice::automatic, frame, "f");
  EXPECT_EQ(frame, "");
  EXPECT_EQ(r.origin, g.origin);
  for (FrameChoice c : {FrameChoice::ras, FrameChoice::lps}) {
    try {
      in_frame(g, "", c, frame, "scan.vti");
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("scan.vti: --frame"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("names no patient frame"), std::string::npos) << e.what();
    }
  }
}

TEST(WorldFrame, NrrdSpaces) {
  EXPECT_EQ(nrrd_patient_frame("right-anterior-superior"), "RAS");
  EXPECT_EQ(nrrd_patient_frame("RAS"), "RAS");
  EXPECT_EQ(nrrd_patient_frame("left-posterior-superior"), "LPS");
  EXPECT_EQ(nrrd_patient_frame("Left-Posterior-Superior-Time"), "LPS");
  EXPECT_EQ(nrrd_patient_frame("lpst"), "LPS");
  EXPECT_EQ(nrrd_patient_frame("left-anterior-superior"), "LAS");
  EXPECT_EQ(nrrd_patient_frame("scanner-xyz"), "");
  EXPECT_EQ(nrrd_patient_frame("3D-right-handed"), "");
  EXPECT_EQ(nrrd_patient_frame(""), "");
  EXPECT_EQ(frame_choice_from_name("ras"), FrameChoice::ras);
  EXPECT_EQ(frame_choice_from_name("auto"), FrameChoice::automatic);
  EXPECT_FALSE(frame_choice_from_name("RAS"));
}

}  // namespace
}  // namespace isomesh

namespace isomesh {
namespace {

TEST(PatientFrameCode, DirectionsOfSuperiorAndAnterior) {
  const std::optional<PatientFrame> lps = patient_frame_from_code("LPS");
  ASSERT_TRUE(lps);
  EXPECT_EQ(lps->superior, Vec3(0, 0, 1));
  EXPECT_EQ(lps->anterior, Vec3(0, -1, 0));
  const std::optional<PatientFrame> las = patient_frame_from_code("left-anterior-superior");
  ASSERT_TRUE(las);
  EXPECT_EQ(las->name, "LAS");
  EXPECT_EQ(las->anterior, Vec3(0, 1, 0));
  for (const char* bad : {"RRS", "RAX", "RA", "scanner-xyz", "3D-left-handed", ""}) EXPECT_FALSE(patient_frame_from_code(bad)) << bad;
}

}  // namespace
}  // namespace isomesh
