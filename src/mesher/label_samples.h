#pragma once
// A label map's samples as the label meshers read them (private to
// src/mesher): at their stored type, compared as stored (two samples hold the
// same label exactly when they hold the same stored value: checked when
// made), with the label and the selection of a stored value looked up.
#include "isomesh/core/error.h"
#include "isomesh/mesh/labeled_mesh.h"
#include "isomesh/mesher/label_surfaces.h"
#include "isomesh/volume/sample_volume.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace isomesh::detail {

template <typename T>
struct LabelSamples {
  static constexpr bool kTable = !std::is_same_v<T, float>;  // integers: per stored value
  const T* data = nullptr;
  Index nx = 0, ny = 0, nz = 0;
  std::vector<Label> label_table;        // integers: label of stored s at s - lowest
  std::vector<std::uint8_t> chosen_table;  // integers: is stored s selected
  std::vector<Label> chosen;             // floats: the selected labels, ascending (empty: all but background)
  bool all_but_background = true;
  Label background = 0;

  static std::size_t slot(T v) { return std::size_t(int(v) - int(std::numeric_limits<T>::lowest())); }
  Index at(Index i, Index j, Index k) const { return i + nx * (j + ny * k); }
  const T* row(Index j, Index k) const { return data + nx * (j + ny * k); }

  Label label(T v) const {
    if constexpr (kTable) return label_table[slot(v)];
    else return Label(v);
  }
  bool selected(T v) const {
    if constexpr (kTable) {
      return chosen_table[slot(v)] != 0;
    } else {
      const Label l = Label(v);
      return all_but_background ? l != background : std::binary_search(chosen.begin(), chosen.end(), l);
    }
  }
  // The material a sample belongs to in the interface mesh: its label if
  // selected, else the background (one material for every other label).
  static constexpr std::int64_t kBackground = std::numeric_limits<std::int64_t>::min();
  std::int64_t material(T v) const { return selected(v) ? std::int64_t(v) : kBackground; }
};

// The samples of `volume` (stored type T) checked to be labels: integers
// (float samples and the values of stored integers both), within Label's
// range, one label per stored value. Throws InputError naming a sample that
// is not.
template <typename T>
LabelSamples<T> label_samples(const SampleVolume& volume, const SampleReader<T>& reader, const LabelOptions& options);

}  // namespace isomesh::detail
