// The isomesh command as a user runs it: exit codes, messages, files left
// behind (none on error), formats, determinism across thread counts.
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "isomesh/field/scene.h"
#include "isomesh/io/nrrd.h"
#include "isomesh/mesh/tri_mesh.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/dense_volume.h"

#include "cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;

using Result = isomesh::test::CliResult;
using isomesh::test::expect_bad_input;
using Cli = isomesh::test::CliTest;

TEST_F(Cli, ExtractsBuiltinSceneAndReportsFigures) {
  const Result r = run("extract sphere -r 48 -o " + path("s.ply") + " --stats " + path("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"input", "grid", "method", "vertices", "triangles", "seconds", "area", "volume", "components", "euler", "closed", "manifold"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  std::ifstream f(path("s.json"));
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["euler"], 2);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["manifold"], true);
  EXPECT_NEAR(j["area"].get<double>(), 4.0 * M_PI * 0.36, 0.02 * 4.0 * M_PI * 0.36);
  isomesh::TriMesh m;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(m, path("s.ply")));
  EXPECT_EQ(m.n_faces(), j["triangles"].get<std::size_t>());
  EXPECT_EQ(m.n_vertices(), j["vertices"].get<std::size_t>());
}

TEST_F(Cli, EveryFormatWritesAReadableMesh) {
  for (const std::string ext : {"ply", "obj", "stl", "off"}) {
    for (const std::string flag : {"", " --ascii"}) {
      const std::string out = path("t." + ext);
      const Result r = run("extract torus -r 32 -o " + out + " --stats " + path("t.json") + flag);
      ASSERT_EQ(r.exit_code, 0) << ext << flag << ": " << r.err;
      std::ifstream f(path("t.json"));
      const nlohmann::json j = nlohmann::json::parse(f);
      isomesh::TriMesh m;
      OpenMesh::IO::Options opt;
      ASSERT_TRUE(OpenMesh::IO::read_mesh(m, out, opt)) << ext << flag;
      EXPECT_EQ(m.n_faces(), j["triangles"].get<std::size_t>()) << ext << flag;
      if (ext == "ply") {
        EXPECT_EQ(opt.check(OpenMesh::IO::Options::Binary), flag.empty());
      }
      fs::remove(out);
    }
  }
}

TEST_F(Cli, VtpOutputReadsBackThroughVtk) {
  for (const std::string flag : {"", " --ascii"}) {
    const Result r = run("extract torus -r 32 -o " + path("t.vtp") + " --stats " + path("t.json") + flag);
    ASSERT_EQ(r.exit_code, 0) << flag << ": " << r.err;
    std::ifstream f(path("t.json"));
    const nlohmann::json j = nlohmann::json::parse(f);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path("t.vtp").c_str());
    reader->Update();
    EXPECT_EQ(std::size_t(reader->GetOutput()->GetNumberOfPolys()), j["triangles"].get<std::size_t>()) << flag;
    EXPECT_EQ(std::size_t(reader->GetOutput()->GetNumberOfPoints()), j["vertices"].get<std::size_t>()) << flag;
    EXPECT_NE(reader->GetOutput()->GetPointData()->GetNormals(), nullptr) << flag;
    fs::remove(path("t.vtp"));
  }
}

