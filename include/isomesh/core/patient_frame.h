#pragma once
// Patient frames (RAS+, LPS+, LAS+...): the anatomical direction each world
// axis points to, read from a three-letter code or a NRRD space name. The
// readers move scans between them (io/world_frame.h); cameras show a scan
// upright in one (render/view_defaults.h).
#include "isomesh/core/vec.h"

#include <optional>
#include <string>
#include <string_view>

namespace isomesh {

// A patient frame as the directions of superior and anterior in world coordinates.
struct PatientFrame {
  std::string name;  // "RAS", "LPS", ...: the positive directions of world x, y, z
  Vec3 superior{0.0, 0.0, 1.0};
  Vec3 anterior{0.0, 1.0, 0.0};
};

// From a three-letter code ("RAS", "lps", "LAS") or a NRRD space name
// ("right-anterior-superior", "left-posterior-superior-time"); nullopt for
// anything that does not name one of R/L, A/P and S/I on each axis, once
// each (scanner-xyz, 3D-right-handed).
std::optional<PatientFrame> patient_frame_from_code(std::string_view code);

}  // namespace isomesh
