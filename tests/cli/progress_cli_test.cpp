// Progress lines: on a terminal (a pseudo-terminal made by script(1)) every
// phase of `extract` reports in one style, percentages rising, then "done
// in"; `sweep` and `render` use the same style; --quiet and a stderr that is
// not a terminal get none. ISOMESH_PROGRESS_SECONDS=0 makes every report due,
// so that no assertion depends on how fast the machine is.
#include "cli_runner.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Result = isomesh::test::CliResult;

class Progress : public isomesh::test::CliTest {
 protected:
  // A 96^3 uint8 ball as gzip NIfTI-1 (inflated in pieces: reading reports).
  std::string write_ball() const {
    std::string bytes(352, '\0');
    auto put = [&](std::size_t at, auto v) { std::memcpy(bytes.data() + at, &v, sizeof v); };
    put(0, std::int32_t(348));
    const std::int16_t dim[8] = {3, 96, 96, 96, 1, 1, 1, 1};
    for (int n = 0; n < 8; ++n) put(std::size_t(40 + 2 * n), dim[n]);
    put(70, std::int16_t(2));
    put(72, std::int16_t(8));
    for (int n = 0; n < 8; ++n) put(std::size_t(76 + 4 * n), 1.0f);
    put(108, 352.0f);
    std::memcpy(bytes.data() + 344, "n+1\0", 4);
    for (int k = 0; k < 96; ++k)
      for (int j = 0; j < 96; ++j)
        for (int i = 0; i < 96; ++i) {
          const double r = std::sqrt((i - 47.5) * (i - 47.5) + (j - 47.5) * (j - 47.5) + (k - 47.5) * (k - 47.5));
          bytes += char(std::uint8_t(std::clamp(255.0 - 6.0 * r, 0.0, 255.0)));
        }
    const std::string file = path("ball.nii.gz");
    gzFile gz = gzopen(file.c_str(), "wb");
    gzwrite(gz, bytes.data(), unsigned(bytes.size()));
    gzclose(gz);
    return file;
  }

  // The lines `isomesh ARGS` prints on a terminal (stdout and stderr share it).
  std::vector<std::string> on_terminal(const std::string& args) const {
    const std::string log = path("terminal.txt");
    const std::string cmd = "script -qec \"env ISOMESH_PROGRESS_SECONDS=0 " + std::string(ISOMESH_EXE) + " " + args + "\" /dev/null > " + log;
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(log);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
    }
    return lines;
  }
};

// "isomesh extract: meshing 42%, 118 M samples/s, 2.1 s"
const std::regex phase_line(R"(isomesh (\w+): ([a-z]+(?: [0-9x]+)?) (\d+)%(, [0-9.e+]+ (?:[kMG] ?)?[a-zA-Z ]+/s)?, [0-9.e+-]+ s)");

TEST_F(Progress, ExtractReportsEveryPhaseInOrderOnATerminal) {
  const std::string ball = write_ball();
  const std::vector<std::string> lines = on_terminal("extract " + ball + " --iso 100 -o " + path("out.ply"));
  std::vector<std::string> phases;  // in order of first appearance
  std::map<std::string, int> last_percent;
  bool done = false;
  for (const std::string& line : lines) {
    if (line.rfind("isomesh extract: ", 0) != 0) continue;
    EXPECT_FALSE(done) << "a line after done: " << line;
    if (line.rfind("isomesh extract: done in ", 0) == 0) {
      done = true;
      continue;
    }
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, phase_line)) << line;
    EXPECT_EQ(m[1], "extract");
    const std::string phase = m[2];
    const int percent = std::stoi(m[3]);
    EXPECT_LT(percent, 100) << line;
    if (phases.empty() || phases.back() != phase) {
      EXPECT_EQ(std::count(phases.begin(), phases.end(), phase), 0) << phase << " again after another phase";
      phases.push_back(phase);
    } else {
      EXPECT_GE(percent, last_percent[phase]) << line;
    }
    last_percent[phase] = percent;
  }
  EXPECT_TRUE(done);
  EXPECT_EQ(phases, (std::vector<std::string>{"reading", "meshing", "measuring", "writing"}));
  // The summary still follows on stdout.
  EXPECT_NE(std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("triangles ", 0) == 0; }), lines.end());
}

TEST_F(Progress, QuietAndPipesGetNoProgress) {
  const std::string ball = write_ball();
  for (const std::string& line : on_terminal("extract " + ball + " --iso 100 -q -o " + path("out.ply")))
    EXPECT_EQ(line.rfind("isomesh", 0), std::string::npos) << line;
  const Result r = run("extract " + ball + " --iso 100 -o " + path("out.ply"), "ISOMESH_PROGRESS_SECONDS=0");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
}

TEST_F(Progress, SweepAndRenderShareTheStyle) {
  int sweep_lines = 0, render_lines = 0;
  for (const std::string& line : on_terminal("sweep torus -r 32 --from -0.1 --to 0.1 --count 4")) {
    if (line.rfind("isomesh sweep: ", 0) != 0) continue;
    if (line.rfind("isomesh sweep: done in ", 0) == 0) continue;
    EXPECT_TRUE(std::regex_match(line, std::regex(R"(isomesh sweep: \d of 8 meshes \(iso [-0-9.e]+, mc(33)?\), [0-9.e+-]+ s)"))) << line;
    ++sweep_lines;
  }
  EXPECT_EQ(sweep_lines, 7);  // every mesh but the last (two methods, four thresholds)
  for (const std::string& line : on_terminal("render cloud --size 48x32 -o " + path("c.png"))) {
    if (line.rfind("isomesh render: ", 0) != 0 || line.rfind("isomesh render: done in ", 0) == 0) continue;
    std::smatch m;
    EXPECT_TRUE(std::regex_match(line, m, phase_line)) << line;
    EXPECT_EQ(m[2], "rendering 48x32");
    ++render_lines;
  }
  EXPECT_GE(render_lines, 1);
}

}  // namespace
