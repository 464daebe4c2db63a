#pragma once
// The pixel data of DICOM files in an encapsulated (compressed) transfer
// syntax, decoded by GDCM's codecs (JPEG baseline, extended and lossless,
// JPEG-LS, JPEG 2000, RLE). GDCM decodes only the samples: the tags, the
// geometry and the frames come from isomesh's own parser (dicom_parser.h),
// for compressed files as for the others. Internal to the DICOM series
// reader; its own file, for which without_libraries.cpp has a stand-in (the
// front end links no GDCM).
#include "dicom_parser.h"

#include <cstdint>
#include <string>
#include <vector>

namespace isomesh::detail {

// All frames of the file's pixel data decoded, laid out as the uncompressed
// syntaxes store them (little-endian words of BitsAllocated bits, frame after
// frame): header.all_frame_bytes() bytes. `header` is parse_dicom's of the
// same bytes. Throws InputError "<source>: ..." naming the transfer syntax
// when GDCM cannot decode them or decodes another layout.
std::vector<std::uint8_t> decode_encapsulated_pixels(const std::vector<std::uint8_t>& bytes, const DicomSlice& header,
                                                     const std::string& source);

// Whether the codecs' own messages reach stdout and stderr while decoding
// (off by default; route_library_messages turns them on with --verbose).
void set_dicom_codec_messages(bool shown);

}  // namespace isomesh::detail
