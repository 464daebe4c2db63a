// `mpirun -np N isomesh extract`: the ranks' shared file is the
// single-process output byte for byte, at N = 1 to 4 (oversubscribed on this
// 2-core machine), for mc and mc33, raw and NRRD (gzip: each rank inflates
// up to its slab) inputs, with ranks meshing their slab in one piece or in
// slabs of their own; the figures joined over the ranks (components, Euler
// characteristic, boundary) are the single process's; the report names
// every rank's slab; --pieces writes VTK's parallel pieces, read back as the
// single-process mesh; a bad input is one line from rank 0 and no file.
// Skipped where mpirun or an MPI build is missing.
#include "cli_runner.h"
#include "gzip_bytes.h"

#include <nlohmann/json.hpp>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <array>
#include <vector>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

namespace {

using Result = isomesh::test::CliResult;

constexpr int kNx = 21, kNy = 18, kNz = 31;
// OpenMPI refuses root without these (CI runs as root).
const char* const kMpiEnv = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1";

std::string ball_samples() {
  std::mt19937 rng(9);
  std::string out;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        const double r = std::sqrt(std::pow(i - 10.2, 2) + std::pow(j - 8.7, 2) + std::pow(k - 15.1, 2));
        out += char(std::clamp(240.0 - 15.0 * r + double(rng() % 40), 0.0, 255.0));
      }
  return out;
}

using isomesh::test::gzip_bytes;

class MpiCli : public isomesh::test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
#ifdef ISOMESH_UNDER_SANITIZERS
    GTEST_SKIP() << "under the sanitizers: OpenMPI's allocations that outlive MPI_Finalize are leaks to LeakSanitizer";
#endif
    if (std::system("command -v mpirun > /dev/null") != 0) GTEST_SKIP() << "mpirun (openmpi-bin) is missing";
    const Result probe = run("--version");
    if (probe.out.find("MPI") == std::string::npos) GTEST_SKIP() << "this isomesh was built without MPI: " << probe.out;
    // mpirun itself must be able to start processes here (a container may
    // lack what OpenMPI's launcher needs): that is the machine's, not isomesh's.
    const Result launcher = run_executable("mpirun", "--oversubscribe -np 2 true", kMpiEnv);
    if (launcher.exit_code != 0) GTEST_SKIP() << "mpirun cannot start two processes here: " << launcher.err;
  }
  Result mpirun(int np, const std::string& args) const {
    return run_executable("mpirun", "--oversubscribe -np " + std::to_string(np) + " " + std::string(ISOMESH_EXE) + " " + args,
                          kMpiEnv);
  }
  void put(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  }
};

TEST_F(MpiCli, EveryRankCountWritesTheSingleProcessBytes) {
  const std::string samples = ball_samples();
  put("ball.raw", samples);
  const std::string sizes = std::to_string(kNx) + " " + std::to_string(kNy) + " " + std::to_string(kNz);
  put("ball.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: " + sizes +
                       "\nspace: right-anterior-superior\nspace directions: (0.5,0,0) (0,0.5,0.2) (0,-0.1,1.5)\n"
                       "space origin: (1,2,3)\nencoding: gzip\n\n" + gzip_bytes(samples));
  const std::string raw = path("ball.raw") + " --raw-dims " + std::to_string(kNx) + "," + std::to_string(kNy) + "," +
                          std::to_string(kNz) + " --raw-type uint8";
  for (const std::string input : {raw, path("ball.nrrd")})
    for (const std::string method : {"mc", "mc33"}) {
      SCOPED_TRACE(input + " " + method);
      const std::string common = "extract " + input + " --iso 110 --method " + method;
      const Result one = run(common + " -q -o " + path("one.ply") + " --stats " + path("one.json"));
      ASSERT_EQ(one.exit_code, 0) << one.err;
      const std::string expected = slurp(path("one.ply"));
      std::ifstream one_file(path("one.json"));
      const nlohmann::json w = nlohmann::json::parse(one_file);
      for (int np = 1; np <= 4; ++np)
        for (const std::string slabs : {"", " --slab-height 2"}) {
          SCOPED_TRACE("np " + std::to_string(np) + slabs);
          const Result r = mpirun(np, common + slabs + " -o " + path("shared.ply") + " --stats " + path("shared.json"));
          ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
          EXPECT_EQ(slurp(path("shared.ply")), expected);
          std::ifstream f(path("shared.json"));
          const nlohmann::json s = nlohmann::json::parse(f);
          // The figures joined over the ranks' faces are the whole mesh's.
          for (const char* key : {"vertices", "triangles", "components", "euler", "boundary_edges", "non_manifold_edges", "closed"})
            EXPECT_EQ(s[key], w[key]) << key;
          EXPECT_NEAR(s["area"].get<double>(), w["area"].get<double>(), 1e-9 * w["area"].get<double>());
          if (np > 1) {
            EXPECT_EQ(s["ranks"], np);
            ASSERT_EQ(s["rank_figures"].size(), std::size_t(np));
            EXPECT_EQ(s["rank_figures"][0]["layers"][0], 0);
            EXPECT_EQ(s["rank_figures"][np - 1]["layers"][1], kNz - 1);
          }
        }
    }
}

