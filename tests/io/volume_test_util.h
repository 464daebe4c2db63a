#pragma once
// Shared by the volume reader tests: a temporary folder, bytes written by
// hand, gzip and zlib, and the checks every bad file must pass (InputError,
// one line starting with the path, nothing printed by VTK).
#include "isomesh/core/error.h"
#include "isomesh/io/volume_reader.h"
#include "scratch_folder.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace isomesh::test {

namespace fs = std::filesystem;

// What the process writes to stdout and stderr (file descriptors 1 and 2)
// while it lives: VTK and MetaIO print there, bypassing C++ streams' buffers.
class CapturedOutput {
 public:
  CapturedOutput() {
    std::fflush(stdout);
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_out_ = ::dup(1);
    saved_err_ = ::dup(2);
    ::dup2(::fileno(file_), 1);
    ::dup2(::fileno(file_), 2);
  }
  ~CapturedOutput() { text(); }
  std::string text() {
    if (file_) {
      std::fflush(stdout);
      std::fflush(stderr);
      ::dup2(saved_out_, 1);
      ::dup2(saved_err_, 2);
      ::close(saved_out_);
      ::close(saved_err_);
      std::rewind(file_);
      char buffer[4096];
      std::size_t n;
      while ((n = std::fread(buffer, 1, sizeof buffer, file_)) > 0) text_.append(buffer, n);
      std::fclose(file_);
      file_ = nullptr;
    }
    return text_;
  }

 private:
  std::FILE* file_ = nullptr;
  int saved_out_ = -1, saved_err_ = -1;
  std::string text_;
};

class VolumeFiles : public ::testing::Test {
 public:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("isomesh-volume-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path file(const std::string& name, const Bytes& content) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary).write(content.data(), std::streamsize(content.size()));
    return p;
  }
  fs::path path(const std::string& name) const { return dir_ / name; }

  // read_volume(p) must throw InputError: one line, starting with the path,
  // containing `problem`, and nothing printed on stdout or stderr.
  static void expect_error(const fs::path& p, const std::string& problem, const ReadOptions& options = {}) {
    SCOPED_TRACE(p.string() + " / " + problem);
    std::string message;
    bool threw = false;
    std::string printed;
    {
      CapturedOutput captured;
      try {
        (void)read_volume(p, options);
      } catch (const InputError& e) {
        threw = true;
        message = e.what();
      }
      printed = captured.text();
    }
    ASSERT_TRUE(threw) << "no InputError";
    EXPECT_EQ(message.rfind(p.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(printed, "") << "printed while reading: " << printed;
  }

  // Random damage to a valid file: reading either succeeds or throws
  // InputError naming the file, prints nothing, and never crashes or hangs.
  void expect_damage_is_input_error(const fs::path& valid, int iterations, unsigned seed) const {
    const Bytes original = read_bytes(valid);
    ASSERT_FALSE(original.empty());
    std::mt19937 rng(seed);
    const fs::path damaged = path("damaged" + valid.filename().string());
    int ok = 0, errors = 0;
    for (int it = 0; it < iterations; ++it) {
      Bytes b = original;
      const int edits = 1 + int(rng() % 3);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng() % b.size();
        switch (rng() % 4) {
          case 0: b[at] = char(rng()); break;
          case 1: b.resize(std::max<std::size_t>(at, 1)); break;
          case 2: b.insert(at, 1, "0123456789 -=\n<>\"_"[rng() % 18]); break;
          case 3: b.erase(at, 1 + rng() % 8); break;
        }
        if (b.empty()) b.push_back('x');
      }
      file(damaged.filename().string(), b);
      std::string printed, bad_message;
      {
        CapturedOutput captured;
        try {
          (void)read_volume(damaged);
          ++ok;
        } catch (const InputError& e) {
          ++errors;
          const std::string m = e.what();
          if (m.rfind(damaged.string() + ": ", 0) != 0 || m.find('\n') != std::string::npos) bad_message = m;
        }
        printed = captured.text();
      }
      if (!bad_message.empty()) {
        ADD_FAILURE() << "iteration " << it << ": " << bad_message;
        return;
      }
      if (!printed.empty()) {
        ADD_FAILURE() << "iteration " << it << " printed: " << printed;
        return;
      }
    }
    EXPECT_GT(errors, 0);
    (void)ok;
  }

  fs::path dir_;
};

}  // namespace isomesh::test
