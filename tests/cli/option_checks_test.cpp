// Every option of every command, given hostile values (NaN, Inf, -1, 0, empty,
// huge, 2^64, stray separators): exit code 2, exactly one line on stderr that
// names the option, and no file written. Then the checks that need more than
// one option or the machine: outputs naming one file, work too large for
// memory or time, a gnuplot that never returns, scene files nested too deep.
#include "cli_runner.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using isomesh::test::CliResult;
using OptionChecks = isomesh::test::CliTest;

// A command that works as given, with its outputs in the test folder ("@/").
struct Command {
  std::string name, base;
};

// An option and the values it must refuse.
struct Hostile {
  std::string option;              // as typed, also what the message must name
  std::vector<std::string> values;
  std::string named = "";          // what the message names, if not `option`
  std::string with = "";           // other arguments the value needs (e.g. --mode iso)
  std::string base = "";           // the command line to add it to, if not the table's
};

const std::vector<std::string> kReal = {"nan", "inf", "-inf", "", "1e400", "abc", "1,2", "1 2"};
const std::vector<std::string> kPositive = {"nan", "inf", "", "0", "-1", "1e400", "1,2"};
const std::vector<std::string> kCount = {"-1", "", "2.5", "18446744073709551616", "9223372036854775808", "abc", "1,2"};
const std::vector<std::string> kText = {""};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Options shared by the commands that voxelize or read a volume; `loaded`:
// with the values only judged once the volume is there (--roi beyond it).
// They are registered by one function for all: extract takes every value,
// the other commands the first `few` of each (and the ones that need loading).
std::vector<Hostile> grid_and_volume(bool loaded = true, std::size_t few = 1000) {
  std::vector<Hostile> h = {
      {"--resolution", with(kCount, {"0", "100001"})},
      {"-r", {"0", "-5", "18446744073709551616"}, "--resolution"},
      {"--voxel-size", kPositive},
      {"--threads", with(kCount, {"2147483647", "100000"})},
      {"-j", {"-1", "2147483647"}, "--threads"},
      {"--raw-dims", {"", "0,1,1", "1,1", "1,,1", "nan,1,1", "18446744073709551616,1,1"}, "--raw-dims",
       "--raw-type uint8"},
      {"--raw-type", {"", "uint7"}, "--raw-type", "--raw-dims 2,2,2"},
      {"--raw-endian", {"", "middle"}, "--raw-endian", "--raw-dims 2,2,2 --raw-type uint8"},
      {"--spacing", {"", "nan,1,1", "1,1", "0,1,1", "-1,1,1", "inf,1,1", "1;1;1"}, "--spacing", "--raw-dims 2,2,2 --raw-type uint8"},
      {"--raw-header", {"", "-1", "18446744073709551616", "1.5"}, "--raw-header", "--raw-dims 2,2,2 --raw-type uint8"},
      {"--grid", kText},
      {"--roi", with({"", "0,0,0,1,1", "-1,0,0,1,1,1", "1,0,0,0,1,1", "0,0,0,1,1,1,", "0,0,0,1,1,18446744073709551616"},
                     loaded ? std::vector<std::string>{"0,0,0,99,99,99"} : std::vector<std::string>{})},
      {"--downsample", with(kCount, loaded ? std::vector<std::string>{"0", "1025", "64"} : std::vector<std::string>{"0", "1025"})},
  };
  for (Hostile& o : h) {
    if (o.values.size() <= few) continue;
    const std::string last = o.values.back();
    o.values.resize(few);
    if (loaded && (o.option == "--roi" || o.option == "--downsample")) o.values.push_back(last);
  }
  return h;
}

std::vector<Hostile> non_finite() { return {{"--nan-as", {"", "maybe"}}, {"--inf-as", {"", "maybe"}}}; }

