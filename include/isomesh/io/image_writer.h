#pragma once
// Image files: PNG (8 bits per channel, sRGB-encoded RGBA, through VTK's PNG
// writer) and PFM (32-bit float, linear: "Pf" for one channel, "PF" for RGB).
// Written through an OutputFile (output_file.h): checked, synced, renamed into place.
#include "isomesh/render/image.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace isomesh {

// Linear [0, 1] to the sRGB transfer curve (IEC 61966-2-1), then to 0..255.
std::uint8_t srgb_byte(float linear);

// RGB is straight (not premultiplied by alpha); values are clamped to [0, 1].
void write_png(const std::filesystem::path& path, const ColorImage& image);
// A float image as grey: values mapped linearly from [lo, hi] to black..white
// (values outside clamp; NaN as black), for depth and error maps.
void write_png(const std::filesystem::path& path, const FloatImage& image, float lo, float hi);

// PFM stores rows bottom-up, little-endian (a negative scale).
void write_pfm(const std::filesystem::path& path, const FloatImage& image);
void write_pfm(const std::filesystem::path& path, const ColorImage& image);  // RGB, alpha dropped

// PNG pixels read back (tests, compare): 8-bit RGBA, row 0 at the top.
struct Rgba8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // 4 bytes per pixel
};
Rgba8Image read_png(const std::filesystem::path& path);

}  // namespace isomesh
