#include "sample_decoding.h"

#include "volume_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <new>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <vector>

namespace isomesh::detail {
namespace fs = std::filesystem;
namespace {

bool kept(RawSampleType type) { return stored_type_of(type) != StoredType::float32; }

template <class T>
void decode(const unsigned char* in, std::size_t count, bool swap, double slope, double intercept, float* out) {
  const bool plain = slope == 1.0 && intercept == 0.0;
  for (std::size_t n = 0; n < count; ++n) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, in + n * sizeof(T), sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    if constexpr (std::is_same_v<T, double>) {
      out[n] = to_float_sample(plain ? v : slope * v + intercept);
    } else {
      // In double from the stored value: an int32 above 2^24 is scaled before
      // it is rounded to float.
      out[n] = plain ? static_cast<float>(v) : to_float_sample(slope * static_cast<double>(v) + intercept);
    }
  }
}

void decode(RawSampleType type, const unsigned char* in, std::size_t count, bool swap, double slope, double intercept, float* out) {
  switch (type) {
    case RawSampleType::uint8: return decode<std::uint8_t>(in, count, false, slope, intercept, out);
    case RawSampleType::int8: return decode<std::int8_t>(in, count, false, slope, intercept, out);
    case RawSampleType::uint16: return decode<std::uint16_t>(in, count, swap, slope, intercept, out);
    case RawSampleType::int16: return decode<std::int16_t>(in, count, swap, slope, intercept, out);
    case RawSampleType::uint32: return decode<std::uint32_t>(in, count, swap, slope, intercept, out);
    case RawSampleType::int32: return decode<std::int32_t>(in, count, swap, slope, intercept, out);
    case RawSampleType::float32: return decode<float>(in, count, swap, slope, intercept, out);
    case RawSampleType::float64: return decode<double>(in, count, swap, slope, intercept, out);
  }
}

// Reverses the bytes of each 16-bit sample in place.
void swap_pairs(unsigned char* p, std::size_t count) {
  for (std::size_t n = 0; n < count; ++n) std::swap(p[2 * n], p[2 * n + 1]);
}

}  // namespace

StoredType stored_type_of(RawSampleType type) {
  switch (type) {
    case RawSampleType::uint8: return StoredType::uint8;
    case RawSampleType::int8: return StoredType::int8;
    case RawSampleType::uint16: return StoredType::uint16;
    case RawSampleType::int16: return StoredType::int16;
    default: return StoredType::float32;
  }
}

SampleVolume allocate_samples(const GridGeometry& geometry, RawSampleType type, double slope, double intercept,
                              const fs::path& source) {
  if (!kept(type)) return SampleVolume(allocate_volume(geometry, source));
  try {
    return SampleVolume(geometry, stored_type_of(type), slope, intercept);
  } catch (const std::bad_alloc&) {
    fail(source, "not enough memory for " + std::to_string(geometry.sample_count()) + " samples");
  } catch (const std::length_error&) {
    fail(source, "not enough memory for " + std::to_string(geometry.sample_count()) + " samples");
  }
}

SampleStream::SampleStream(std::size_t sample_bytes, std::uint64_t samples, DecodeRun decode, const ProgressCallback* progress)
    : size_(sample_bytes), samples_(samples), decode_(std::move(decode)), progress_(progress && *progress ? progress : nullptr) {
  if (size_ == 0 || size_ > sizeof carry_) throw std::logic_error("SampleStream: samples of 1 to 8 bytes");
}

namespace {

SampleStream::DecodeRun decode_into(RawSampleType type, bool swap, double slope, double intercept, SampleVolume& out) {
  if (out.type() != stored_type_of(type)) throw std::logic_error("SampleStream: the volume holds another type");
  const std::size_t size = sample_bytes(type);
  swap = swap && size > 1;
  if (!out.is_float()) {
    auto* stored = static_cast<unsigned char*>(out.stored_data());
    return [stored, size, swap](const unsigned char* p, std::size_t count, std::uint64_t first) {
      std::memcpy(stored + first * size, p, count * size);
      if (swap) swap_pairs(stored + first * size, count);
    };
  }
  float* floats = out.floats().data();
  return [=](const unsigned char* p, std::size_t count, std::uint64_t first) {
    decode(type, p, count, swap, slope, intercept, floats + first);
  };
}

}  // namespace

SampleStream::SampleStream(RawSampleType type, bool swap, double slope, double intercept, SampleVolume& out,
                           const ProgressCallback* progress)
    : SampleStream(sample_bytes(type), out.size(), decode_into(type, swap, slope, intercept, out), progress) {}

std::size_t SampleStream::feed(const unsigned char* p, std::size_t n) {
  std::size_t taken = 0;
  if (carried_ > 0) {
    const std::size_t k = std::min(size_ - carried_, n);
    std::memcpy(carry_ + carried_, p, k);
    carried_ += k;
    taken += k;
    if (carried_ < size_) return taken;
    carried_ = 0;
    decode_run(carry_, 1);
  }
  const auto whole = std::size_t(std::min<std::uint64_t>((n - taken) / size_, samples_ - filled_));
  decode_run(p + taken, whole);
  taken += whole * size_;
  if (!done() && taken < n) {  // a partial sample at the end
    carried_ = n - taken;
    std::memcpy(carry_, p + taken, carried_);
    taken = n;
  }
  return taken;
}

void SampleStream::decode_run(const unsigned char* p, std::size_t count) {
  if (count > 0) decode_(p, count, filled_);
  filled_ += count;
  if (progress_ && samples_ > 0) (*progress_)(double(filled_) / double(samples_));
}

void read_samples(const fs::path& path, std::uint64_t offset, RawSampleType type, bool swap, std::uint64_t samples, double slope,
                  double intercept, SampleVolume& out, const ProgressCallback* progress) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open (" + std::generic_category().message(errno) + ")");
  in.seekg(std::streamoff(offset));
  const std::size_t size = sample_bytes(type);
  const bool plain_floats = type == RawSampleType::float32 && !swap && slope == 1.0 && intercept == 0.0;
  auto read = [&](char* to, std::uint64_t first, std::size_t count) {
    in.read(to, std::streamsize(count * size));
    if (std::size_t(in.gcount()) != count * size) fail(path, "read failed at sample " + std::to_string(first));
  };
  if (kept(type) || plain_floats) {
    // No conversion: straight into the volume, in large reads.
    char* base = kept(type) ? static_cast<char*>(out.stored_data()) : reinterpret_cast<char*>(out.floats().data());
    constexpr std::size_t kPiece = std::size_t(1) << 24;
    for (std::uint64_t first = 0; first < samples; first += kPiece) {
      const auto count = std::size_t(std::min<std::uint64_t>(kPiece, samples - first));
      read(base + first * size, first, count);
      if (swap && size == 2) swap_pairs(reinterpret_cast<unsigned char*>(base + first * size), count);
      if (progress && *progress) (*progress)(double(first + count) / double(samples));
    }
    return;
  }
  SampleStream stream(type, swap, slope, intercept, out, progress);
  constexpr std::size_t kChunkSamples = std::size_t(1) << 16;
  std::vector<unsigned char> buffer(kChunkSamples * size);
  for (std::uint64_t first = 0; first < samples; first += kChunkSamples) {
    const auto count = std::size_t(std::min<std::uint64_t>(kChunkSamples, samples - first));
    read(reinterpret_cast<char*>(buffer.data()), first, count);
    stream.feed(buffer.data(), count * size);
  }
}

}  // namespace isomesh::detail
