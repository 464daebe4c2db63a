#pragma once
// A file's bytes, read and written whole (the fault tests compare targets
// before and after).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace isomesh::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void put_file(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f << bytes;
}

}  // namespace isomesh::test
