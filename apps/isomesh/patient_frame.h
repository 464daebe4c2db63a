#pragma once
// Which way is up in a scan: the patient frame a volume file's world
// coordinates are in (RAS+ for NIfTI, LPS+ for DICOM and for MetaImage files
// that name an anatomical orientation, the "space" of a NRRD file), as the
// directions of superior and anterior in world coordinates. Scenes and files
// with no patient frame (raw, VTK images, NRRD without an anatomical space)
// have none. Cameras use it to show a head upright, seen from the front.
#include "isomesh/core/vec.h"
#include "isomesh/io/volume_reader.h"

#include <optional>
#include <string>
#include <string_view>

namespace isomesh::cli {

struct PatientFrame {
  std::string name;  // "RAS", "LPS", ...: the positive directions of world x, y, z
  Vec3 superior{0.0, 0.0, 1.0};
  Vec3 anterior{0.0, 1.0, 0.0};
};

// From a three-letter code ("RAS", "lps", "LAS") or a NRRD space name
// ("right-anterior-superior", "left-posterior-superior-time"); nullopt for
// anything that does not name one of R/L, A/P and S/I on each axis.
std::optional<PatientFrame> patient_frame_from_code(std::string_view code);

// The frame a volume file's coordinates are in, from what its reader said.
std::optional<PatientFrame> patient_frame(const VolumeInfo& info);

}  // namespace isomesh::cli
