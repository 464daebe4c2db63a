// `isomesh extract --sparse`: the same mesh file content as the dense path (as
// a set of triangles, each a triple of written vertex positions and normals),
// the sparse grid saved with --save-volume, its figures, and its errors.
#include "cli_runner.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Result = isomesh::test::CliResult;
using isomesh::test::expect_bad_input;
using SparseCli = isomesh::test::CliTest;

// An OBJ file's triangles as text triples "v ... | vn ...", rotated so the
// smallest comes first (winding kept), sorted.
std::vector<std::array<std::string, 3>> obj_triangles(const std::string& text) {
  std::vector<std::string> v, vn;
  std::vector<std::array<std::string, 3>> tris;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) v.push_back(line.substr(2));
    else if (line.rfind("vn ", 0) == 0) vn.push_back(line.substr(3));
    else if (line.rfind("f ", 0) == 0) {
      std::istringstream f(line.substr(2));
      std::array<std::string, 3> t;
      for (std::string& c : t) {
        std::string ref;
        f >> ref;
        const std::size_t i = std::stoul(ref.substr(0, ref.find('/'))) - 1;
        c = v.at(i) + " | " + vn.at(i);
      }
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      tris.push_back(t);
    }
  }
  std::sort(tris.begin(), tris.end());
  return tris;
}

nlohmann::json stats(const std::string& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

TEST_F(SparseCli, WritesTheSameMeshAsTheDensePath) {
  for (const std::string scene : {"csg", "cloud"}) {
    for (const std::string method : {"mc", "mc33"}) {
      SCOPED_TRACE(scene + " " + method);
      const std::string common = "extract " + scene + " -r 40 --method " + method + " -q";
      const Result d = run(common + " -o " + path("d.obj") + " --stats " + path("d.json"));
      ASSERT_EQ(d.exit_code, 0) << d.err;
      const Result s = run(common + " --sparse -o " + path("s.obj") + " --stats " + path("s.json"));
      ASSERT_EQ(s.exit_code, 0) << s.err;
      const auto td = obj_triangles(slurp(path("d.obj"))), ts = obj_triangles(slurp(path("s.obj")));
      ASSERT_GT(td.size(), 1000u);
      EXPECT_EQ(td.size(), ts.size());
      // mc33's vertices inside cells may differ in the last bits, which the
      // 10 written digits can show; every other vertex is bit-identical.
      std::vector<std::array<std::string, 3>> only;
      std::set_symmetric_difference(td.begin(), td.end(), ts.begin(), ts.end(), std::back_inserter(only));
      if (method == "mc") EXPECT_TRUE(only.empty()) << only.size() << " triangles differ";
      else EXPECT_LE(only.size(), td.size() / 100);
      const nlohmann::json jd = stats(path("d.json")), js = stats(path("s.json"));
      for (const char* key : {"vertices", "triangles", "euler", "components", "closed", "manifold"}) EXPECT_EQ(jd[key], js[key]) << key;
      EXPECT_NEAR(jd["area"].get<double>(), js["area"].get<double>(), 1e-9 * jd["area"].get<double>());
      EXPECT_EQ(jd["grid"], js["grid"]);  // the same lattice
      EXPECT_TRUE(js.contains("sparse"));
      EXPECT_FALSE(jd.contains("sparse"));
    }
  }
}

TEST_F(SparseCli, SmallShapeInABigBoxStoresLittle) {
  std::ofstream(path("small.json")) << R"({"iso": 0, "bounds": [[-1, -1, -1], [1, 1, 1]],
    "field": {"type": "translate", "offset": [0.3, 0.1, -0.2], "child": {"type": "sphere", "radius": 0.08}}})";
  const Result r = run("extract " + path("small.json") + " --sparse -r 160 -o " + path("s.ply") + " --stats " + path("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = stats(path("s.json"));
  EXPECT_LT(j["sparse"]["stored_share"].get<double>(), 0.02);
  EXPECT_EQ(j["sparse"]["lattice_samples"].get<long long>(), 163ll * 163 * 163);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["euler"], 2);
  EXPECT_NE(r.out.find("samples stored"), std::string::npos);
}

TEST_F(SparseCli, SaveVolumeWritesTheSparseGrid) {
  const Result a = run("extract torus -r 40 --sparse -o " + path("a.ply") + " --stats " + path("a.json") + " --save-volume " +
                       path("t.vdb"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  // Meshing the saved grid (densified over its stored samples) gives the same mesh.
  const Result b = run("extract " + path("t.vdb") + " --iso 0 -o " + path("b.ply") + " --stats " + path("b.json"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const nlohmann::json ja = stats(path("a.json")), jb = stats(path("b.json"));
  EXPECT_EQ(ja["triangles"], jb["triangles"]);
  EXPECT_EQ(ja["vertices"], jb["vertices"]);
  EXPECT_NEAR(ja["area"].get<double>(), jb["area"].get<double>(), 1e-9);
  EXPECT_EQ(jb["closed"], true);
}

TEST_F(SparseCli, RefusesVolumeFilesAndVolumeOptions) {
  ASSERT_EQ(run("extract sphere -r 16 -q -o " + path("a.ply") + " --save-volume " + path("s.vdb")).exit_code, 0);
  const std::size_t before = file_count();
  expect_bad_input(run("extract " + path("s.vdb") + " --sparse -o " + path("x.ply")), "--sparse voxelizes scenes");
  expect_bad_input(run("extract sphere --sparse --roi 0,0,0,4,4,4 -o " + path("x.ply")), "--sparse");
  EXPECT_EQ(file_count(), before);  // no output left behind
  const Result h = run("extract --help");
  EXPECT_NE(h.out.find("--sparse"), std::string::npos);
}

}  // namespace
