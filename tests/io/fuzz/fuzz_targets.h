#pragma once
// The fuzz targets: one function per parser the project writes itself. Each
// takes any bytes and returns true if they parsed, false on InputError (the
// only exception allowed); anything else (another exception, a crash, a
// sanitizer report, a hang) is a bug.
// libFuzzer drives them (fuzz_main.cpp, built by ISOMESH_BUILD_FUZZERS with
// clang; scripts/fuzz.sh runs them) and a gtest replays the inputs kept in
// tests/io/fuzz_regressions/<target>/ and tests/io/fuzz_seeds/<target>/
// (fuzz_regression_test.cpp), so that what once crashed stays fixed.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace isomesh::fuzz {

using Entry = bool (*)(const std::uint8_t* data, std::size_t size);

struct Target {
  std::string name;  // fuzz_<name> is the executable; the folders are named <name>
  Entry run;
};

// NRRD with attached data, from memory.
bool nrrd(const std::uint8_t* data, std::size_t size);
// A detached NRRD header (.nhdr): the bytes up to the first NUL are the
// header, the rest is written to "fuzz.raw" beside it for "data file:".
bool nhdr(const std::uint8_t* data, std::size_t size);
// A JSON scene; when it parses, the field is evaluated at a few points.
bool scene_json(const std::uint8_t* data, std::size_t size);
// The INRIMAGE header check alone, from memory.
bool inr_header(const std::uint8_t* data, std::size_t size);
// The whole INRIMAGE reader on a file holding the bytes (raw or gzip):
// the check, the gzip scan and CGAL's ImageIO behind them.
bool inrimage(const std::uint8_t* data, std::size_t size);
// One DICOM Part 10 file from memory: the parser, then the pixel decoder
// when the file has pixel data.
bool dicom(const std::uint8_t* data, std::size_t size);
// The readers below go through read_volume on a file holding the bytes:
// this project's header check, then the decoding (VTK's, for the VTK-backed
// formats) of whatever the check let through.
// MetaImage with LOCAL data (.mha).
bool metaimage(const std::uint8_t* data, std::size_t size);
// NIfTI-1 (.nii; .nii.gz when the bytes start with gzip's magic).
bool nifti(const std::uint8_t* data, std::size_t size);
// VTK XML image data (.vti).
bool vti(const std::uint8_t* data, std::size_t size);
// Legacy VTK STRUCTURED_POINTS (.vtk).
bool vtk_legacy(const std::uint8_t* data, std::size_t size);
// A raw file and its layout: byte 0 the sample type (mod 8), byte 1 the byte
// order (bit 0: big), bytes 2..7 the dims (three little-endian uint16, 0
// allowed), byte 8 the header bytes to skip; the rest is the file.
bool raw(const std::uint8_t* data, std::size_t size);
// Label name tables and 3D Slicer segmentation headers (io/label_names.h).
bool label_names(const std::uint8_t* data, std::size_t size);

// Every target, in a stable order.
const std::vector<Target>& targets();

}  // namespace isomesh::fuzz
