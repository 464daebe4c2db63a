#pragma once
// DICOM Part 10 files on a byte buffer (PS3.10 file format, PS3.5 encoding):
// the tags a slice of an image series needs, and its pixel data decoded to
// float32. Internal to the DICOM series reader; a header of its own so that
// tests and the fuzz target call the parser on bytes in memory.
//
// Read: the 128-byte preamble and "DICM"; the file meta group (explicit VR
// little endian); the data set in implicit VR little endian, explicit VR
// little endian or explicit VR big endian. Other transfer syntaxes (the
// compressed ones, deflate) are an error that names them: the series reader
// has GDCM decompress such files first.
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

namespace isomesh::detail {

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

  // (7FE0,0010) within the buffer: offset and length of the value.
  bool has_pixel_data = false;
  std::size_t pixel_offset = 0;
  std::size_t pixel_length = 0;
  // Eight-bit samples in big-endian OW come byte-swapped within 16-bit words.
  bool pixel_words = false;

  // Bytes one slice's samples take (rows * columns * bits allocated / 8).
  std::size_t frame_bytes() const {
    return std::size_t(rows) * std::size_t(columns) * (std::size_t(bits_allocated) / 8);
  }
  // Bytes decoding reads: the frame, rounded up to whole words if swapped.
  std::size_t pixel_bytes_needed() const {
    const std::size_t n = frame_bytes();
    return pixel_words && bits_allocated == 8 ? n + (n & 1) : n;
  }
};

// The transfer syntax UID of a Part 10 file's meta information (the same
// errors as parse_dicom for a file that is not one).
std::string dicom_transfer_syntax(const std::uint8_t* data, std::size_t size, const std::string& source);
// Implicit VR little endian, explicit VR little or big endian: what
// parse_dicom reads. Files in any other (compressed) syntax are decompressed
// by GDCM first (dicom_decompression.h).
bool is_uncompressed_syntax(const std::string& uid);

// Parses a Part 10 file held in data[0, size). Stops after the pixel data
// element. Checks what decoding needs (see decode_dicom_pixels) only when
// the file has pixel data; a file without it parses (the caller skips it).
DicomSlice parse_dicom(const std::uint8_t* data, std::size_t size, const std::string& source);

// Decodes the slice's pixel data (rows * columns samples, rows top to
// bottom) into out[0, rows * columns): the stored bits, sign-extended for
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
