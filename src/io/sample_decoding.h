#pragma once
// Samples from a file's bytes into a SampleVolume (internal to the io layer):
// 8- and 16-bit integers are kept at their type (byte-swapped as needed),
// every other type becomes float(slope * stored + intercept), computed in
// double (just float(stored) for slope 1, intercept 0; beyond float's range
// infinity). Reading a kept type through its value table gives those same
// floats, so the two ways agree sample for sample.
#include "isomesh/core/progress.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/volume/sample_volume.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>

namespace isomesh::detail {

// The type a SampleVolume holds samples of `type` at.
StoredType stored_type_of(RawSampleType type);

// An uninitialised volume for samples of `type`, or InputError "<source>:
// not enough memory for N samples".
SampleVolume allocate_samples(const GridGeometry& geometry, RawSampleType type, double slope, double intercept,
                              const std::filesystem::path& source);

// Turns a stream of sample bytes, in pieces of any length, into samples:
// whole samples go to `decode` in runs, a sample cut between two pieces is
// put together first. `progress`, if given, hears the fraction filled.
class SampleStream {
 public:
  // Decodes `count` whole samples at p, the first of them sample `first`.
  using DecodeRun = std::function<void(const unsigned char* p, std::size_t count, std::uint64_t first)>;

  SampleStream(std::size_t sample_bytes, std::uint64_t samples, DecodeRun decode, const ProgressCallback* progress = nullptr);
  // Samples of `type` into `out` (allocate_samples made it for this type and
  // scaling), from its first sample on.
  SampleStream(RawSampleType type, bool swap, double slope, double intercept, SampleVolume& out,
               const ProgressCallback* progress = nullptr);

  bool done() const { return filled_ == samples_; }
  std::uint64_t bytes_taken() const { return filled_ * size_ + carried_; }
  // Takes up to n bytes; returns how many it took (fewer only when done).
  std::size_t feed(const unsigned char* p, std::size_t n);

 private:
  void decode_run(const unsigned char* p, std::size_t count);

  std::size_t size_;  // bytes a sample, at most 8
  std::uint64_t samples_, filled_ = 0;
  DecodeRun decode_;
  unsigned char carry_[8] = {};
  std::size_t carried_ = 0;
  const ProgressCallback* progress_;
};

// `samples` samples of `type` from byte `offset` of `path` (bytes reversed
// when `swap`) into `out`, read in large pieces straight into the volume
// where no conversion is needed. The raw and uncompressed NIfTI readers share
// it; the caller has checked the file's size.
void read_samples(const std::filesystem::path& path, std::uint64_t offset, RawSampleType type, bool swap, std::uint64_t samples,
                  double slope, double intercept, SampleVolume& out, const ProgressCallback* progress = nullptr);

}  // namespace isomesh::detail