TEST_F(Cli, ToleranceAndTriangleBudgetChooseTheResolution) {
  auto stats = [&](const std::string& extra, int expected_exit = 0) {
    const Result r = run("extract torus -o " + path("t.ply") + " --stats " + path("t.json") + extra);
    EXPECT_EQ(r.exit_code, expected_exit) << extra << ": " << r.err;
    std::ifstream f(path("t.json"));
    return nlohmann::json::parse(f);
  };
  // The torus knows its exact distance: the reported largest distance is of
  // every triangle, within the tolerance, and the resolution one coarser
  // than the chosen one that was tried did not meet it.
  const nlohmann::json t = stats(" --tolerance 0.004");
  const nlohmann::json& s = t["resolution_search"];
  EXPECT_LE(s["max_distance"].get<double>(), 0.004);
  EXPECT_EQ(s["points_measured"].get<std::size_t>(), 4 * t["triangles"].get<std::size_t>());
  const long chosen = s["resolution"].get<long>();
  long coarser_failed = 0;
  for (const auto& trial : s["trials"])
    if (!trial["meets"].get<bool>() && trial["resolution"].get<long>() < chosen)
      coarser_failed = std::max(coarser_failed, trial["resolution"].get<long>());
  EXPECT_GE(coarser_failed, chosen - std::max(1L, chosen / 16));
  EXPECT_EQ(t["closed"], true);
  EXPECT_EQ(t["euler"], 0);
  // The mesh file is the measured one.
  isomesh::TriMesh m;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(m, path("t.ply")));
  EXPECT_EQ(m.n_faces(), t["triangles"].get<std::size_t>());

  const nlohmann::json b = stats(" --max-triangles 20000 --method mc33");
  EXPECT_LE(b["triangles"].get<std::size_t>(), 20000u);
  EXPECT_GT(b["triangles"].get<std::size_t>(), 10000u);
  EXPECT_EQ(b["resolution_search"]["max_triangles"], 20000);

  // Goals that cannot be met, inputs that have no resolution to choose, and
  // clashes with an explicit resolution: exit code 2, nothing written.
  fs::remove(path("t.ply"));
  fs::remove(path("t.json"));
  expect_bad_input(run("extract sphere -q --tolerance 0.00001 --max-triangles 100 -o " + path("x.ply")), "more than 100");
  expect_bad_input(run("extract sphere --tolerance 0 -o " + path("x.ply")), "--tolerance");
  expect_bad_input(run("extract sphere --tolerance 0.01 -r 64 -o " + path("x.ply")), "--resolution");
  isomesh::DenseVolume v(isomesh::GridGeometry{{4, 4, 4}}, 0.0f);
  v.at(1, 1, 1) = 1.0f;
  isomesh::write_nrrd(path("v.nrrd"), v);
  expect_bad_input(run("extract " + path("v.nrrd") + " --iso 0.5 --max-triangles 10 -o " + path("x.ply")), "procedural scene");
  EXPECT_FALSE(fs::exists(path("x.ply")));
}

TEST_F(Cli, RefineSmoothAndDecimateTheOutput) {
  auto stats = [&](const std::string& extra) {
    const Result r = run("extract torus -r 40 -o " + path("t.ply") + " --stats " + path("t.json") + extra);
    EXPECT_EQ(r.exit_code, 0) << extra << ": " << r.err;
    std::ifstream f(path("t.json"));
    return nlohmann::json::parse(f);
  };
  const nlohmann::json plain = stats("");
  const nlohmann::json refined = stats(" --refine");
  EXPECT_EQ(refined["triangles"], plain["triangles"]);  // positions move, topology does not
  EXPECT_EQ(refined["refinement"]["refine"]["moved"], plain["vertices"]);
  EXPECT_EQ(refined["euler"], 0);
  EXPECT_EQ(refined["closed"], true);
  // The torus's true volume 2 pi^2 R r^2 (R 0.5, r 0.2): refinement gets closer.
  const double truth = 2.0 * M_PI * M_PI * 0.5 * 0.04;
  EXPECT_LT(std::abs(refined["volume"].get<double>() - truth), std::abs(plain["volume"].get<double>() - truth));
  const nlohmann::json decimated = stats(" --refine --max-error 0.25");
  EXPECT_LT(decimated["triangles"].get<std::size_t>() * 3, plain["triangles"].get<std::size_t>());
  EXPECT_EQ(decimated["refinement"]["decimate"]["triangles_before"], plain["triangles"]);
  EXPECT_EQ(decimated["euler"], 0);
  EXPECT_EQ(decimated["closed"], true);
  EXPECT_EQ(decimated["manifold"], true);
  const nlohmann::json smoothed = stats(" --smooth 5");
  EXPECT_NEAR(smoothed["volume"].get<double>(), plain["volume"].get<double>(), 1e-9);
  EXPECT_EQ(smoothed["triangles"], plain["triangles"]);
  // Bad values and inputs without an exact surface.
  isomesh::DenseVolume v(isomesh::GridGeometry{{4, 4, 4}}, 0.0f);
  v.at(1, 1, 1) = 1.0f;
  isomesh::write_nrrd(path("v.nrrd"), v);
  expect_bad_input(run("extract " + path("v.nrrd") + " --iso 0.5 --refine -o " + path("x.ply")), "not a procedural scene");
  expect_bad_input(run("extract torus --max-error -1 -o " + path("x.ply")), "--max-error");
  expect_bad_input(run("extract torus --smooth -2 -o " + path("x.ply")), "--smooth");
  EXPECT_FALSE(fs::exists(path("x.ply")));
}

