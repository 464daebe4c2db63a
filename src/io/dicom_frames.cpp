// Multi-frame DICOM files as one slice per frame (PS3.3 C.7.6.6 multi-frame,
// C.7.6.16 multi-frame functional groups, C.8.8.3 RT dose).
#include "dicom_frames.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <stdexcept>
#include <utility>

namespace isomesh::detail {
namespace {

template <class T>
void override_with(std::optional<T>& value, const std::optional<T>& given) {
  if (given) value = given;
}

void apply(DicomSlice& h, const DicomFrameGroups& g) {
  override_with(h.position, g.position);
  override_with(h.orientation, g.orientation);
  override_with(h.pixel_spacing, g.pixel_spacing);
  override_with(h.slice_thickness, g.slice_thickness);
  override_with(h.spacing_between_slices, g.spacing_between_slices);
  override_with(h.rescale_slope, g.rescale_slope);
  override_with(h.rescale_intercept, g.rescale_intercept);
}

// The slice normal, row cosines x column cosines (z without an orientation).
glm::dvec3 normal_of(const DicomSlice& h) {
  if (!h.orientation) return glm::dvec3(0.0, 0.0, 1.0);
  const auto& o = *h.orientation;
  const glm::dvec3 n = glm::cross(glm::dvec3(o[0], o[1], o[2]), glm::dvec3(o[3], o[4], o[5]));
  const double length = glm::length(n);
  return length > 0.0 ? n / length : glm::dvec3(0.0, 0.0, 1.0);
}

std::array<double, 3> moved(const std::array<double, 3>& p, const glm::dvec3& normal, double distance) {
  return {p[0] + distance * normal.x, p[1] + distance * normal.y, p[2] + distance * normal.z};
}

}  // namespace

DicomFrames split_dicom_frames(DicomSlice file, std::uint8_t* data, std::size_t size) {
  DicomFrames out;
  const std::size_t count = std::size_t(file.number_of_frames);
  const std::size_t frame_bytes = file.frame_bytes();
  if (!file.has_pixel_data || file.pixel_encapsulated || file.pixel_offset > size ||
      size - file.pixel_offset < file.pixel_bytes_needed())
    throw std::logic_error("split_dicom_frames: no decoded pixel data in the buffer");
  if (file.pixel_words && file.bits_allocated == 8 && count > 1) {
    std::uint8_t* p = data + file.pixel_offset;
    for (std::size_t b = 0; b + 1 < file.pixel_bytes_needed(); b += 2) std::swap(p[b], p[b + 1]);
    file.pixel_words = false;
  }
  // RT dose's scaling is its rescale slope (PS3.3 C.8.8.3.2).
  if (!file.rescale_slope && file.dose_grid_scaling) file.rescale_slope = file.dose_grid_scaling;

  DicomSlice base = file;
  base.per_frame_groups.clear();
  base.grid_frame_offsets.clear();
  base.shared_groups = {};
  base.number_of_frames = 1;
  apply(base, file.shared_groups);

  // Positions in some frames' groups only: those frames keep theirs and the
  // reader's checks name a frame without one.
  bool per_frame_positions = false;
  for (const DicomFrameGroups& g : file.per_frame_groups) per_frame_positions = per_frame_positions || g.position.has_value();
  out.positions = count == 1                         ? FramePositions::single_frame
                  : per_frame_positions              ? FramePositions::per_frame
                  : !base.position                   ? FramePositions::frame_order
                  : !file.grid_frame_offsets.empty() ? FramePositions::grid_offsets
                                                     : FramePositions::stacked;
  const glm::dvec3 normal = normal_of(base);
  const double step = base.spacing_between_slices && *base.spacing_between_slices > 0.0 ? *base.spacing_between_slices
                      : base.slice_thickness && *base.slice_thickness > 0.0             ? *base.slice_thickness
                                                                                        : 1.0;
  out.frames.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    DicomSlice h = base;
    if (!file.per_frame_groups.empty()) apply(h, file.per_frame_groups[k]);
    h.pixel_offset = file.pixel_offset + k * frame_bytes;
    h.pixel_length = h.pixel_bytes_needed();
    switch (out.positions) {
      case FramePositions::grid_offsets:
        h.position = moved(*base.position, normal, file.grid_frame_offsets[k] - file.grid_frame_offsets[0]);
        break;
      case FramePositions::stacked: h.position = moved(*base.position, normal, double(k) * step); break;
      case FramePositions::frame_order: h.instance_number = std::int64_t(k) + 1; break;
      case FramePositions::single_frame:
      case FramePositions::per_frame: break;
    }
    out.frames.push_back(std::move(h));
  }
  return out;
}

std::string frame_positions_note(FramePositions p) {
  switch (p) {
    case FramePositions::single_frame: return "";
    case FramePositions::per_frame: return "frame positions from the per-frame functional groups (5200,9230)";
    case FramePositions::grid_offsets: return "frame positions from GridFrameOffsetVector (3004,000C) along the normal";
    case FramePositions::stacked:
      return "no per-frame positions: frames stacked from ImagePositionPatient by SpacingBetweenSlices (or SliceThickness, or 1 mm)";
    case FramePositions::frame_order: return "no positions: frames ordered as stored";
  }
  return "";
}

}  // namespace isomesh::detail
