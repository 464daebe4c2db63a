// The isomesh command under faults, as a user meets them: a file size limit
// (RLIMIT_FSIZE, writes fail with EFBIG) for every output kind of every
// command, signals at random moments of a long extract, two processes
// writing one output, an input truncated while it is read, outputs that name
// the inputs. Each checks the exit code, the one line, that nothing is left
// under a temporary name, and that an existing target is unchanged.
#include "file_bytes.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using isomesh::test::put_file;
using isomesh::test::slurp;

namespace {

std::vector<std::string> split(const std::string& args) {
  std::vector<std::string> out;
  std::istringstream s(args);
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

struct Result {
  int exit_code = -1;  // -1 if killed by a signal
  int signal = 0;
  std::string out, err;
};

class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* t = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("isomesh_faults_" + std::to_string(::getpid()) + "_" + t->name());
    fs::remove_all(root_);
    fs::create_directories(work());
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path work() const { return root_ / "work"; }
  fs::path at(const std::string& name) const { return work() / name; }

  // A running isomesh: its stdout and stderr drained through pipes (a file
  // size limit applies to every regular file the process writes, its logs too).
  struct Child {
    pid_t pid = -1;
    std::thread out_reader, err_reader;
    std::string out, err;
  };

  // Starts `isomesh ARGS` in the work folder; fsize >= 0 limits the size of
  // any file it writes (SIGXFSZ then as the program sets it: ignored).
  std::unique_ptr<Child> start(const std::string& args, long fsize = -1) const {
    std::vector<std::string> words = split(args);
    int out[2], err[2];
    if (::pipe(out) != 0 || ::pipe(err) != 0) throw std::runtime_error("pipe");
    auto child = std::make_unique<Child>();
    child->pid = ::fork();
    if (child->pid == 0) {
      if (::chdir(work().c_str()) != 0) ::_exit(126);
      ::dup2(out[1], 1);
      ::dup2(err[1], 2);
      for (int fd : {out[0], out[1], err[0], err[1]}) ::close(fd);
      if (fsize >= 0) {
        const rlimit lim{rlim_t(fsize), rlim_t(fsize)};
        ::setrlimit(RLIMIT_FSIZE, &lim);
      }
      std::vector<char*> argv;
      std::string exe = ISOMESH_EXE;
      argv.push_back(exe.data());
      for (std::string& w : words) argv.push_back(w.data());
      argv.push_back(nullptr);
      ::execv(exe.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    ::close(err[1]);
    auto drain = [](int fd, std::string* into) {
      char buf[1 << 16];
      for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) break;
        into->append(buf, std::size_t(n));
      }
      ::close(fd);
    };
    child->out_reader = std::thread(drain, out[0], &child->out);
    child->err_reader = std::thread(drain, err[0], &child->err);
    return child;
  }
  static Result finish(std::unique_ptr<Child> child) {
    int status = 0;
    while (::waitpid(child->pid, &status, 0) < 0 && errno == EINTR) {
    }
    child->out_reader.join();
    child->err_reader.join();
    Result r;
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    r.out = std::move(child->out);
    r.err = std::move(child->err);
    return r;
  }
  Result run(const std::string& args, long fsize = -1) const { return finish(start(args, fsize)); }

  // The files in the work folder, sorted.
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(work())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  void expect_no_temporaries() const {
    for (const std::string& n : files()) EXPECT_EQ(n.find(".isomesh-"), std::string::npos) << "left behind: " << n;
  }

  fs::path root_;
};

int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

bool have_gnuplot() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

}  // namespace

