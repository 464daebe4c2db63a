#include "patient_frame.h"

namespace isomesh::cli {

std::optional<PatientFrame> patient_frame(const VolumeInfo& info) {
  // The frame the reader put the positions in (world_frame.h): RAS+ by
  // default for every file with a patient frame, LPS+ with --frame lps;
  // none for sample indices or files that name no frame.
  if (info.frame == "index" || info.frame.empty()) return std::nullopt;
  return patient_frame_from_code(info.frame);
}

}  // namespace isomesh::cli
