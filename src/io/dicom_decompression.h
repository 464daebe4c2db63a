#pragma once
// DICOM files in a compressed transfer syntax, decompressed by GDCM (its
// codecs: JPEG baseline, extended and lossless, JPEG-LS, JPEG 2000, RLE):
// rewritten in explicit VR little endian, so that the series reader's own
// parser (dicom_parser.h) reads their tags and samples as those of any
// uncompressed file. Internal to the DICOM series reader; its own file, for
// which without_libraries.cpp has a stand-in (the front end links no GDCM).
#include <cstdint>
#include <string>
#include <vector>

namespace isomesh::detail {

// The file's bytes rewritten uncompressed. Throws InputError "<source>:
// GDCM could not ..." naming the transfer syntax when it cannot.
std::vector<std::uint8_t> decompress_dicom(const std::vector<std::uint8_t>& bytes, const std::string& source);

// Whether the codecs' own messages reach stdout and stderr while decoding
// (off by default; route_library_messages turns them on with --verbose).
void set_dicom_codec_messages(bool shown);

}  // namespace isomesh::detail