// Every output kind of every command, with a file size limit smaller than
// the output: exit code 1, one line naming the output and "File too large",
// the old target untouched, no temporary file.
TEST_F(Faults, EveryOutputOfEveryCommandUnderAFileSizeLimit) {
  struct Case {
    std::string target, args;
    bool needs_gnuplot = false;
  };
  const std::string small = " -r 24 -q";
  std::vector<Case> cases;
  for (const char* ext : {"ply", "stl", "obj", "off", "vtp"}) {
    cases.push_back({std::string("out.") + ext, "extract sphere -o out." + std::string(ext) + small});
    cases.push_back({std::string("out.") + ext, "extract sphere --ascii -o out." + std::string(ext) + small});
  }
  cases.push_back({"out.json", "extract sphere -o /dev/null --format ply --stats out.json" + small});
  cases.push_back({"out.vdb", "extract sphere -o /dev/null --format ply --save-volume out.vdb" + small});
  cases.push_back({"out.vdb", "extract sphere -o /dev/null --format ply --sparse --save-volume out.vdb" + small});
  cases.push_back({"out.png", "render sphere --size 40x30 -r 24 -q -o out.png"});
  cases.push_back({"out.pfm", "render sphere --size 40x30 -r 24 -q -o /dev/null --pfm out.pfm"});
  cases.push_back({"out.pfm", "render sphere --mode iso --size 40x30 -r 24 -q -o /dev/null --depth out.pfm"});
  cases.push_back({"out.pfm", "render sphere --mode iso --size 40x30 -r 24 -q -o /dev/null --normals out.pfm"});
  cases.push_back({"out.png", "compare sphere --size 40x30 -r 24 -q -o out.png"});
  cases.push_back({"out.json", "compare sphere --size 40x30 -r 24 -q -o /dev/null --stats out.json"});
  cases.push_back({"out.csv", "sweep sphere --from -0.1 --to 0.1 --count 2 -r 16 --csv out.csv"});
  cases.push_back({"out.png", "sweep sphere --from -0.1 --to 0.1 --count 2 -r 16 --chart out.png", true});
  cases.push_back({"out.json", "info sphere -r 16 --stats out.json"});
  const std::string bench = "bench --scene sphere --resolutions 8 --method mc --repeats 1 --error-triangles 100";
  cases.push_back({"out.csv", bench + " --csv out.csv"});
  cases.push_back({"out.png", bench + " --chart out.png", true});
  const bool gnuplot = have_gnuplot();
  for (const Case& c : cases) {
    if (c.needs_gnuplot && !gnuplot) continue;
    SCOPED_TRACE(c.args);
    put_file(at(c.target), "old");
    const Result r = run(c.args, 3);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.target + ": cannot write (File too large)"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(at(c.target)), "old");
    EXPECT_EQ(files(), std::vector<std::string>{c.target});
    // Without the limit the same command succeeds and replaces the target.
    const Result ok = run(c.args);
    EXPECT_EQ(ok.exit_code, 0) << ok.err;
    EXPECT_NE(slurp(at(c.target)), "old");
    fs::remove(at(c.target));
  }
}

// A long extract stopped by SIGTERM or SIGINT at random moments: either it
// finished (exit 0, the whole file) or it says so in one line, exits
// 128 + N and leaves the old target and no temporary file.
TEST_F(Faults, SignalsAtRandomMomentsLeaveNoTemporaryFile) {
  const std::string args = "extract sphere -r 160 --ascii -o out.obj -q";
  ASSERT_EQ(run(args).exit_code, 0);
  const std::string complete = slurp(at("out.obj"));
  ASSERT_GT(complete.size(), 1000000u);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(args).exit_code, 0);
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::mt19937 rng(12345);
  int interrupted = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int sig = trial % 2 ? SIGINT : SIGTERM;
    put_file(at("out.obj"), "old");
    auto child = start(args);
    // From 30 ms on: before that the process may not have reached main, where
    // the handlers are installed (then the default action ends it, before it
    // wrote anything: checked below too).
    std::this_thread::sleep_for(std::chrono::duration<double>(std::uniform_real_distribution<double>(0.03, 1.1 * whole)(rng)));
    ::kill(child->pid, sig);
    const Result r = finish(std::move(child));
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + r.err);
    expect_no_temporaries();
    if (r.exit_code == 0) {
      EXPECT_TRUE(slurp(at("out.obj")) == complete);
      continue;
    }
    if (r.signal == sig) {
      EXPECT_EQ(slurp(at("out.obj")), "old");
      continue;
    }
    ++interrupted;
    EXPECT_EQ(r.exit_code, 128 + sig);
    EXPECT_EQ(lines(r.err), 1);
    EXPECT_NE(r.err.find("interrupted"), std::string::npos);
    // Stopped after the output was renamed into place (while syncing the
    // folder or printing): the whole file stays, and the line says so.
    const std::string now = slurp(at("out.obj"));
    if (now == "old") EXPECT_NE(r.err.find("nothing written"), std::string::npos);
    else EXPECT_TRUE(now == complete && r.err.find("kept") != std::string::npos) << now.size() << " bytes";
  }
  EXPECT_GT(interrupted, 0);
}

// Two runs writing the same output at once: the result is one of the two
// whole files, never a mix.
TEST_F(Faults, TwoWritersOfOneOutputLeaveOneWholeFile) {
  ASSERT_EQ(run("extract sphere -r 96 -o a.ply -q").exit_code, 0);
  ASSERT_EQ(run("extract torus -r 96 -o b.ply -q").exit_code, 0);
  const std::string a = slurp(at("a.ply")), b = slurp(at("b.ply"));
  ASSERT_NE(a, b);
  for (int trial = 0; trial < 4; ++trial) {
    auto p1 = start("extract sphere -r 96 -o same.ply -q");
    auto p2 = start("extract torus -r 96 -o same.ply -q");
    EXPECT_EQ(finish(std::move(p1)).exit_code, 0);
    EXPECT_EQ(finish(std::move(p2)).exit_code, 0);
    const std::string got = slurp(at("same.ply"));
    EXPECT_TRUE(got == a || got == b) << "a mix of " << got.size() << " bytes";
    expect_no_temporaries();
  }
}

