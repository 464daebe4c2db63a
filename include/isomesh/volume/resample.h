#pragma once
// Model no more than needed: crop a volume to a region of interest, or
// average it down by whole blocks, before meshing or rendering.
#include "isomesh/volume/dense_volume.h"

namespace isomesh {

// Sample index box, both ends included: samples lo[a] .. hi[a] on axis a.
struct SampleBox {
  Index3 lo{0, 0, 0};
  Index3 hi{0, 0, 0};
};

// The samples inside `box`, with the same spacing and axes, the origin moved
// to sample lo (so every kept sample stays where it was in the world).
// Throws InputError if the box is empty or reaches outside the volume, naming
// the volume's dims.
DenseVolume crop(const DenseVolume& volume, const SampleBox& box);

// Averages blocks of k x k x k samples (k >= 1) into one sample at the
// block's centre: spacing times k, the origin at the first block's centre,
// floor(n / k) samples on an axis of n (the last n mod k samples are
// dropped, which keeps the grid regular; an axis with fewer than k samples
// is averaged whole into one sample, at its centre). A block with a NaN
// sample becomes NaN; +-Inf propagate as in a sum. Throws InputError for
// k < 1.
DenseVolume downsample(const DenseVolume& volume, int k);

}  // namespace isomesh
