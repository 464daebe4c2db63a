#pragma once
// Deflated Explicit VR Little Endian (1.2.840.10008.1.2.1.99, PS3.5 A.5):
// the whole data set after the file meta information is one raw deflate
// stream (RFC 1951). Inflated here with zlib, the file is parsed as any
// explicit VR little-endian one. Internal to the DICOM series reader.
#include <cstdint>
#include <string>
#include <vector>

namespace isomesh::detail {

// The file with its data set inflated (the meta information as it was).
// Throws InputError "<source>: ..." on a damaged stream or one that would
// inflate past 4 GiB.
std::vector<std::uint8_t> inflate_dicom_data_set(const std::vector<std::uint8_t>& bytes, const std::string& source);

}  // namespace isomesh::detail