TEST_F(Cli, SaveVolumeWritesTheMeshedSamplesAsVdb) {
  const Result a = run("extract sphere -r 24 -o " + path("a.ply") + " --stats " + path("a.json") + " --save-volume " + path("s.vdb"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  // Meshing the saved volume gives the same mesh.
  const Result b = run("extract " + path("s.vdb") + " --iso 0 -o " + path("b.ply") + " --stats " + path("b.json"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  std::ifstream fa(path("a.json")), fb(path("b.json"));
  const nlohmann::json ja = nlohmann::json::parse(fa), jb = nlohmann::json::parse(fb);
  EXPECT_EQ(ja["triangles"], jb["triangles"]);
  EXPECT_EQ(ja["vertices"], jb["vertices"]);
  EXPECT_NEAR(ja["area"].get<double>(), jb["area"].get<double>(), 1e-9);
  expect_bad_input(run("extract sphere -o " + path("x.ply") + " --save-volume " + path("x.nrrd")), ".vdb");
  EXPECT_FALSE(fs::exists(path("x.ply")));
}

TEST_F(Cli, SameBytesWhateverTheThreadCount) {
  for (const std::string scene : {"gyroid", "noisy-sphere"}) {
    ASSERT_EQ(run("extract " + scene + " -r 64 --threads 1 -o " + path("a.ply")).exit_code, 0);
    ASSERT_EQ(run("extract " + scene + " -r 64 --threads 2 -o " + path("b.ply")).exit_code, 0);
    const std::string a = slurp(path("a.ply")), b = slurp(path("b.ply"));
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << scene;
  }
}

TEST_F(Cli, ReadsNrrdVolumes) {
  isomesh::GridGeometry g;
  g.dims = {20, 24, 18};
  g.spacing = isomesh::Vec3(0.5, 0.7, 1.1);
  g.origin = isomesh::Vec3(100.0, -20.0, 3.0);
  isomesh::DenseVolume v(g);
  const isomesh::Vec3 c = g.bounds().center();
  for (isomesh::Index k = 0; k < g.nz(); ++k)
    for (isomesh::Index j = 0; j < g.ny(); ++j)
      for (isomesh::Index i = 0; i < g.nx(); ++i)
        v.at(i, j, k) = float(1000.0 - 100.0 * glm::length(g.world(double(i), double(j), double(k)) - c));
  isomesh::write_nrrd(path("ball.nrrd"), v);
  const Result r = run("extract " + path("ball.nrrd") + " --iso 600 -o " + path("ball.off") + " --stats " + path("b.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream f(path("b.json"));
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["euler"], 2);
  EXPECT_NEAR(j["volume"].get<double>(), 4.0 / 3.0 * M_PI * 64.0, 0.05 * 4.0 / 3.0 * M_PI * 64.0);
}

TEST_F(Cli, ThresholdOutsideRangeGivesEmptyMeshAndWarning) {
  const Result r = run("extract sphere -r 16 --iso 5 -o " + path("e.ply") + " --stats " + path("e.json"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos);
  std::ifstream f(path("e.json"));
  EXPECT_EQ(nlohmann::json::parse(f)["triangles"], 0);
  EXPECT_TRUE(fs::exists(path("e.ply")));
}

TEST_F(Cli, BadInputFailsWithExitCode2AndLeavesNoFile) {
  expect_bad_input(run("extract no-such-scene -o " + path("x.ply")), "unknown scene");
  expect_bad_input(run("extract " + path("missing.nrrd") + " -o " + path("x.ply")), "no such file");
  expect_bad_input(run("extract " + path("missing.json") + " -o " + path("x.ply")), "no such file");
  {
    std::ofstream(path("bad.nrrd")) << "this is not a volume\n";
    expect_bad_input(run("extract " + path("bad.nrrd") + " -o " + path("x.ply")), "bad.nrrd");
    fs::remove(path("bad.nrrd"));
  }
  {
    std::ofstream(path("bad.json")) << "{\"field\": {\"type\": \"sphere\", \"radius\": -1}}";
    expect_bad_input(run("extract " + path("bad.json") + " -o " + path("x.ply")), "radius");
    fs::remove(path("bad.json"));
  }
  expect_bad_input(run("extract sphere -o " + path("x.xyz")), "unknown mesh format");
  expect_bad_input(run("extract sphere -o /no/such/folder/x.ply"), "does not exist");
  expect_bad_input(run("extract sphere --resolution 0 -o " + path("x.ply")), "resolution");
  expect_bad_input(run("extract sphere --method nope -o " + path("x.ply")), "method");
  expect_bad_input(run("extract sphere --no-such-flag -o " + path("x.ply")), "no-such-flag");
  expect_bad_input(run("extract sphere"), "output");
  expect_bad_input(run("extract sphere --iso abc -o " + path("x.ply")), "iso");
  expect_bad_input(run("frobnicate"), "frobnicate");
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(Cli, HelpExplainsTheCommand) {
  const Result r = run("extract --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word : {"--iso", "--method", "--resolution", "--threads", "--stats", "--ascii", "negated"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  EXPECT_EQ(run("--help").exit_code, 0);
}

}  // namespace

// ---------------------------------------------------------------------------
// Non-finite samples, --vertex-rule raw, and `isomesh sweep` (issue 3).

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

// A ball of values 1000 - 100 * distance (iso 600: radius 4) on an anisotropic
// grid, with a 2x2x2 block of NaN at its centre, a -Inf sample inside it and a
// +Inf sample outside it; every non-finite sample is at least two samples from
// the surface and from the border. The first in x-fastest order is the +Inf.
isomesh::DenseVolume holey_ball() {
  isomesh::GridGeometry g;
  g.dims = {20, 24, 18};
  g.spacing = isomesh::Vec3(0.5, 0.7, 1.1);
  g.origin = isomesh::Vec3(100.0, -20.0, 3.0);
  isomesh::DenseVolume v(g);
  const isomesh::Vec3 c = g.bounds().center();
  for (isomesh::Index k = 0; k < g.nz(); ++k)
    for (isomesh::Index j = 0; j < g.ny(); ++j)
      for (isomesh::Index i = 0; i < g.nx(); ++i)
        v.at(i, j, k) = float(1000.0 - 100.0 * glm::length(g.world(double(i), double(j), double(k)) - c));
  for (isomesh::Index k = 8; k <= 9; ++k)
    for (isomesh::Index j = 11; j <= 12; ++j)
      for (isomesh::Index i = 9; i <= 10; ++i) v.at(i, j, k) = std::nanf("");
  v.at(9, 15, 8) = -std::numeric_limits<float>::infinity();
  v.at(2, 2, 2) = std::numeric_limits<float>::infinity();
  return v;
}

// Rows of a sweep table (lines after the header, which starts with spaces and "iso").
std::vector<std::vector<std::string>> table_rows(const std::string& out) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream s(out);
  std::string line;
  bool header = false;
  while (std::getline(s, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<std::string> cells;
    for (std::string c; ls >> c;) cells.push_back(c);
    if (!header) {
      header = true;
      EXPECT_EQ(cells.front(), "iso");
      EXPECT_EQ(cells.size(), 12u);
      continue;
    }
    rows.push_back(cells);
  }
  return rows;
}

std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  while (std::getline(f, line)) {
    if (header.empty()) {
      header = split(line);
      continue;
    }
    const auto cells = split(line);
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size() && c < cells.size(); ++c) row[header[c]] = cells[c];
    rows.push_back(row);
  }
  return rows;
}

std::size_t method_count() { return isomesh::all_mesh_methods().size(); }

}  // namespace

TEST_F(Cli, NonFiniteSamplesAreAnErrorNamingCountsAndTheFirst) {
  isomesh::write_nrrd(path("holey.nrrd"), holey_ball());
  for (const std::string cmd : {"extract", "sweep"}) {
    const std::string out = cmd == "extract" ? " -o " + path("x.ply") : " --csv " + path("x.csv");
    const std::string iso = cmd == "extract" ? " --iso 600" : " --from 500 --to 700 -n 3";
    const Result r = run(cmd + " " + path("holey.nrrd") + iso + out);
    expect_bad_input(r, "holey.nrrd: 8 NaN samples and 2 Inf samples (of 8640); the first, +Inf, at index (2, 2, 2), world (101, -18.6, 5.2)");
    EXPECT_NE(r.err.find("--nan-as outside"), std::string::npos) << r.err;
    // --inf-as alone does not cover NaN.
    const Result r2 = run(cmd + " " + path("holey.nrrd") + iso + " --inf-as sign" + out);
    expect_bad_input(r2, "--inf-as covers only Inf samples");
  }
  fs::remove(path("holey.nrrd"));
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(Cli, NanAsOutsideOrInsideGivesClosedMeshes) {
  isomesh::write_nrrd(path("holey.nrrd"), holey_ball());
  struct Case {
    std::string flags;
    int components;  // ball, NaN cavity, +Inf bubble, -Inf cavity as each is outside/inside
  };
  for (const Case& c : {Case{"--nan-as outside", 4}, Case{"--nan-as inside", 3}, Case{"--nan-as inside --inf-as outside", 2},
                        Case{"--nan-as outside --inf-as inside", 3}, Case{"--nan-as inside --inf-as inside", 2}}) {
    for (const std::string& method : isomesh::mesh_method_names()) {
      const Result r = run("extract " + path("holey.nrrd") + " --iso 600 --method " + method + " " + c.flags + " -o " +
                           path("h.ply") + " --stats " + path("h.json"));
      ASSERT_EQ(r.exit_code, 0) << c.flags << ": " << r.err;
      const nlohmann::json j = read_json(path("h.json"));
      EXPECT_EQ(j["closed"], true) << c.flags;
      EXPECT_EQ(j["manifold"], true) << c.flags;
      EXPECT_EQ(j["oriented"], true) << c.flags;
      EXPECT_EQ(j["components"], c.components) << c.flags << " " << method;
      EXPECT_EQ(j["euler"], 2 * c.components) << c.flags << " " << method;
      EXPECT_EQ(j["degenerate_triangles"], 0) << c.flags;
      EXPECT_EQ(j["coincident_vertices"], 0) << c.flags;
      EXPECT_EQ(j["non_finite"]["nan"], 8);
      EXPECT_EQ(j["non_finite"]["pos_inf"], 1);
      EXPECT_EQ(j["non_finite"]["neg_inf"], 1);
      EXPECT_NE(r.out.find("8 NaN as "), std::string::npos) << r.out;
      EXPECT_TRUE(std::isfinite(j["area"].get<double>()));
    }
  }
}

// One sample at the threshold, all others one below: an octahedron around it.
TEST_F(Cli, RawKeepsVerticesOnSamplesEqualToTheThreshold) {
  isomesh::GridGeometry g;
  g.dims = {5, 5, 5};
  isomesh::DenseVolume v(g, 4.0f);
  v.at(2, 2, 2) = 5.0f;
  isomesh::write_nrrd(path("one.nrrd"), v);
  for (const std::string& method : isomesh::mesh_method_names()) {
    Result r = run("extract " + path("one.nrrd") + " --iso 5 --method " + method + " -o " + path("o.off") + " --stats " + path("o.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json j = read_json(path("o.json"));
    EXPECT_EQ(j["vertex_rule"]["raw"], false);
    EXPECT_EQ(j["vertex_rule"]["min_edge_fraction"], 1e-6);
    EXPECT_NE(r.out.find("vertices kept 1e-06 of an edge from samples"), std::string::npos) << r.out;
    EXPECT_EQ(j["vertices"], 6);
    EXPECT_EQ(j["triangles"], 8);
    EXPECT_EQ(j["closed"], true);
    EXPECT_EQ(j["coincident_vertices"], 0);
    EXPECT_EQ(j["degenerate_triangles"], 0);

    r = run("extract " + path("one.nrrd") + " --iso 5 --vertex-rule raw --method " + method + " -o " + path("o.off") + " --stats " + path("o.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    j = read_json(path("o.json"));
    EXPECT_EQ(j["vertex_rule"]["raw"], true);
    EXPECT_EQ(j["vertex_rule"]["min_edge_fraction"], 0.0);
    EXPECT_NE(r.out.find("raw (--vertex-rule raw)"), std::string::npos) << r.out;
    EXPECT_EQ(j["vertices"], 6);
    EXPECT_EQ(j["coincident_vertices"], 5);
    EXPECT_EQ(j["degenerate_triangles"], 8);
  }
}

TEST_F(Cli, ExtractRejectsANonFiniteThreshold) {
  expect_bad_input(run("extract sphere -r 8 --iso nan -o " + path("x.ply")), "--iso");
  expect_bad_input(run("extract sphere -r 8 --iso inf -o " + path("x.ply")), "--iso");
  expect_bad_input(run("extract sphere -r 8 --nan-as maybe -o " + path("x.ply")), "--nan-as");
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(Cli, SweepPrintsOneRowPerThresholdAndMethod) {
  Result r = run("sweep torus -r 24 --from -0.15 --to 0.15 --count 7");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto rows = table_rows(r.out);
  ASSERT_EQ(rows.size(), 7 * method_count());
  const std::vector<std::string> isos = {"-0.15", "-0.1", "-0.05", "0", "0.05", "0.1", "0.15"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], isos[i / method_count()]);
    EXPECT_EQ(rows[i][1], isomesh::mesh_method_names()[i % method_count()]);
  }

  r = run("sweep torus -r 24 --from 0.1 --to -0.1 --count 3 --method mc");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  rows = table_rows(r.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][0], "0.1");
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows[2][0], "-0.1");

  r = run("sweep torus -r 24 --from 0.05 --to 0.3 --count 1 --method mc,mc");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  rows = table_rows(r.out);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0][0], "0.05");

  // A threshold outside the value range: empty mesh and a warning.
  r = run("sweep sphere -r 16 --from 0 --to 5 --count 2 --method mc");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  rows = table_rows(r.out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][3], "0");
  EXPECT_NE(r.err.find("1 of 2 thresholds lie outside the value range"), std::string::npos) << r.err;

  r = run("sweep torus -r 24 --from -0.1 --to 0.1 --count 3 --quiet --csv " + path("q.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(read_csv(path("q.csv")).size(), 3 * method_count());
}

// The CSV holds exactly the figures `extract --stats` gives at the same threshold.
TEST_F(Cli, SweepCsvMatchesExtractStats) {
  isomesh::write_nrrd(path("holey.nrrd"), holey_ball());
  struct Input {
    std::string args, extract_args;
  };
  for (const Input& in : {Input{"gyroid -r 40 --from -0.4 --to 0.4 --count 5", "gyroid -r 40"},
                          Input{path("holey.nrrd") + " --from 300 --to 900 --count 4 --nan-as inside",
                                path("holey.nrrd") + " --nan-as inside"},
                          Input{path("holey.nrrd") + " --from 600 --to 600 --count 1 --nan-as outside --vertex-rule raw",
                                path("holey.nrrd") + " --nan-as outside --vertex-rule raw"}}) {
    const Result r = run("sweep " + in.args + " --csv " + path("s.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto csv = read_csv(path("s.csv"));
    const auto table = table_rows(r.out);
    ASSERT_EQ(csv.size(), table.size());
    ASSERT_FALSE(csv.empty());
    for (std::size_t i = 0; i < csv.size(); ++i) {
      const auto& row = csv[i];
      EXPECT_EQ(row.at("iso"), table[i][0]);
      EXPECT_EQ(row.at("method"), table[i][1]);
      EXPECT_EQ(row.at("triangles"), table[i][3]);
      const Result e = run("extract " + in.extract_args + " --iso " + row.at("iso") + " --method " + row.at("method") + " -o " +
                           path("e.ply") + " --stats " + path("e.json"));
      ASSERT_EQ(e.exit_code, 0) << e.err;
      const nlohmann::json j = read_json(path("e.json"));
      EXPECT_EQ(std::stod(row.at("iso")), j["iso"].get<double>());
      for (const char* key : {"vertices", "triangles", "components", "euler", "boundary_loops", "non_manifold_edges", "degenerate_triangles"})
        EXPECT_EQ(std::stoll(row.at(key)), j[key].get<long long>()) << key << " at iso " << row.at("iso");
      // Exact: the CSV writes round-trip numbers and the runs are deterministic.
      EXPECT_EQ(std::stod(row.at("area")), j["area"].get<double>()) << row.at("iso");
      EXPECT_EQ(std::stod(row.at("volume")), j["signed_volume"].get<double>()) << row.at("iso");
      EXPECT_GE(std::stod(row.at("seconds")), 0.0);
    }
  }
}

TEST_F(Cli, SweepDrawsAPngChart) {
  const Result r = run("sweep torus -r 24 --from -0.15 --to 0.15 --count 9 --chart " + path("c.png") + " --csv " + path("c.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = slurp(path("c.png"));
  ASSERT_GT(png.size(), 2000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // The first chunk is IHDR, 13 bytes, width and height big-endian.
  EXPECT_EQ(png.substr(8, 8), std::string("\0\0\0\x0dIHDR", 8));
  auto be32 = [&](std::size_t at) {
    return (unsigned(std::uint8_t(png[at])) << 24) | (unsigned(std::uint8_t(png[at + 1])) << 16) |
           (unsigned(std::uint8_t(png[at + 2])) << 8) | unsigned(std::uint8_t(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 900u);
  EXPECT_EQ(be32(20), 1200u);
  EXPECT_NE(png.find("IEND"), std::string::npos);
  // Nothing else is left in the folder (no temporaries).
  EXPECT_EQ(file_count(), 2u);
}

TEST_F(Cli, SweepRejectsBadOptionsAndWritesNothing) {
  const std::string outs = " --csv " + path("x.csv") + " --chart " + path("x.png");
  expect_bad_input(run("sweep sphere -r 8 --from 0 --to 1 --count 0" + outs), "count");
  expect_bad_input(run("sweep sphere -r 8 --from 0 --to 1 --count -3" + outs), "count");
  expect_bad_input(run("sweep sphere -r 8 --from 0 --to 1 --count 2.5" + outs), "count");
  expect_bad_input(run("sweep sphere -r 8 --from abc --to 1" + outs), "from");
  expect_bad_input(run("sweep sphere -r 8 --from nan --to 1" + outs), "--from");
  expect_bad_input(run("sweep sphere -r 8 --from 0 --to inf" + outs), "--to");
  expect_bad_input(run("sweep sphere -r 8 --method nope" + outs), "unknown method 'nope'");
  expect_bad_input(run("sweep sphere -r 8 --method mc,nope" + outs), "unknown method 'nope'");
  expect_bad_input(run("sweep sphere -r 8 --csv /no/such/folder/x.csv --chart " + path("x.png")), "does not exist");
  expect_bad_input(run("sweep sphere -r 8 --csv " + path("x.csv") + " --chart /no/such/folder/x.png"), "does not exist");
  expect_bad_input(run("sweep sphere -r 8 --chart " + path("x.jpg")), ".png");
  expect_bad_input(run("sweep no-such-scene" + outs), "unknown scene");
  expect_bad_input(run("sweep sphere -r 0" + outs), "resolution");
  expect_bad_input(run("sweep sphere --nan-as maybe" + outs), "--nan-as");
  expect_bad_input(run("sweep"), "input");
  // No gnuplot: a clear error before any work, and no CSV either.
  expect_bad_input(run("sweep sphere -r 8 --from 0 --to 0.1 --count 2" + outs, "ISOMESH_GNUPLOT=" + path("no-gnuplot")),
                   "gnuplot-nox");
  expect_bad_input(run("sweep sphere -r 8 --from 0 --to 0.1 --count 2" + outs, "PATH=/nonexistent"), "not on the PATH");
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(Cli, SweepHelpExplainsEveryOption) {
  const Result r = run("sweep --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word : {"--from", "--to", "--count", "--method", "--csv", "--chart", "--resolution", "--voxel-size", "--threads",
                           "--vertex-rule", "--nan-as", "--inf-as", "--quiet", "gnuplot", "boundary_loops", "descending"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  const Result e = run("extract --help");
  for (const char* word : {"--vertex-rule", "--nan-as", "--inf-as", "equal to the threshold"})
    EXPECT_NE(e.out.find(word), std::string::npos) << word;
}

TEST_F(Cli, ConstantVolumeGivesAnEmptyMeshAndAWarning) {
  isomesh::GridGeometry g;
  g.dims = {6, 5, 4};
  isomesh::write_nrrd(path("flat.nrrd"), isomesh::DenseVolume(g, 5.0f));
  for (const std::string iso : {"", " --iso 5", " --iso 4", " --iso 6"}) {
    const Result r = run("extract " + path("flat.nrrd") + iso + " -o " + path("f.ply") + " --stats " + path("f.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const bool at = iso.empty() || iso == " --iso 5";
    EXPECT_NE(r.err.find(at ? "the volume is constant (5), all inside" : "outside the value range [5, 5]"), std::string::npos)
        << iso << ": " << r.err;
    EXPECT_EQ(read_json(path("f.json"))["triangles"], 0);
  }
  const Result r = run("sweep " + path("flat.nrrd") + " --count 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("the volume is constant (5): every mesh is empty"), std::string::npos) << r.err;
  const auto rows = table_rows(r.out);
  ASSERT_EQ(rows.size(), 3 * method_count());
  for (const auto& row : rows) {
    EXPECT_EQ(row[0], "5");
    EXPECT_EQ(row[3], "0");
  }
}

// Options that read alike (issue 17): old names refused with the new one, a
// bad option pointing to its command's help, the listings, the step names.
TEST_F(Cli, RenamedOptionsAndListings) {
  for (const char* command : {"extract sphere -o ", "sweep sphere --csv "}) {
    const Result r = run(std::string(command) + path("x.out") + " --raw");
    expect_bad_input(r, "--raw: renamed --vertex-rule raw");
  }
  expect_bad_input(run("extract sphere -o " + path("x.ply") + " --vertex-rule ties"), "--vertex-rule");
  for (const char* command : {"extract", "render", "info"}) {
    const Result r = run(std::string(command) + " sphere --no-such-option");
    expect_bad_input(r, std::string("(see isomesh ") + command + " --help)");
  }
  EXPECT_EQ(run("info --help").out.find("--vertex-rule"), std::string::npos);
  EXPECT_NE(run("extract --help").out.find("--smooth INT:in 0..10000=0"), std::string::npos);
  EXPECT_EQ(file_count(), 0u);

  // Every built-in scene, one line each, with its threshold.
  const Result scenes = run("scenes");
  ASSERT_EQ(scenes.exit_code, 0) << scenes.err;
  std::vector<std::string> first_words;
  std::istringstream lines(scenes.out);
  for (std::string line; std::getline(lines, line);) {
    first_words.push_back(line.substr(0, line.find(' ')));
    EXPECT_NE(line.find("(iso "), std::string::npos) << line;
  }
  EXPECT_EQ(first_words, isomesh::builtin_scene_names());
  const Result formats = run("formats");
  ASSERT_EQ(formats.exit_code, 0) << formats.err;
  for (const char* word : {"NRRD", "NIfTI-1", "DICOM", "--raw-dims", "--frame", ".vtp"})
    EXPECT_NE(formats.out.find(word), std::string::npos) << word;
  // The format paragraph lives there, not in each command's help.
  EXPECT_EQ(run("extract --help").out.find("--raw-endian little|big (default little)"), std::string::npos);
  EXPECT_NE(run("extract --help").out.find("isomesh formats"), std::string::npos);

  // Error bounds in voxels, or in world units with mm: -r 32 on the sphere's
  // 1.2-wide box is 0.0375 per voxel, so 0.5 voxel is 0.01875.
  const Result v = run("extract sphere -r 32 --max-error 0.5 -o " + path("v.ply"));
  const Result w = run("extract sphere -r 32 --max-error 0.01875mm -o " + path("w.ply"));
  ASSERT_EQ(v.exit_code, 0) << v.err;
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_TRUE(slurp(path("v.ply")) == slurp(path("w.ply")));
  EXPECT_NE(w.out.find("within 0.5 voxel (0.01875 world units)"), std::string::npos) << w.out;
  expect_bad_input(run("extract sphere --max-error 1m -o " + path("x.ply")), "--max-error");
  expect_bad_input(run("extract sphere --max-error -1 -o " + path("x.ply")), "--max-error");

  // --tolerance is in world units (the voxel is what it chooses), written plain or with mm.
  const Result t1 = run("extract sphere --tolerance 0.01 -o " + path("t1.ply"));
  const Result t2 = run("extract sphere --tolerance 0.01mm -o " + path("t2.ply"));
  ASSERT_EQ(t2.exit_code, 0) << t2.err;
  EXPECT_TRUE(slurp(path("t1.ply")) == slurp(path("t2.ply")));
  expect_bad_input(run("extract sphere --tolerance 0.01m -o " + path("x.ply")), "--tolerance");

  // The post-processing time is named by the steps that ran.
  const Result s = run("extract sphere -r 16 --smooth 2 -o " + path("s.ply"));
  const std::string seconds = s.out.substr(s.out.find("\nseconds"), s.out.find('\n', s.out.find("\nseconds") + 1) - s.out.find("\nseconds"));
  EXPECT_NE(seconds.find(", smooth "), std::string::npos) << seconds;
  EXPECT_EQ(seconds.find("refine"), std::string::npos) << seconds;
}
