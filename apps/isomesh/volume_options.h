#pragma once
// How to read a volume file, shared by the commands that take one as INPUT:
// the layout of a headerless raw file (--raw-dims, --raw-type, --raw-endian,
// --spacing, --raw-header; given --raw-dims, INPUT is read as raw whatever
// its extension), the grid of an OpenVDB file (--grid), and modelling less
// than the whole volume (--roi, --downsample). Bad values are option errors
// (exit code 2, one line).
#include "isomesh/io/input_source.h"
#include "isomesh/io/volume_reader.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace isomesh::cli {

struct VolumeArgs {
  std::string raw_dims;      // "X,Y,Z", empty: not raw
  std::string raw_type;      // uint8 ... float64
  std::string raw_endian = "little";
  std::string spacing;       // "X,Y,Z", empty: 1,1,1
  std::uint64_t raw_header = 0;
  std::string grid;
  std::string roi;           // "X0,Y0,Z0,X1,Y1,Z1" sample indices, both ends kept; empty: all
  int downsample = 1;        // average K x K x K blocks
  std::string frame = "auto";  // world frame of scans: auto (RAS), ras, lps, index

  ReadOptions read_options() const;
  // Crops to --roi, then averages by --downsample (both after reading or
  // voxelizing), and says so in the input's description.
  void reduce(LoadedInput& input) const;
};

void add_volume_options(CLI::App& cmd, VolumeArgs& args);

// The input formats and the raw options, as `isomesh formats` prints them.
extern const char* const volume_formats_text;
// One line for a command's footer, pointing to `isomesh formats` and `isomesh scenes`.
extern const char* const volume_help;

}  // namespace isomesh::cli
