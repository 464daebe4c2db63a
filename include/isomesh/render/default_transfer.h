#pragma once
// The transfer function a render takes when none is given, for a scene or a
// volume (the command line's render and the Python module's render alike).
#include "isomesh/core/vec.h"
#include "isomesh/field/field.h"
#include "isomesh/field/scene.h"
#include "isomesh/render/transfer.h"
#include "isomesh/volume/dense_volume.h"

#include <string>

namespace isomesh {

// fire and cloud: their presets; other scenes: dense from their threshold to
// a tenth of the way to the largest value (sampled coarsely in `bounds`).
TransferFunction default_scene_transfer(const Scene& scene, const Field& field, const Box3& bounds);

// CT volumes (values in Hounsfield units, said by the file or seen in the
// histogram): bone; others: a ramp from Otsu's threshold to a tenth of the
// way to the largest value. Throws InputError naming `name` for a constant
// volume or one with no finite sample.
TransferFunction default_volume_transfer(const DenseVolume& volume, bool said_hounsfield, const std::string& name);

}  // namespace isomesh
