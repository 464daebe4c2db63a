// Replays the inputs kept for the fuzz targets through the same functions
// libFuzzer drives (fuzz/fuzz_targets.h), in the normal build and under the
// sanitizers (scripts/sanitize.sh): the seeds must parse, and every input a
// fuzz run once found crashing (tests/io/fuzz_regressions/<target>/) must
// now return or throw InputError; the inputs named reject-* there are
// damaged files that were once read as if valid, and must throw InputError.
#include "fuzz/fuzz_targets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace isomesh {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string().front() != '.') files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// true: parsed; false: InputError; fails the test on anything else.
bool replay(const fuzz::Target& target, const fs::path& file) {
  const std::string bytes = bytes_of(file);
  try {
    return target.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  } catch (const std::exception& e) {
    ADD_FAILURE() << target.name << ": " << file << ": " << e.what();
  } catch (...) {
    ADD_FAILURE() << target.name << ": " << file << ": an exception not derived from std::exception";
  }
  return false;
}

const fs::path kInputs = ISOMESH_FUZZ_INPUTS_DIR;

TEST(FuzzInputs, EverySeedParses) {
  for (const fuzz::Target& target : fuzz::targets()) {
    const std::vector<fs::path> seeds = files_in(kInputs / "fuzz_seeds" / target.name);
    EXPECT_GE(seeds.size(), 3u) << target.name << " has too few seeds";
    for (const fs::path& seed : seeds) EXPECT_TRUE(replay(target, seed)) << target.name << ": " << seed;
  }
}

bool is_reject(const fs::path& input) { return input.filename().string().rfind("reject-", 0) == 0; }

TEST(FuzzInputs, EveryKeptCrashNowReturnsOrThrowsInputError) {
  std::size_t kept = 0;
  for (const fuzz::Target& target : fuzz::targets()) {
    for (const fs::path& input : files_in(kInputs / "fuzz_regressions" / target.name)) {
      const bool parsed = replay(target, input);
      if (is_reject(input)) {
        EXPECT_FALSE(parsed) << target.name << ": " << input << " was read as if valid";
      }
      ++kept;
    }
  }
  std::printf("replayed %zu kept fuzz inputs\n", kept);
}

}  // namespace
}  // namespace isomesh
