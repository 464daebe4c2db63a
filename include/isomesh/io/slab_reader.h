#pragma once
// A volume file read z-layer by z-layer, from the first on (extract
// --memory-limit): only the layers asked for are held. Raw files (a layout
// given), NRRD files (raw data read in place from their offset; gzip data
// inflated once, front to back), attached or detached, NIfTI-1 files (.nii
// in place, .nii.gz inflated) of 8- to 32-bit and float samples, and
// MetaImage files (raw in place, zlib inflated; attached or detached). Each piece holds
// exactly the samples read_volume_samples gives those layers (the stored
// type kept, the same value map), and the geometry is its geometry, in the
// same world frame; so a mesh made from the pieces is the mesh of the whole.
#include "isomesh/io/volume_reader.h"

#include <cstdint>
#include <filesystem>
#include <memory>

namespace isomesh {

class SlabReader {
 public:
  // nullptr for formats and layouts read only whole (the caller says so and
  // reads them with read_volume_samples); InputError for a damaged file.
  static std::unique_ptr<SlabReader> open(const std::filesystem::path& path, const ReadOptions& options,
                                          VolumeInfo* info = nullptr);
  virtual ~SlabReader() = default;

  const GridGeometry& geometry() const { return geometry_; }
  virtual std::size_t sample_bytes() const = 0;  // of a sample as the file stores it
  // The next `layers` z-layers (at most those left). InputError if the file
  // ends early or its compressed data is damaged.
  virtual SampleVolume next_layers(Index layers) = 0;
  Index layers_read() const { return next_; }
  // Moves past the next `layers` z-layers without keeping them: a seek for
  // raw data, inflating for gzip (a rank's brick starts there, mpi).
  virtual void skip_layers(Index layers) = 0;
  // Bytes of the file read so far (compressed bytes for gzip data).
  virtual std::uint64_t bytes_read() const = 0;

 protected:
  GridGeometry geometry_;
  Index next_ = 0;
};

}  // namespace isomesh