std::vector<Hostile> concat(std::vector<Hostile> a, const std::vector<Hostile>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct Table {
  Command command;
  std::vector<Hostile> options;
};

std::vector<Table> tables() {
  return {
      {{"extract", "extract sphere -r 8 -o @/x.ply --stats @/x.json"},
       concat(concat(grid_and_volume(), non_finite()),
              {{"input", {""}, "input"},
               {"--iso", kReal},
               {"--method", {"", "nope"}},
               {"--tolerance", kPositive, "--tolerance", "", "extract sphere -o @/x.ply"},
               {"--max-triangles", with(kCount, {"0", "4000000001"}), "--max-triangles", "", "extract sphere -o @/x.ply"},
               {"-o", {""}, "--output"},
               {"--stats", kText},
               {"--smooth", with(kCount, {"10001"})},
               {"--max-error", with(kReal, {"-1", "1e7"})},
               {"--format", {"", "nope"}},
               {"--save-volume", kText}})},
      {{"render", "render sphere -r 8 --size 8x8 -o @/x.png"},
       concat(grid_and_volume(true, 2),
              {{"input", {""}, "input"},
               {"-o", {""}, "--output"},
               {"--mode", {"", "nope"}},
               {"--iso", kReal, "--iso", "--mode iso"},
               {"--depth", kText, "--depth", "--mode iso"},
               {"--normals", kText, "--normals", "--mode iso"},
               {"--size", {"", "0x8", "8x", "8x8x8", "nanx8", "-8x8", "16385x8", "8,8", "18446744073709551616x8"}},
               {"--step", with(kPositive, {"1e-9", "5e-324", "0.009", "101"})},
               {"--step", {"1e-9", "5e-324"}, "--step", "--mode iso"},
               {"--shadow-step", with(kPositive, {"1e-9", "5e-324", "101"})},
               {"--phase", {"", "nope", "hg:nan", "hg:2"}},
               {"--transfer", {"", "nope", "ramp:nan:1", "ramp:1"}},
               {"--optical-depth", with(kReal, {"-1"})},
               {"--fog", with(kReal, {"-0.1", "1"}), "--fog", "--mode fog"},
               {"--fog-color", {"", "nan,0,0", "1,1", "-1,0,0", "1;1;1"}, "--fog-color", "--mode fog"},
               {"--light", {"", "dir:0,0,0", "dir:nan,0,0", "spot:1,1,1", "dir:1,1", "point:1e308,0,0"}},
               {"--eye", {"", "nan,0,0", "1,1", "1e308,0,0"}},
               {"--target", {"", "nan,0,0"}, "--target", "--eye 3,3,3"},
               {"--up", {"", "0,0,0", "nan,1,0"}, "--up", "--eye 3,3,3"},
               {"--fov", with(kReal, {"0", "180", "-10"})},
               {"--camera-from", {"", "0,0,0", "nan,1,1", "1e308,1e308,1e308", "1,1", "1;1;1"}},
               {"--background", {"", "nan,0,0", "-1,0,0", "1,1"}},
               {"--ambient", with(kReal, {"-1"})},
               {"--exposure", with(kReal, {"65", "-64.5"})},
               {"--tone-map", {"", "nope", "Filmic"}},
               {"--camera-from", {"1,1,1"}, "--camera-from and --eye", "--eye 3,3,3"},
               {"--pfm", kText}})},
      {{"compare", "compare sphere -r 8 --size 8x8 -o @/x.png --stats @/x.json"},
       concat(concat(grid_and_volume(true, 2), non_finite()),
              {{"input", {""}, "input"},
               {"--iso", kReal},
               {"--method", {"", "nope"}},
               {"--size", {"", "0x8", "nanx8", "16385x16385"}},
               {"--step", with(kPositive, {"1e-9", "5e-324", "101"})},
               {"--eye", {"", "nan,0,0", "1,1", "1e308,0,0"}},
               {"--target", {"", "nan,0,0"}, "--target", "--eye 3,3,3"},
               {"--up", {"", "0,0,0", "nan,1,0"}, "--up", "--eye 3,3,3"},
               {"--fov", with(kReal, {"0", "180", "-10"})},
               {"--camera-from", {"", "0,0,0", "nan,1,1", "1e308,1e308,1e308", "1,1"}},
               {"-o", {""}, "--output"},
               {"--stats", kText}})},
      {{"sweep", "sweep sphere -r 8 --count 2 --csv @/x.csv"},
       concat(concat(grid_and_volume(true, 2), non_finite()),
              {{"input", {""}, "input"},
               {"--from", kReal},
               {"--to", kReal},
               {"--count", with(kCount, {"0", "100001"})},
               {"-n", {"0", "-1"}, "--count"},
               {"--method", {"", "nope", "mc,,mc33", "mc,", ",mc", "mc;mc33"}},
               {"--csv", kText},
               {"--chart", kText}})},
      {{"bench", "bench --scene sphere --resolutions 8 --method mc --repeats 1 --csv @/x.csv"},
       {{"--scene", {"", "nope"}},
        {"--resolutions", {"", "2", "2049", "8,,16", "8,", "nan", "-8", "18446744073709551616", "8;16"}},
        {"--method", {"", "nope", "mc,,mc33", "mc,"}},
        {"--repeats", with(kCount, {"0", "1001"})},
        {"--threads", with(kCount, {"2147483647"})},
        {"--error-triangles", with(kCount, {"0"})},
        {"--cgal-max-resolution", with(kCount, {"2049"})},
        {"--raymarch-steps", {"", "0", "nan", "inf", "1e-9", "1,,2", "101"}, "--raymarch-steps", "--method raymarch-iso"},
        {"--raymarch-size", {"", "0x8", "nanx8"}, "--raymarch-size", "--method raymarch-iso"},
        {"--csv", kText},
        {"--chart", kText}}},
      {{"info", "info sphere -r 8 --stats @/x.json"},
       concat(grid_and_volume(true, 2), {{"input", {""}, "input"}, {"--bins", with(kCount, {"0", "4097"})}, {"--stats", kText}})},
      // view: only what is judged before the X display is needed.
      {{"view", "view sphere -r 8 --screenshot @/x.png"},
       concat(concat(grid_and_volume(false, 2), non_finite()),
              {{"input", {""}, "input"},
               {"--iso", kReal},
               {"--method", {"", "nope"}},
               {"--size", {"", "0x8", "nanx8"}},
               {"--screenshot", kText},
               {"--labels", {"5-3", "x", "1,,2"}},
               {"--background", {"x", "1.5"}},
               {"--smooth", {"10001", "-1"}}})},
      // labels: its own options are judged before the input is read.
      {{"labels", "labels sphere -o @/x.ply"},
       {{"input", {""}, "input"},
        {"--labels", {"", "5-3", "x", "1,,2", "1-", "-", "1-99999999"}},
        {"--background", {"", "x", "1.5", "99999999999"}},
        {"--smooth", with(kCount, {"10001"})},
        {"--threads", with(kCount, {"100000"})},
        {"--names", kText},
        {"--stats", kText},
        {"--format", {"", "nope"}}}},
  };
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// One test per command (they run side by side under ctest -j).
class EveryOption : public isomesh::test::CliTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(EveryOption, RefusesHostileValuesInOneLine) {
  int cases = 0;
  for (const Table& t : tables()) {
    if (t.command.name != GetParam()) continue;
    for (const Hostile& h : t.options) {
      for (const std::string& v : h.values) {
        std::string args = replace_all(h.base.empty() ? t.command.base : h.base, "@", dir_.string());
        if (h.option == "input") {
          // The positional input replaces the first word after the command.
          const std::size_t sp = args.find(' '), sp2 = args.find(' ', sp + 1);
          args = args.substr(0, sp) + " " + quoted(v) + args.substr(sp2);
        } else {
          // A later value replaces an earlier one: the hostile value goes last,
          // as --opt=-1 where it starts with '-' (else CLI11 may take it for an option).
          args += (h.with.empty() ? "" : " " + h.with) + " " + h.option +
                  (v.starts_with("-") && h.option.starts_with("--") ? "=" : " ") + quoted(v);
        }
        // view without an X display: the option errors come first either way.
        const CliResult r = run(args, t.command.name == "view" ? "DISPLAY=" : "");
        const std::string named = h.named.empty() ? h.option : h.named;
        const std::string what = args;
        EXPECT_EQ(r.exit_code, 2) << what << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << "\n" << r.err;
        EXPECT_NE(r.err.find(named), std::string::npos) << what << "\nexpected the message to name " << named << ":\n" << r.err;
        EXPECT_EQ(file_count(), 0u) << what;
        ++cases;
      }
    }
  }
  EXPECT_GT(cases, 10);
  std::cout << cases << " hostile values refused\n";
}

INSTANTIATE_TEST_SUITE_P(Commands, EveryOption, ::testing::Values("extract", "render", "compare", "sweep", "bench", "info", "view", "labels"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// The cases of issue 13, each by its own command line.
TEST_F(OptionChecks, ReportedCasesAreOneLineNamingTheOption) {
  const std::string d = dir_.string();
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"extract sphere --max-triangles 1 -o " + d + "/x.ply", "--max-triangles"},
      {"extract sphere --tolerance 1e-9 --max-triangles 100 -o " + d + "/x.ply", "--tolerance"},
      {"extract sphere --voxel-size nan -o " + d + "/x.ply", "--voxel-size"},
      {"extract sphere --voxel-size 1e-300 -o " + d + "/x.ply", "--voxel-size 1e-300"},
      {"extract sphere -r 8 --roi 0,0,0,99,99,99 -o " + d + "/x.ply", "--roi 0,0,0,99,99,99: not inside sphere's samples (dims 11 x 11 x 11"},
      {"extract sphere -r 8 --downsample 12 -o " + d + "/x.ply", "--downsample 12: larger than sphere's volume (dims 11 x 11 x 11)"},
      {"extract sphere -r 8 --roi 0,0,0,3,3,3 --downsample 5 -o " + d + "/x.ply", "after --roi (dims 4 x 4 x 4)"},
      {"extract sphere -r 50000 -o " + d + "/x.ply", "--resolution 50000: a grid of 50003 x 50003 x 50003 float samples: needs "},
      {"extract sphere -j 2147483647 -o " + d + "/x.ply", "at most"},
      {"extract sphere --tolerance nan -o " + d + "/x.ply", "--tolerance"},
      {"extract sphere --max-triangles 18446744073709551616 -o " + d + "/x.ply", "--max-triangles"},
      {"extract sphere --iso '' -o " + d + "/x.ply", "--iso"},
      {"render sphere --step 1e-9 -o " + d + "/x.png", "--step"},
      {"render sphere --shadow-step 1e-9 -o " + d + "/x.png", "--shadow-step"},
      {"render sphere --mode iso --step 5e-324 -o " + d + "/x.png", "--step"},
      {"render sphere --step 0.01 -r 100000 -o " + d + "/x.png", "samples along a ray"},
      {"render sphere --voxel-size 1e-12 -o " + d + "/x.png", "--step 0.5 with --voxel-size 1e-12"},
      {"render sphere --camera-from 1e308,1e308,1e308 -o " + d + "/x.png", "--camera-from"},
      {"render sphere --transfer '' -o " + d + "/x.png", "--transfer"},
      {"sweep sphere -r 8 --from '' --to 1", "--from"},
      {"sweep sphere -r 8 --method mc,,mc33", "--method"},
      {"bench --threads -1 --scene sphere --resolutions 8 --method mc --repeats 1", "--threads"},
  };
  for (const Case& c : cases) {
    const CliResult r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(file_count(), 0u) << c.args;
  }
}

TEST_F(OptionChecks, WorkLargerThanMemoryIsRefusedWithWhatItNeeds) {
  const double memory = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGE_SIZE));
  if (memory >= 4099.0 * 4099.0 * 4099.0 * 4.0) GTEST_SKIP() << "this machine holds a 4096^3 grid";
  isomesh::test::expect_bad_input(run("extract sphere --resolution 4096 -o " + path("x.ply")),
                                  "--resolution 4096: a grid of 4099 x 4099 x 4099 float samples: needs 275 GB; the machine has ");
  isomesh::test::expect_bad_input(run("info sphere -r 4096"), "--resolution 4096: a grid of");
  // compare keeps 160 bytes a pixel: 43 GB at the largest size.
  if (memory < 16384.0 * 16384.0 * 160.0)
    isomesh::test::expect_bad_input(run("compare sphere -r 8 --size 16384x16384 -o " + path("x.png")),
                                    "--size 16384x16384 (images of 160 bytes a pixel): needs 42.9 GB");
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(OptionChecks, BoundaryValuesAreStillTaken) {
  // The largest thread count the error names is taken, one more is not;
  // the finest and coarsest steps and a plus sign are accepted.
  const CliResult too_many = run("extract sphere -r 8 -j 2147483647 -o " + path("a.ply"));
  const std::size_t at = too_many.err.find("at most ");
  ASSERT_NE(at, std::string::npos) << too_many.err;
  const int most = std::stoi(too_many.err.substr(at + 8));
  EXPECT_GE(most, 4);
  EXPECT_EQ(run("extract sphere -r 8 -j " + std::to_string(most + 1) + " -o " + path("a.ply")).exit_code, 2);
  EXPECT_EQ(run("extract sphere -r 8 -j " + std::to_string(most) + " -o " + path("a.ply")).exit_code, 0);
  EXPECT_EQ(run("extract sphere -r +8 --iso +0 -o " + path("b.ply")).exit_code, 0);
  EXPECT_EQ(run("render sphere --size 4x4 --step 100 --shadow-step 0.01 -r 4 -o " + path("c.png")).exit_code, 0);
  EXPECT_EQ(run("sweep sphere -r 8 --count 1 --method mc --method mc33,mc").exit_code, 0);
  EXPECT_EQ(file_count(), 3u);
}

TEST_F(OptionChecks, TwoOutputsOfOneCommandMayNotNameOneFile) {
  const std::string d = dir_.string();
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"render sphere --mode iso --size 8x8 -o " + d + "/x.png --depth " + d + "/a.pfm --normals " + d + "/a.pfm",
       "--depth " + d + "/a.pfm and --normals " + d + "/a.pfm: name the same file"},
      {"render sphere --mode iso --size 8x8 -o " + d + "/x.png --depth " + d + "/a.pfm --normals " + d + "/./a.pfm", "name the same file"},
      {"render sphere --size 8x8 -o " + d + "/x.png --pfm " + d + "/sub/../a.pfm --depth " + d + "/a.pfm --mode iso",
       "--pfm"},
      {"extract sphere -r 8 -o " + d + "/x.ply --stats " + d + "/x.ply", "-o " + d + "/x.ply and --stats"},
      {"compare sphere -r 8 --size 8x8 -o " + d + "/x.png --stats " + d + "/x.png", "name the same file"},
      {"sweep sphere -r 8 --count 2 --csv " + d + "/x.png --chart " + d + "/x.png", "--csv"},
      {"bench --scene sphere --resolutions 8 --method mc --repeats 1 --csv " + d + "/x.png --chart " + d + "/x.png", "--csv"},
  };
  std::filesystem::create_directories(dir_ / "sub");
  for (const Case& c : cases) {
    const CliResult r = run(c.args, "ISOMESH_GNUPLOT=/bin/true");
    isomesh::test::expect_bad_input(r, c.message);
    EXPECT_EQ(file_count(), 1u) << c.args;  // the folder "sub" only
  }
  // Two names of one existing file (a hard link): the same device and inode.
  { std::ofstream(path("old.pfm")) << "keep"; }
  std::filesystem::create_hard_link(path("old.pfm"), path("link.pfm"));
  const CliResult r = run("render sphere --mode iso --size 8x8 -o " + path("x.png") + " --depth " + path("old.pfm") + " --normals " +
                          path("link.pfm"));
  isomesh::test::expect_bad_input(r, "name the same file");
  EXPECT_EQ(slurp(path("old.pfm")), "keep");
  EXPECT_EQ(file_count(), 3u);
}

