#pragma once
// NRRD volumes (teem's "nearly raw raster data", https://teem.sourceforge.net/nrrd/format.html):
// reading .nrrd files and detached .nhdr headers, writing float32 .nrrd files.
//
// Read: magics NRRD0001 to NRRD0005; every type but "block" (every spelling
// teem accepts), converted once to float32; dimension 3, or 2 (one slice,
// nz = 1), or 4 with a size-1 axis first or last; encodings raw and gzip
// (gz; zlib streams too); endian little or big (assumed little when absent);
// detached data ("data file", single file, relative to the header's folder),
// line skip, byte skip (-1 for raw: the data is the end of the file);
// spacings, space directions, space origin (axis mins when it is absent);
// comments, key:=value pairs and unknown fields are ignored.
//
// Every failure throws InputError with one line "<path>: <problem>", <path>
// the file given (the header, for detached data). Sizes are checked before
// anything is allocated: the product may not overflow or exceed 2^36
// samples, raw data must be present in full, and gzip data must be able to
// hold it at deflate's maximum ratio.
#include "isomesh/core/progress.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/sample_volume.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace isomesh {

enum class NrrdEncoding { raw, gzip };

// What a header said, beyond the volume itself (for `isomesh info` and tests).
struct NrrdInfo {
  int version = 0;                 // X of the NRRD000X magic
  std::string type;                // canonical teem name: int8 uint8 int16 uint16 int32 uint32 int64 uint64 float double
  std::string encoding;            // "raw" or "gzip"
  std::string endian;              // "little" or "big"; "" for one-byte types
  int dimension = 0;               // as in the file (2, 3 or 4)
  std::vector<std::uint64_t> sizes;  // as in the file
  std::string space;               // the "space" field as given, or ""
  // Sample step along the volume's i, j, k axes in world space: the space
  // directions, or spacing times the unit axis when only spacings are given.
  std::array<Vec3, 3> directions{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  // The volume's spacing is the length of each direction, its origin the
  // space origin, and its axes the directions' unit vectors (rotated,
  // permuted or mirrored axes, e.g. LPS scans, carry through). Only
  // directions that are not orthogonal (sheared, beyond 1e-6) cannot be
  // axes: then the axes stay the identity, world positions in the volume
  // differ from the file's, and this is set.
  bool orientation_dropped = false;
  std::filesystem::path data_file;  // the detached data file, or empty
  std::uint64_t data_bytes = 0;     // decoded bytes read (samples times type size)
};

// Reads a .nrrd or .nhdr file.
DenseVolume read_nrrd(const std::filesystem::path& path, NrrdInfo* info = nullptr);

// Reads NRRD from a stream (for tests in memory). `source` names the input in
// messages, and its folder is where detached data files are looked for.
DenseVolume read_nrrd(std::istream& in, const std::filesystem::path& source, NrrdInfo* info = nullptr);

// The same, with 8- and 16-bit integers kept at their type (read_nrrd is
// these samples' float copy).
// `progress` hears the fraction of the data read.
SampleVolume read_nrrd_samples(const std::filesystem::path& path, NrrdInfo* info = nullptr, const ProgressCallback& progress = {});
SampleVolume read_nrrd_samples(std::istream& in, const std::filesystem::path& source, NrrdInfo* info = nullptr,
                               const ProgressCallback& progress = {});

// Writes a float32 NRRD (NRRD0004, little endian, space directions (axes
// times spacing) and space origin from the volume's geometry, exact to the
// last bit for axis-aligned, permuted or mirrored axes). The file is
// written through an OutputFile (output_file.h); failures throw OutputError
// or WriteError "<path>: <problem>" and leave no file. Throws
// std::invalid_argument for an empty volume.
void write_nrrd(const std::filesystem::path& path, const DenseVolume& volume,
                NrrdEncoding encoding = NrrdEncoding::raw);
void write_nrrd(std::ostream& out, const DenseVolume& volume, NrrdEncoding encoding = NrrdEncoding::raw);

}  // namespace isomesh
