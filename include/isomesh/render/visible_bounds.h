#pragma once
// Where a picture's content is: the box a camera frames so that what is seen
// fills the view, rather than the whole box the field lives in.
//
// The density a transfer function gives each sample is summed over the
// planes of the grid along each axis; the box keeps the planes between the
// quantiles (1 − kept)/2 and (1 + kept)/2 of that mass on each axis, widened
// by one sample. With kept = 1 it is the samples' own bounding box (an iso
// surface's, with a step transfer function); below 1 it drops the faint
// wisps that reach the corners of a procedural fire or cloud (fire gives
// density in 88% of its 4^3 blocks, most of them all but invisible).
#include "isomesh/core/vec.h"
#include "isomesh/render/transfer.h"
#include "isomesh/volume/dense_volume.h"

namespace isomesh {

// The world box (through the grid's axes) of the samples holding `kept` of
// the density (0 < kept <= 1); empty when no sample gives any density.
Box3 density_box(const DenseVolume& samples, const TransferFunction& transfer, double kept = 0.99);

}  // namespace isomesh