// A gnuplot that never returns is stopped after $ISOMESH_GNUPLOT_TIMEOUT:
// one line, exit code 1, no chart, no CSV, no temporary file left.
TEST_F(OptionChecks, AGnuplotThatHangsIsStopped) {
  std::filesystem::create_directories(dir_ / "bin");
  {
    std::ofstream f(dir_ / "bin" / "gnuplot");
    f << "#!/bin/sh\nexec sleep 60\n";
  }
  std::filesystem::permissions(dir_ / "bin" / "gnuplot", std::filesystem::perms::owner_all);
  const std::string env = "PATH=" + (dir_ / "bin").string() + ":/usr/bin:/bin ISOMESH_GNUPLOT_TIMEOUT=1";
  for (const std::string& args : {"sweep sphere -r 8 --count 2 --csv " + path("x.csv") + " --chart " + path("x.png"),
                                   "bench --scene sphere --resolutions 8 --method mc --repeats 1 --csv " + path("x.csv") +
                                       " --chart " + path("x.png")}) {
    const auto t0 = std::chrono::steady_clock::now();
    const CliResult r = run(args, env);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("did not finish within 1 s"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_LT(seconds, 30.0);
    EXPECT_EQ(file_count(), 1u) << args;  // the folder "bin" only
  }
  isomesh::test::expect_bad_input(run("sweep sphere -r 8 --chart " + path("x.png"), env + "x"), "ISOMESH_GNUPLOT_TIMEOUT='1x'");
}

TEST_F(OptionChecks, ASceneNestedTooDeepIsAnErrorNotACrash) {
  { std::ofstream(path("deep.json")) << std::string(100000, '[') << std::string(100000, ']'); }
  for (const std::string cmd : {"info ", "extract "}) {
    const CliResult r = run(cmd + path("deep.json") + (cmd == "extract " ? " -o " + path("x.ply") : ""));
    isomesh::test::expect_bad_input(r, "deep.json: line 1, column 513: arrays and objects nested deeper than 512 levels");
  }
  EXPECT_EQ(file_count(), 1u);
}

}  // namespace
