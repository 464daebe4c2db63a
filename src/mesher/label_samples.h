#pragma once
// A label map's samples as the label meshers read them (private to
// src/mesher): at their stored type, compared as stored (two samples hold the
// same label exactly when they hold the same stored value: checked when
// made), with the label and the selection of a stored value looked up.
#include "isomesh/core/error.h"
#include "isomesh/mesh/labeled_mesh.h"
#include "isomesh/mesher/label_surfaces.h"
#include "isomesh/volume/sample_volume.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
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

// Per sample row (j, k), at j + ny k: whether it holds one value throughout,
// by `same` (the label meshers pass over such rows whole).
template <typename T, typename Same>
std::vector<std::uint8_t> uniform_rows(const LabelSamples<T>& s, Same same) {
  std::vector<std::uint8_t> flat(std::size_t(s.ny * s.nz));
  tbb::parallel_for(tbb::blocked_range<Index>(0, s.nz), [&](const tbb::blocked_range<Index>& r) {
    for (Index k = r.begin(); k < r.end(); ++k)
      for (Index j = 0; j < s.ny; ++j) {
        const T* row = s.row(j, k);
        flat[std::size_t(j + s.ny * k)] = std::all_of(row + 1, row + s.nx, [&](T v) { return same(v, row[0]); });
      }
  });
  return flat;
}

// Where each row's vertices and elements (triangles, quads) start, from
// their counts per row (`Count::vertices` and `elements`), in row order.
struct RowStarts {
  std::vector<std::uint64_t> vertex, element;
};
template <typename Count, typename Elements>
RowStarts row_starts(const std::vector<Count>& counts, Elements Count::*elements) {
  RowStarts starts;
  starts.vertex.resize(counts.size());
  starts.element.resize(counts.size());
  std::uint64_t vertices = 0, total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    starts.vertex[r] = vertices;
    starts.element[r] = total;
    vertices += counts[r].vertices;
    total += counts[r].*elements;
  }
  // One number short of 2^32: the interface mesher marks cells without a vertex with the largest.
  if (vertices >= std::numeric_limits<VertexId>::max())
    throw std::runtime_error("labels: " + std::to_string(vertices) + " vertices exceed the 32-bit index range");
  starts.vertex.push_back(vertices);
  starts.element.push_back(total);
  return starts;
}

// The samples of `volume` (stored type T) checked to be labels: integers
// (float samples and the values of stored integers both), within Label's
// range, one label per stored value. Throws InputError naming a sample that
// is not.
template <typename T>
LabelSamples<T> label_samples(const SampleVolume& volume, const SampleReader<T>& reader, const LabelOptions& options);

}  // namespace isomesh::detail