// --pieces: OUT.pvtp naming a .vtp per rank, read back by VTK's parallel
// reader as one dataset: every triangle of the single-process mesh, each as
// the same triple of positions, the shared faces' vertices once per piece.
TEST_F(MpiCli, PiecesReadBackAsTheSingleProcessMesh) {
  put("ball.raw", ball_samples());
  const std::string common = "extract " + path("ball.raw") + " --raw-dims " + std::to_string(kNx) + "," + std::to_string(kNy) +
                             "," + std::to_string(kNz) + " --raw-type uint8 --iso 110 -q";
  ASSERT_EQ(run(common + " -o " + path("one.vtp")).exit_code, 0);
  const auto triangles = [](vtkPolyData* pd) {
    std::vector<std::array<float, 9>> out;
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    vtkCellArray* polys = pd->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
      std::array<float, 9> t{};
      for (int c = 0; c < 3; ++c) {
        double p[3];
        pd->GetPoint(ids[c], p);
        for (int a = 0; a < 3; ++a) t[std::size_t(3 * c + a)] = float(p[a]);
      }
      out.push_back(t);
    }
    return out;
  };
  vtkNew<vtkXMLPolyDataReader> one;
  one->SetFileName(path("one.vtp").c_str());
  one->Update();
  const auto expected = triangles(one->GetOutput());
  for (int np : {2, 3}) {
    SCOPED_TRACE(np);
    const Result r = mpirun(np, common + " --pieces -o " + path("p.pvtp"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int k = 0; k < np; ++k) EXPECT_TRUE(std::filesystem::exists(path("p_" + std::to_string(k) + ".vtp")));
    vtkNew<vtkXMLPPolyDataReader> pieces;
    pieces->SetFileName(path("p.pvtp").c_str());
    pieces->Update();
    EXPECT_EQ(triangles(pieces->GetOutput()), expected);  // the single-process order: pieces in rank order
    EXPECT_NE(pieces->GetOutput()->GetPointData()->GetNormals(), nullptr);
  }
  const Result wrong = mpirun(2, common + " --pieces -o " + path("p.ply"));
  EXPECT_NE(wrong.err.find("--pieces: the output names the pieces: give OUT.pvtp"), std::string::npos) << wrong.err;
}

TEST_F(MpiCli, BadInputIsOneLineFromRankZeroAndNoFile) {
  put("short.raw", std::string(100, '\0'));
  const Result r = mpirun(3, "extract " + path("short.raw") + " --raw-dims 10,10,10 --raw-type uint8 --iso 1 -o " + path("x.ply"));
  EXPECT_NE(r.exit_code, 0);
  // One rank says it (mpirun adds its own lines, and may stop the other ranks with SIGTERM).
  EXPECT_NE(r.err.find("900 bytes short"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("900 bytes short"), r.err.rfind("900 bytes short")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("x.ply")));
  // More ranks than cell layers.
  put("thin.raw", std::string(10 * 10 * 3, '\x05'));
  const Result t = mpirun(3, "extract " + path("thin.raw") + " --raw-dims 10,10,3 --raw-type uint8 --iso 1 -o " + path("x.ply"));
  EXPECT_NE(t.exit_code, 0);
  EXPECT_NE(t.err.find("3 ranks for 2 cell layers"), std::string::npos) << t.err;
  EXPECT_FALSE(std::filesystem::exists(path("x.ply")));
}

}  // namespace
