#include "isomesh/io/image_writer.h"

#include "isomesh/core/error.h"
#include "isomesh/io/output_file.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace isomesh {
namespace {

std::uint8_t unit_byte(float v) {
  if (!(v > 0.0f)) return 0;
  if (v >= 1.0f) return 255;
  return std::uint8_t(std::lround(v * 255.0f));
}

// Writes 8-bit RGBA rows (row 0 at the top) as a PNG: VTK encodes into
// memory, the bytes go through the checked OutputFile.
void write_rgba8(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0) throw InputError(output_name(path) + ": cannot write an empty image");
  vtkNew<vtkImageData> img;
  img->SetDimensions(width, height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* dst = static_cast<std::uint8_t*>(img->GetScalarPointer());
  // VTK's row 0 is the bottom row of the file.
  const std::size_t row = std::size_t(width) * 4;
  for (int y = 0; y < height; ++y) std::memcpy(dst + std::size_t(height - 1 - y) * row, rgba.data() + std::size_t(y) * row, row);
  OutputFile out(path);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(img);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* png = writer->GetResult();
  if (writer->GetErrorCode() != 0 || !png || png->GetNumberOfValues() == 0)
    throw std::runtime_error(output_name(path) + ": VTK could not encode the PNG image");
  out.write(png->GetPointer(0), std::size_t(png->GetNumberOfValues()));
  out.commit();
}

void write_pfm_channels(const std::filesystem::path& path, int width, int height, int channels, const float* rows) {
  if (width <= 0 || height <= 0) throw InputError(output_name(path) + ": cannot write an empty image");
  OutputFile out(path);
  out.write(std::string(channels == 1 ? "Pf" : "PF") + "\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n");
  const std::size_t row = std::size_t(width) * std::size_t(channels);
  for (int y = height - 1; y >= 0; --y) out.write(rows + std::size_t(y) * row, row * sizeof(float));
  out.commit();
}

}  // namespace

std::uint8_t srgb_byte(float linear) {
  if (!(linear > 0.0f)) return 0;
  if (linear >= 1.0f) return 255;
  const float s = linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  return unit_byte(s);
}

void write_png(const std::filesystem::path& path, const ColorImage& image) {
  std::vector<std::uint8_t> rgba(image.size() * 4);
  for (std::size_t p = 0; p < image.size(); ++p) {
    const glm::vec4& c = image.data()[p];
    rgba[4 * p] = srgb_byte(c.r);
    rgba[4 * p + 1] = srgb_byte(c.g);
    rgba[4 * p + 2] = srgb_byte(c.b);
    rgba[4 * p + 3] = unit_byte(c.a);
  }
  write_rgba8(path, image.width(), image.height(), rgba);
}

void write_png(const std::filesystem::path& path, const FloatImage& image, float lo, float hi) {
  std::vector<std::uint8_t> rgba(image.size() * 4);
  const float span = hi > lo ? hi - lo : 1.0f;
  for (std::size_t p = 0; p < image.size(); ++p) {
    const std::uint8_t v = unit_byte((image.data()[p] - lo) / span);
    rgba[4 * p] = rgba[4 * p + 1] = rgba[4 * p + 2] = v;
    rgba[4 * p + 3] = 255;
  }
  write_rgba8(path, image.width(), image.height(), rgba);
}

void write_pfm(const std::filesystem::path& path, const FloatImage& image) {
  write_pfm_channels(path, image.width(), image.height(), 1, image.data());
}

void write_pfm(const std::filesystem::path& path, const ColorImage& image) {
  std::vector<float> rgb(image.size() * 3);
  for (std::size_t p = 0; p < image.size(); ++p)
    for (int c = 0; c < 3; ++c) rgb[3 * p + std::size_t(c)] = image.data()[p][c];
  write_pfm_channels(path, image.width(), image.height(), 3, rgb.data());
}

Rgba8Image read_png(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path.string() + ": no such file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.string().c_str())) throw InputError(path.string() + ": not a PNG image");
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  const int channels = img->GetNumberOfScalarComponents();
  if (img->GetScalarType() != VTK_UNSIGNED_CHAR || channels < 1 || channels > 4 || dims[0] <= 0 || dims[1] <= 0)
    throw InputError(path.string() + ": unsupported PNG layout (8-bit grey, grey+alpha, RGB or RGBA expected)");
  Rgba8Image out;
  out.width = dims[0];
  out.height = dims[1];
  out.rgba.resize(std::size_t(dims[0]) * std::size_t(dims[1]) * 4);
  const auto* src = static_cast<const std::uint8_t*>(img->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const std::uint8_t* s = src + (std::size_t(dims[1] - 1 - y) * std::size_t(dims[0]) + std::size_t(x)) * std::size_t(channels);
      std::uint8_t* d = out.rgba.data() + (std::size_t(y) * std::size_t(dims[0]) + std::size_t(x)) * 4;
      const bool grey = channels <= 2;
      d[0] = s[0];
      d[1] = grey ? s[0] : s[1];
      d[2] = grey ? s[0] : s[2];
      d[3] = channels == 2 ? s[1] : channels == 4 ? s[3] : 255;
    }
  return out;
}

}  // namespace isomesh
