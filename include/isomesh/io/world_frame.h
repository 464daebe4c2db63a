#pragma once
// The world frame a volume's positions are given in. Medical formats name a
// patient frame, each its own: NIfTI's world is RAS+ (x towards the
// patient's right, y anterior, z superior), DICOM's LPS+, MetaImage's LPS+
// (ITK's convention), NRRD's whatever its "space" says. The readers put
// every scan in one frame, RAS+ by default, so that the same patient from two
// formats lands at the same positions; or in LPS+, or in index coordinates.
#include "isomesh/core/grid_geometry.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace isomesh {

enum class FrameChoice {
  automatic,  // RAS+ for a file with a patient frame, else the file's own world
  ras,
  lps,
  index,      // (i, j, k) sample indices: no spacing, origin or orientation
};

// "ras", "lps", "index" (and "auto"); nullopt for other names.
std::optional<FrameChoice> frame_choice_from_name(std::string_view name);

// The grid moved from the file's patient frame `file_frame` (three letters,
// the direction each world axis points to: "RAS", "LPS", "LAS"...; "" for a
// file that names none) into `choice`. `frame` is set to the frame of the
// result: "RAS", "LPS", "index", or "" (the file's own world, which is no
// patient frame). Asking RAS or LPS of a file without a patient frame throws
// InputError naming `path` (give --frame index, or leave it out).
GridGeometry in_frame(const GridGeometry& grid, const std::string& file_frame, FrameChoice choice, std::string& frame,
                      const std::filesystem::path& path);

// The three-letter frame a NRRD "space" names ("right-anterior-superior" or
// "RAS" and their -time forms: "RAS"), or "" for one that is no patient frame
// (scanner-xyz, 3D-right-handed).
std::string nrrd_patient_frame(std::string_view space);

}  // namespace isomesh
