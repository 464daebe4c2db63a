#pragma once
// A dense grid of samples kept at the type a file stored them in, so that a
// scan of 8- or 16-bit integers is meshed without a float copy of four times
// its size. Each stored integer s stands for the float value
// value_table()[s - lowest], which is what a reader's float conversion gives
// for it (float(s), or float(slope * s + intercept) computed in double, beyond
// float's range infinity): so reading through the table gives, sample for
// sample, the float copy's values, and a mesher that reads through it the
// float copy's mesh. Float samples (and types of 32 bits or more, which a
// float copy does not enlarge) are held as a DenseVolume.
#include "isomesh/core/bulk_allocator.h"
#include "isomesh/volume/dense_volume.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace isomesh {

enum class StoredType : std::uint8_t { float32, uint8, int8, uint16, int16 };

const char* to_string(StoredType type);
std::size_t stored_bytes(StoredType type);

// How a mesher reads samples of type T: value(n) is the float value of the
// sample at linear index n.
template <typename T>
struct SampleReader {
  const T* samples = nullptr;
  const float* table = nullptr;  // integers only: value of stored s at s - lowest
  float value(Index n) const {
    if constexpr (std::is_same_v<T, float>)
      return samples[n];
    else
      return table[std::size_t(int(samples[n]) - int(std::numeric_limits<T>::lowest()))];
  }
};

class SampleVolume {
 public:
  SampleVolume() = default;
  explicit SampleVolume(DenseVolume floats);
  // Integer samples of `type` (not float32), not initialised: the reader
  // fills stored_data(). value = float(stored) for slope 1 and intercept 0,
  // else float(slope * stored + intercept) computed in double. Throws
  // std::bad_alloc when the memory is not there.
  SampleVolume(const GridGeometry& geometry, StoredType type, double slope = 1.0, double intercept = 0.0);

  StoredType type() const { return type_; }
  bool is_float() const { return type_ == StoredType::float32; }
  const GridGeometry& geometry() const { return is_float() ? floats_.geometry() : geometry_; }
  const Index3& dims() const { return geometry().dims; }
  // The same samples placed anew in the world; `geometry` must have the same dims.
  void place(const GridGeometry& geometry);
  std::size_t size() const { return std::size_t(geometry().empty() ? 0 : geometry().sample_count()); }
  std::size_t bytes() const { return size() * stored_bytes(type_); }

  // float32 samples only.
  DenseVolume& floats() { return floats_; }
  const DenseVolume& floats() const { return floats_; }
  // Integer samples only: the stored samples, x fastest, and their values.
  void* stored_data() { return stored_.data(); }
  const void* stored_data() const { return stored_.data(); }
  const std::vector<float>& value_table() const { return table_; }

  float value(Index i, Index j, Index k) const;

  // Range of the values (parallel). Integers: from the lowest and highest
  // stored value, the table being monotone; from the count of each stored
  // value (stored_counts) where some values are infinite.
  ValueRange range() const;
  // How many samples hold each stored value (integers only; index s - lowest),
  // counted on the first call: not to be called from two threads at once.
  const std::vector<std::uint64_t>& stored_counts() const;

  // The float copy (moved out for float32). Leaves this volume empty.
  DenseVolume to_dense() &&;

  // Calls f(SampleReader<T>) with T the stored type.
  template <typename F>
  decltype(auto) visit(F&& f) const {
    switch (type_) {
      case StoredType::uint8: return f(reader<std::uint8_t>());
      case StoredType::int8: return f(reader<std::int8_t>());
      case StoredType::uint16: return f(reader<std::uint16_t>());
      case StoredType::int16: return f(reader<std::int16_t>());
      case StoredType::float32: break;
    }
    return f(SampleReader<float>{floats_.data(), nullptr});
  }

 private:
  template <typename T>
  SampleReader<T> reader() const {
    return {static_cast<const T*>(static_cast<const void*>(stored_.data())), table_.data()};
  }

  StoredType type_ = StoredType::float32;
  DenseVolume floats_;
  GridGeometry geometry_;
  std::vector<unsigned char, BulkAllocator<unsigned char>> stored_;  // not zeroed: the reader writes every byte
  std::vector<float> table_;
  mutable std::vector<std::uint64_t> counts_;  // computed once, on first use
};

}  // namespace isomesh