// A raw volume truncated while it is read: a one-line error (exit 2) or, if
// the read was done first, the mesh; never a crash or a temporary file.
TEST_F(Faults, AnInputTruncatedWhileReadIsAnErrorOrAWholeRead) {
  const int n = 320;
  {
    std::vector<float> samples(std::size_t(n) * n * n);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double x = i - n / 2.0, y = j - n / 2.0, z = k - n / 2.0;
          samples[(std::size_t(k) * n + std::size_t(j)) * n + std::size_t(i)] = float(100.0 - std::sqrt(x * x + y * y + z * z));
        }
    std::ofstream f(at("big.raw"), std::ios::binary);
    f.write(reinterpret_cast<const char*>(samples.data()), std::streamsize(samples.size() * sizeof(float)));
  }
  const std::string full = slurp(at("big.raw"));
  const std::string args = "extract big.raw --raw-dims 320,320,320 --raw-type float32 --iso 0 -o out.ply -q";
  std::mt19937 rng(7);
  int errors = 0;
  for (int trial = 0; trial < 6; ++trial) {
    put_file(at("big.raw"), full);
    fs::remove(at("out.ply"));
    auto child = start(args);
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 150)(rng)));
    fs::resize_file(at("big.raw"), std::uniform_int_distribution<std::uintmax_t>(0, full.size() - 1)(rng));
    const Result r = finish(std::move(child));
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + r.err);
    EXPECT_EQ(r.signal, 0);
    expect_no_temporaries();
    if (r.exit_code == 0) {
      EXPECT_TRUE(fs::exists(at("out.ply")));
      continue;
    }
    ++errors;
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(lines(r.err), 1);
    EXPECT_NE(r.err.find("big.raw"), std::string::npos);
    EXPECT_FALSE(fs::exists(at("out.ply")));
  }
  EXPECT_GT(errors, 0);
}

// An output that names an input file (by its name, a hard link or a
// symbolic link) is refused before any work: exit 2, the input unchanged.
TEST_F(Faults, OutputsThatNameTheInputAreRefused) {
  const std::string scene = R"({"field": {"type": "sphere", "radius": 0.5}, "bounds": [[-1,-1,-1],[1,1,1]], "iso": 0})";
  put_file(at("scene.json"), scene);
  fs::create_hard_link(at("scene.json"), at("hard.json"));
  fs::create_symlink("scene.json", at("link.json"));
  for (const std::string& name : {"scene.json", "hard.json", "link.json", "./scene.json"}) {
    for (const std::string& args : {"extract scene.json -r 16 -o m.ply --stats " + name, "info scene.json --stats " + name,
                                    "sweep scene.json --from 0 --to 0.1 --count 2 -r 16 --csv " + name}) {
      SCOPED_TRACE(args);
      const Result r = run(args);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_EQ(lines(r.err), 1) << r.err;
      EXPECT_NE(r.err.find("refusing to overwrite"), std::string::npos) << r.err;
      EXPECT_EQ(slurp(at("scene.json")), scene);
      EXPECT_FALSE(fs::exists(at("m.ply")));
    }
  }
  // A volume file and its detached data file alike.
  ASSERT_EQ(run("extract sphere -r 16 -o m.ply --save-volume v.vdb -q").exit_code, 0);
  const std::string vdb = slurp(at("v.vdb"));
  const Result r = run("extract v.vdb -o m2.ply --save-volume v.vdb -q");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(slurp(at("v.vdb")), vdb);
}

// Devices and pipes are written in place (never replaced by a file), "-" is
// standard output with the summary on stderr, and a name at the file
// system's limit works (the temporary name is short).
TEST_F(Faults, DevicesStandardOutputAndLongNames) {
  ASSERT_EQ(run("extract torus -r 24 -o t.ply -q").exit_code, 0);
  const std::string file = slurp(at("t.ply"));
  const Result r = run("extract torus -r 24 -o - --format ply");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, file);
  EXPECT_NE(r.err.find("triangles"), std::string::npos);  // the summary went to stderr
  // /dev/stdout (a link to the pipe here) is written in place, the summary again on stderr.
  const Result dev = run("extract torus -r 24 -o /dev/stdout --format ply");
  EXPECT_EQ(dev.exit_code, 0) << dev.err;
  EXPECT_TRUE(dev.out == file);
  EXPECT_NE(dev.err.find("triangles"), std::string::npos);
  EXPECT_EQ(run("extract torus -r 24 -o /dev/null --format stl --stats /dev/null -q").exit_code, 0);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  const Result full = run("extract torus -r 24 -o /dev/full --format ply -q");
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find("/dev/full: cannot write (No space left on device)"), std::string::npos) << full.err;
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  const Result no_format = run("extract torus -r 24 -o - -q");
  EXPECT_EQ(no_format.exit_code, 2);
  EXPECT_NE(no_format.err.find("--format"), std::string::npos) << no_format.err;
  const std::string long_name = std::string(251, 'n') + ".ply";
  fs::remove(at("t.ply"));
  EXPECT_EQ(run("extract torus -r 24 -q -o " + long_name).exit_code, 0);
  EXPECT_EQ(files(), std::vector<std::string>{long_name});
  EXPECT_EQ(slurp(at(long_name)), file);
}
