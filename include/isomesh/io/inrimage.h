#pragma once
// INRIMAGE volumes (.inr, .inr.gz: INRIA's format, which CGAL's Mesh_3 demos
// use), read by CGAL's ImageIO.
//
// CGAL's ImageIO is C code that trusts its input, so the text header is
// checked here first and CGAL reads only files that passed:
//   - the magic line "#INRIMAGE-4#{", then KEY=VALUE lines, then comment
//     lines (#...) and blank padding, then "##}" ending a whole number of
//     256-byte blocks; lines of at most 255 characters, text only;
//   - XDIM, YDIM, ZDIM (positive; at most 2^36 samples), VDIM (1 if absent;
//     only 1: one value per voxel), TYPE (float, signed fixed, unsigned fixed)
//     with PIXSIZE (float: 32 or 64 bits; fixed: 8, 16, 32 or 64 bits), SCALE
//     (only 2**0: no fixed-point scaling), CPU (decm, alpha, pc: little
//     endian; sun, sgi: big), VX VY VZ (voxel size; 1 if absent), TX TY TZ
//     (origin; 0 if absent), XO YO ZO and RX RY RZ (read, not applied: noted);
//   - the data (XDIM*YDIM*ZDIM*PIXSIZE/8 bytes right after the header) is
//     present in full: raw files by their size, gzip files by decoding them
//     once (corrupt or short gzip data fails here, before CGAL).
// Samples are converted once to float32. Every failure throws InputError with
// one line "<path>: <problem>".
#include "isomesh/io/volume_reader.h"
#include "isomesh/volume/dense_volume.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace isomesh {

DenseVolume read_inrimage(const std::filesystem::path& path, VolumeInfo* info = nullptr);

namespace detail {

// What the checked text header says.
struct InrHeader {
  enum class Kind { unsigned_fixed, signed_fixed, floating };
  Index3 dims{0, 0, 0};
  Kind kind = Kind::unsigned_fixed;
  int word_bytes = 0;  // PIXSIZE / 8
  ByteOrder byte_order = ByteOrder::little;
  Vec3 spacing{1.0};   // VX VY VZ
  Vec3 origin{0.0};    // TX TY TZ
  std::uint64_t header_bytes = 0;  // where the data starts
  std::vector<std::string> notes;  // fields read but not applied, one line each

  std::uint64_t sample_count() const;
  std::uint64_t data_bytes() const { return sample_count() * std::uint64_t(word_bytes); }
  std::string sample_type() const;  // uint8 int16 float32 ...
};

// Checks the header at the start of `head` (the first bytes of the file, or
// of its decoded gzip data; at most kInrMaxHeaderBytes are looked at) and
// returns what it says. Throws InputError "<source>: <problem>".
InrHeader parse_inr_header(std::string_view head, const std::filesystem::path& source);

inline constexpr std::size_t kInrMaxHeaderBytes = 1 << 20;

}  // namespace detail
}  // namespace isomesh
