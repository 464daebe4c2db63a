#pragma once
// Which way is up in a scan: the patient frame its positions are in as read
// (VolumeInfo::frame: RAS+ by default for every file with a patient frame,
// LPS+ with --frame lps; io/world_frame.h), as the directions of superior and
// anterior in world coordinates. Scenes, files with no patient frame (raw,
// VTK images, NRRD without an anatomical space) and --frame index have none.
// Cameras use it to show a head upright, seen from the front.
#include "isomesh/io/volume_reader.h"
#include "isomesh/render/view_defaults.h"

#include <optional>

namespace isomesh::cli {

// The frame a volume file's positions are in, as read.
std::optional<PatientFrame> patient_frame(const VolumeInfo& info);

}  // namespace isomesh::cli
