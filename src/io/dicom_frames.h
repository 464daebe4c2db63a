#pragma once
// The frames of a parsed DICOM file as slices of their own: one header per
// frame with its own position, orientation, pixel spacing and rescaling (the
// file's values, then the shared functional groups, then the frame's), and
// the byte offset of its samples. Internal to the DICOM series reader; a
// header of its own so that tests and the fuzz target call it on bytes in
// memory.
#include "dicom_parser.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace isomesh::detail {

// Where a multi-frame file's frame positions came from, for the reader's notes.
enum class FramePositions {
  single_frame,   // one frame: the file's own ImagePositionPatient (or none)
  per_frame,      // enhanced: PerFrameFunctionalGroupsSequence's Plane Position
  grid_offsets,   // RT dose: ImagePositionPatient plus GridFrameOffsetVector along the normal
  stacked,        // none per frame: ImagePositionPatient plus k slice spacings along the normal
  frame_order,    // no position at all: frames ordered as stored (InstanceNumber 1, 2, ...)
};

struct DicomFrames {
  std::vector<DicomSlice> frames;  // number_of_frames 1 each, pixel_offset at the frame's samples
  FramePositions positions = FramePositions::single_frame;
};

// Splits `file` (parsed from data[0, size), its pixel data decoded there:
// not encapsulated) into its frames.
// Eight-bit samples in big-endian OW are swapped back into byte order in
// `data` first, so that a frame of odd length stands alone.
DicomFrames split_dicom_frames(DicomSlice file, std::uint8_t* data, std::size_t size);

// Says how the frame positions were found, e.g. "frame positions from GridFrameOffsetVector (3004,000C)".
std::string frame_positions_note(FramePositions p);

}  // namespace isomesh::detail
