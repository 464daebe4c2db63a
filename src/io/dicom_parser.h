#pragma once
// DICOM Part 10 files on a byte buffer (PS3.10 file format, PS3.5 encoding):
// the tags a slice of an image series needs, and its pixel data decoded to
// float32. Internal to the DICOM series reader; a header of its own so that
// tests and the fuzz target call the parser on bytes in memory.
//
// Read: the 128-byte preamble and "DICM"; the file meta group (explicit VR
// little endian); the data set in implicit VR little endian, explicit VR
// little endian or explicit VR big endian, or in explicit VR little endian
// with encapsulated pixel data (the compressed syntaxes: the series reader
// has GDCM decode the samples, dicom_decompression.h), or deflated once
// inflated (dicom_deflate.h). Multi-frame files: NumberOfFrames, the shared
// and per-frame functional groups, GridFrameOffsetVector (dicom_frames.h
// makes the frames slices).
//
// Defensive: every length is checked against the bytes left, sequences and
// items of undefined length are walked (not searched for delimiters) with a
// nesting bound, and nothing is allocated from a field that was not checked
// against the buffer. Failures throw InputError "<source>: <problem>".
#include "isomesh/volume/sample_volume.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace isomesh::detail {

// The geometry and rescaling of a frame that an enhanced multi-frame file
// (PS3.3 C.7.6.16) gives in its functional groups: Plane Position (0020,9113),
// Plane Orientation (0020,9116), Pixel Measures (0028,9110) and Pixel Value
// Transformation (0028,9145). What a group gives overrides the file's
// top-level value.
struct DicomFrameGroups {
  std::optional<std::array<double, 3>> position;
  std::optional<std::array<double, 6>> orientation;
  std::optional<std::array<double, 2>> pixel_spacing;
  std::optional<double> slice_thickness;
  std::optional<double> spacing_between_slices;
  std::optional<double> rescale_slope;
  std::optional<double> rescale_intercept;
};

// 128-byte preamble followed by "DICM".
bool has_dicom_magic(const std::uint8_t* data, std::size_t size);

struct DicomSlice {
  std::string transfer_syntax;  // UID, e.g. 1.2.840.10008.1.2.1
  bool explicit_vr = true;
  bool big_endian = false;

  std::string sop_class_uid;    // (0008,0016)
  std::string modality;         // (0008,0060), e.g. "CT", "MR"
  std::string series_uid;       // (0020,000E) SeriesInstanceUID
  std::optional<std::int64_t> instance_number;  // (0020,0013)

  std::uint16_t samples_per_pixel = 1;  // (0028,0002)
  std::string photometric;              // (0028,0004), e.g. MONOCHROME2
  std::int64_t number_of_frames = 1;    // (0028,0008)
  std::uint16_t rows = 0;               // (0028,0010)
  std::uint16_t columns = 0;            // (0028,0011)
  std::uint16_t bits_allocated = 0;     // (0028,0100)
  std::uint16_t bits_stored = 0;        // (0028,0101); absent: bits allocated
  bool bits_stored_given = false;       // (0028,0101) was in the file
  std::optional<std::uint16_t> high_bit;  // (0028,0102); absent: bits stored - 1
  std::uint16_t pixel_representation = 0;  // (0028,0103): 0 unsigned, 1 two's complement

  // (0028,0030) PixelSpacing: between rows (along a column), between columns (along a row).
  std::optional<std::array<double, 2>> pixel_spacing;
  std::optional<std::array<double, 2>> imager_pixel_spacing;  // (0018,1164), a fallback
  std::optional<std::array<double, 3>> position;     // (0020,0032) ImagePositionPatient
  std::optional<std::array<double, 6>> orientation;  // (0020,0037) row then column direction cosines
  std::optional<double> slice_thickness;             // (0018,0050)
  std::optional<double> spacing_between_slices;      // (0018,0088)
  std::optional<double> rescale_slope;               // (0028,1053)
  std::optional<double> rescale_intercept;           // (0028,1052)
  std::optional<double> dose_grid_scaling;           // (3004,000E), RT dose: a rescale slope

