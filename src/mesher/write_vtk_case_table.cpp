// Build tool: writes the C++ source of vtk_case_triangles (vtk_case_triangles.h)
// with VTK's case table in mc_table.h's numbering, so that the mesher uses
// VTK's triangles without loading VTK.
//
//   write_vtk_case_table OUT.cpp
#include "vtk_case_triangles.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_vtk_case_table OUT.cpp\n";
    return 2;
  }
  const std::string part = std::string(argv[1]) + ".part";
  // Every failure removes the partial file: the build step fails, and no
  // truncated table is left to compile.
  const auto failed = [&part](const std::string& why) {
    std::cerr << "write_vtk_case_table: " << why << '\n';
    std::remove(part.c_str());
    return 1;
  };
  {
    std::ofstream out(part);
    if (!out) return failed("cannot create " + part);
    out << "// Written by write_vtk_case_table (src/mesher) from VTK's vtkMarchingCubesTriangleCases.\n"
           "#include \"vtk_case_triangles.h\"\n\n"
           "namespace isomesh::mc {\n"
           "namespace {\n\n"
           "// Per case: up to five triangles, three edges each, -1 after the last.\n"
           "constexpr signed char kTriangles[256][16] = {\n";
    for (int c = 0; c < 256; ++c) {
      const auto triangles = isomesh::mc::vtk_case_triangles_from_vtk(c);
      if (triangles.size() > 5) return failed("case " + std::to_string(c) + " has " + std::to_string(triangles.size()) + " triangles");
      out << "    {";
      int n = 0;
      for (const auto& t : triangles) {
        for (int e : t) out << (n++ ? ", " : "") << e;
      }
      for (; n < 16; ++n) out << (n ? ", " : "") << -1;
      out << "},\n";
    }
    out << "};\n\n"
           "}  // namespace\n\n"
           "std::vector<std::array<int, 3>> vtk_case_triangles(int case_index) {\n"
           "  const signed char* e = kTriangles[case_index & 255];\n"
           "  std::vector<std::array<int, 3>> out;\n"
           "  for (int n = 0; n + 2 < 16 && e[n] >= 0; n += 3) out.push_back({e[n], e[n + 1], e[n + 2]});\n"
           "  return out;\n"
           "}\n\n"
           "}  // namespace isomesh::mc\n";
    // The stream's error state is sticky: checked after the close (which
    // flushes), it covers every write before it.
    out.close();
    if (!out) return failed("cannot write " + part);
  }
  if (std::rename(part.c_str(), argv[1]) != 0) return failed("cannot rename " + part + " to " + argv[1]);
  return 0;
}
