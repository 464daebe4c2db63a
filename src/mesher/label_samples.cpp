#include "label_samples.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

namespace isomesh::detail {
namespace {

bool is_label(double v) {
  return std::isfinite(v) && v == std::floor(v) && v >= double(std::numeric_limits<Label>::min()) &&
         v <= double(std::numeric_limits<Label>::max());
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

}  // namespace

template <typename T>
LabelSamples<T> label_samples(const SampleVolume& volume, const SampleReader<T>& reader, const LabelOptions& options) {
  LabelSamples<T> s;
  s.data = reader.samples;
  const Index3& d = volume.dims();
  s.nx = d[0];
  s.ny = d[1];
  s.nz = d[2];
  s.background = options.background;
  s.all_but_background = !options.labels;
  std::vector<Label> chosen = options.labels.value_or(std::vector<Label>{});
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  auto is_chosen = [&](Label l) { return s.all_but_background ? l != s.background : std::binary_search(chosen.begin(), chosen.end(), l); };

  if constexpr (LabelSamples<T>::kTable) {
    const std::vector<float>& values = volume.value_table();
    const std::vector<std::uint64_t>& counts = volume.stored_counts();
    s.label_table.assign(values.size(), 0);
    s.chosen_table.assign(values.size(), 0);
    std::map<Label, long> stored_of;  // label -> stored value, to refuse two stored values for one label
    for (std::size_t n = 0; n < values.size(); ++n) {
      if (counts[n] == 0) continue;
      const long stored = long(n) + long(std::numeric_limits<T>::lowest());
      if (!is_label(values[n]))
        throw InputError("labels: stored value " + std::to_string(stored) + " stands for " + number(values[n]) +
                         ", not an integer label (the file's scaling makes it so)");
      const Label l = Label(values[n]);
      if (auto [it, added] = stored_of.emplace(l, stored); !added)
        throw InputError("labels: stored values " + std::to_string(it->second) + " and " + std::to_string(stored) +
                         " both stand for label " + std::to_string(l) + " (the file's scaling makes it so)");
      s.label_table[n] = l;
      s.chosen_table[n] = is_chosen(l) ? 1 : 0;
    }
  } else {
    s.chosen = chosen;
    const Index n = Index(volume.size());
    const Index bad = tbb::parallel_reduce(
        tbb::blocked_range<Index>(0, n, 1 << 16), n,
        [&](const tbb::blocked_range<Index>& r, Index first) {
          for (Index i = r.begin(); i < std::min(r.end(), first); ++i)
            if (!is_label(s.data[i])) return i;
          return first;
        },
        [](Index a, Index b) { return std::min(a, b); });
    if (bad < n) {
      const Index i = bad % s.nx, j = (bad / s.nx) % s.ny, k = bad / (s.nx * s.ny);
      throw InputError("labels: sample (" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) + ") is " +
                       number(s.data[bad]) + ", not an integer label");
    }
  }
  return s;
}

template LabelSamples<float> label_samples(const SampleVolume&, const SampleReader<float>&, const LabelOptions&);
template LabelSamples<std::uint8_t> label_samples(const SampleVolume&, const SampleReader<std::uint8_t>&, const LabelOptions&);
template LabelSamples<std::int8_t> label_samples(const SampleVolume&, const SampleReader<std::int8_t>&, const LabelOptions&);
template LabelSamples<std::uint16_t> label_samples(const SampleVolume&, const SampleReader<std::uint16_t>&, const LabelOptions&);
template LabelSamples<std::int16_t> label_samples(const SampleVolume&, const SampleReader<std::int16_t>&, const LabelOptions&);

}  // namespace isomesh::detail