  // Multi-frame files: (5200,9229) SharedFunctionalGroupsSequence, (5200,9230)
  // PerFrameFunctionalGroupsSequence (one item per frame, or none), and
  // (3004,000C) GridFrameOffsetVector (RT dose: each frame's offset along
  // the normal). split_dicom_frames applies them.
  DicomFrameGroups shared_groups;
  std::vector<DicomFrameGroups> per_frame_groups;
  std::vector<double> grid_frame_offsets;

  // (7FE0,0010) within the buffer: offset and length of the value.
  // Encapsulated (compressed) pixel data: the offset of its fragments, length 0.
  bool has_pixel_data = false;
  bool pixel_encapsulated = false;
  std::size_t pixel_offset = 0;
  std::size_t pixel_length = 0;
  // Eight-bit samples in big-endian OW come byte-swapped within 16-bit words.
  bool pixel_words = false;

  // Bytes one frame's samples take (rows * columns * bits allocated / 8).
  std::size_t frame_bytes() const {
    return std::size_t(rows) * std::size_t(columns) * (std::size_t(bits_allocated) / 8);
  }
  // Bytes of all frames (parse_dicom has checked that the product fits).
  std::size_t all_frame_bytes() const { return frame_bytes() * std::size_t(number_of_frames); }
  // Bytes decoding reads: the frames, rounded up to whole words if swapped.
  std::size_t pixel_bytes_needed() const {
    const std::size_t n = all_frame_bytes();
    return pixel_words && bits_allocated == 8 ? n + (n & 1) : n;
  }
};

// The transfer syntax UID of a Part 10 file's meta information (the same
// errors as parse_dicom for a file that is not one).
std::string dicom_transfer_syntax(const std::uint8_t* data, std::size_t size, const std::string& source);
// Where the data set starts: after the file meta information.
std::size_t dicom_data_set_offset(const std::uint8_t* data, std::size_t size, const std::string& source);
// Implicit VR little endian, explicit VR little or big endian.
bool is_uncompressed_syntax(const std::string& uid);

// Parses a Part 10 file held in data[0, size). Stops after the pixel data
// element. Checks what decoding needs (see decode_dicom_pixels) only when
// the file has pixel data; a file without it parses (the caller skips it).
DicomSlice parse_dicom(const std::uint8_t* data, std::size_t size, const std::string& source);

// Throws InputError "<source>: pixel data holds ..." unless pixel_length is
// exactly the frames' bytes (and a pad byte for an odd total). parse_dicom
// calls it for pixel data that is not encapsulated; the reader, once GDCM
// has decoded encapsulated samples.
void check_pixel_length(const DicomSlice& slice, const std::string& source);

// Decodes the slice's pixel data (its first frame: rows * columns samples,
// rows top to bottom; split_dicom_frames gives the others) into
// out[0, rows * columns): the stored bits, sign-extended for
// pixel representation 1, times the rescale slope plus the intercept.
// `data` and `size` are the buffer the slice was parsed from.
void decode_dicom_pixels(const DicomSlice& slice, const std::uint8_t* data, std::size_t size, float* out,
                         const std::string& source);

// The same pixels as stored (masked and sign-extended, not rescaled), into
// integers of 8 or 16 bits that hold BitsStored (dicom_stored_type tells).
void decode_dicom_stored(const DicomSlice& slice, const std::uint8_t* data, std::size_t size, void* out,
                         const std::string& source);
// uint8, int8, uint16 or int16 for a slice of at most 16 allocated bits;
// float32 (not kept) otherwise.
StoredType dicom_stored_type(const DicomSlice& slice);

// A name for a transfer syntax UID ("JPEG Baseline (Process 1)"), or the UID.
std::string transfer_syntax_name(const std::string& uid);

}  // namespace isomesh::detail
