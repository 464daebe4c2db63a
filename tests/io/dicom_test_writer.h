#pragma once
// Writes small DICOM Part 10 files for tests (and fuzz seeds): a data-set
// encoder for the three uncompressed transfer syntaxes, with sequences and
// items of defined or undefined length, and a slice builder on top of it.
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace isomesh::test {

inline const char* const kImplicitLittleUid = "1.2.840.10008.1.2";
inline const char* const kExplicitLittleUid = "1.2.840.10008.1.2.1";
inline const char* const kExplicitBigUid = "1.2.840.10008.1.2.2";

using Bytes = std::vector<std::uint8_t>;

// Appends data elements in one encoding. Elements must be added in
// ascending tag order (the parser does not need it, but files are so).
class DicomEncoder {
 public:
  DicomEncoder(bool explicit_vr, bool big_endian) : explicit_(explicit_vr), big_(big_endian) {}
  static DicomEncoder for_syntax(const std::string& uid) {
    return DicomEncoder(uid != kImplicitLittleUid, uid == kExplicitBigUid);
  }

  bool explicit_vr() const { return explicit_; }
  bool big_endian() const { return big_; }

  void u16(std::uint16_t v) {
    if (big_) bytes.insert(bytes.end(), {std::uint8_t(v >> 8), std::uint8_t(v)});
    else bytes.insert(bytes.end(), {std::uint8_t(v), std::uint8_t(v >> 8)});
  }
  void u32(std::uint32_t v) {
    if (big_) {
      u16(std::uint16_t(v >> 16));
      u16(std::uint16_t(v));
    } else {
      u16(std::uint16_t(v));
      u16(std::uint16_t(v >> 16));
    }
  }

  // An element header; `length` may be 0xFFFFFFFF (undefined).
  void header(std::uint16_t group, std::uint16_t element, const char* vr, std::uint32_t length) {
    u16(group);
    u16(element);
    if (!explicit_) return u32(length);
    bytes.push_back(std::uint8_t(vr[0]));
    bytes.push_back(std::uint8_t(vr[1]));
    static const char* const kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
    bool long_form = false;
    for (const char* l : kLong) long_form |= std::strncmp(l, vr, 2) == 0;
    if (long_form) {
      u16(0);
      u32(length);
    } else {
      u16(std::uint16_t(length));
    }
  }

  void raw(std::uint16_t group, std::uint16_t element, const char* vr, const Bytes& value) {
    header(group, element, vr, std::uint32_t(value.size()));
    bytes.insert(bytes.end(), value.begin(), value.end());
  }
  // A text value padded to even length (UIDs with NUL, the rest with space).
  void text(std::uint16_t group, std::uint16_t element, const char* vr, std::string value) {
    if (value.size() % 2) value += std::strncmp(vr, "UI", 2) == 0 ? '\0' : ' ';
    raw(group, element, vr, Bytes(value.begin(), value.end()));
  }
  void us(std::uint16_t group, std::uint16_t element, std::uint16_t v) {
    header(group, element, "US", 2);
    u16(v);
  }
  // Decimal strings joined by backslashes (full precision: tests compare exactly).
  template <std::size_t N>
  void ds(std::uint16_t group, std::uint16_t element, const std::array<double, N>& values) {
    std::string s;
    for (std::size_t n = 0; n < N; ++n) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", values[n]);
      if (n) s += '\\';
      s += buf;
    }
    text(group, element, "DS", s);
  }

  // Sequences and items of undefined length, and their delimiters.
  void begin_sequence(std::uint16_t group, std::uint16_t element, const char* vr = "SQ") {
    header(group, element, vr, 0xFFFFFFFFu);
  }
  void begin_item() { item_tag(0xE000, 0xFFFFFFFFu); }
  void end_item() { item_tag(0xE00D, 0); }
  void end_sequence() { item_tag(0xE0DD, 0); }
  // An item of defined length holding `content` (encoded alike).
  void item(const Bytes& content) {
    item_tag(0xE000, std::uint32_t(content.size()));
    bytes.insert(bytes.end(), content.begin(), content.end());
  }

  Bytes bytes;

 private:
  void item_tag(std::uint16_t element, std::uint32_t length) {
    u16(0xFFFE);
    u16(element);
    u32(length);
  }
  bool explicit_;
  bool big_;
};

// Preamble, "DICM", the file meta group (explicit VR little endian) naming
// `transfer_syntax`, then the data set.
inline Bytes part10_file(const std::string& transfer_syntax, const Bytes& dataset) {
  DicomEncoder meta(true, false);
  meta.raw(0x0002, 0x0001, "OB", Bytes{0, 1});
  meta.text(0x0002, 0x0002, "UI", "1.2.840.10008.5.1.4.1.1.4");
  meta.text(0x0002, 0x0003, "UI", "1.2.3.4.5.6");
  meta.text(0x0002, 0x0010, "UI", transfer_syntax);
  DicomEncoder group_length(true, false);
  group_length.header(0x0002, 0x0000, "UL", 4);
  group_length.u32(std::uint32_t(meta.bytes.size()));
  Bytes out(128, 0);
  out.insert(out.end(), {'D', 'I', 'C', 'M'});
  out.insert(out.end(), group_length.bytes.begin(), group_length.bytes.end());
  out.insert(out.end(), meta.bytes.begin(), meta.bytes.end());
  out.insert(out.end(), dataset.begin(), dataset.end());
  return out;
}

// One slice of a test series. Stored values are given as integers; the
// writer puts them into bits_allocated-bit words, shifted to the high bit,
// with `fill_bits` in the unused bits (readers must mask them off).
struct TestSlice {
  std::string transfer_syntax = kExplicitLittleUid;
  std::string series_uid = "1.2.826.0.1.3680043.2.1125.1";
  std::string modality = "MR";
  std::optional<std::int64_t> instance_number;
  std::uint16_t rows = 3, columns = 4;
  std::uint16_t bits_allocated = 16, bits_stored = 16, high_bit = 15, pixel_representation = 0;
  std::uint16_t samples_per_pixel = 1;
  std::string photometric = "MONOCHROME2";
  std::optional<std::array<double, 2>> pixel_spacing = std::array<double, 2>{1.0, 1.0};  // row, column
  std::optional<std::array<double, 3>> position;
  std::optional<std::array<double, 6>> orientation;
  std::optional<double> slice_thickness, spacing_between_slices;
  std::optional<double> rescale_slope, rescale_intercept;
  std::vector<std::int64_t> values;  // rows * columns, row by row
  std::uint64_t fill_bits = 0;
  // Before the image tags: a sequence of undefined length with nested
  // items and a decoy ImagePositionPatient the reader must not take.
  bool with_sequences = false;
  std::optional<std::string> transfer_syntax_override;  // meta says this instead
};

inline Bytes encode_slice(const TestSlice& s) {
  DicomEncoder d = DicomEncoder::for_syntax(s.transfer_syntax);
  d.text(0x0008, 0x0016, "UI", "1.2.840.10008.5.1.4.1.1.4");
  d.text(0x0008, 0x0060, "CS", s.modality);
  if (s.with_sequences) {
    // (0008,1140) ReferencedImageSequence: one item of undefined length
    // holding a decoy position and a nested sequence, one of defined length.
    d.begin_sequence(0x0008, 0x1140);
    d.begin_item();
    d.ds<3>(0x0020, 0x0032, {999.0, 999.0, 999.0});
    d.begin_sequence(0x0008, 0x1155 + 1);
    d.begin_item();
    d.us(0x0028, 0x0010, 7);
    d.end_item();
    d.end_sequence();
    d.end_item();
    DicomEncoder inner = DicomEncoder::for_syntax(s.transfer_syntax);
    inner.us(0x0028, 0x0011, 9);
    d.item(inner.bytes);
    d.end_sequence();
    // (0009,0010) a private UN element of undefined length: an implicit-VR
    // little-endian sequence inside, whatever the file's encoding.
    if (d.explicit_vr()) {
      d.begin_sequence(0x0009, 0x1010, "UN");
      DicomEncoder implicit(false, false);
      implicit.begin_item();
      implicit.ds<3>(0x0020, 0x0032, {-5.0, -5.0, -5.0});
      implicit.end_item();
      implicit.end_sequence();
      d.bytes.insert(d.bytes.end(), implicit.bytes.begin(), implicit.bytes.end());
    }
  }
  if (s.slice_thickness) d.ds<1>(0x0018, 0x0050, {*s.slice_thickness});
  if (s.spacing_between_slices) d.ds<1>(0x0018, 0x0088, {*s.spacing_between_slices});
  d.text(0x0020, 0x000E, "UI", s.series_uid);
  if (s.instance_number) d.text(0x0020, 0x0013, "IS", std::to_string(*s.instance_number));
  if (s.position) d.ds<3>(0x0020, 0x0032, *s.position);
  if (s.orientation) d.ds<6>(0x0020, 0x0037, *s.orientation);
  d.us(0x0028, 0x0002, s.samples_per_pixel);
  d.text(0x0028, 0x0004, "CS", s.photometric);
  d.us(0x0028, 0x0010, s.rows);
  d.us(0x0028, 0x0011, s.columns);
  if (s.pixel_spacing) d.ds<2>(0x0028, 0x0030, *s.pixel_spacing);
  d.us(0x0028, 0x0100, s.bits_allocated);
  d.us(0x0028, 0x0101, s.bits_stored);
  d.us(0x0028, 0x0102, s.high_bit);
  d.us(0x0028, 0x0103, s.pixel_representation);
  if (s.rescale_intercept) d.ds<1>(0x0028, 0x1052, {*s.rescale_intercept});
  if (s.rescale_slope) d.ds<1>(0x0028, 0x1053, {*s.rescale_slope});

  const std::size_t bytes_per = s.bits_allocated / 8u;
  Bytes pixels;
  // A layout with more bits stored than the high bit allows is written unshifted: the reader must
  // reject its header, whatever the samples hold.
  const unsigned shift = s.high_bit + 1 >= s.bits_stored ? unsigned(s.high_bit + 1 - s.bits_stored) : 0u;
  const std::uint64_t mask = s.bits_stored >= 64 ? ~0ull : (1ull << s.bits_stored) - 1;
  const std::uint64_t word_mask = bytes_per >= 8 ? ~0ull : (1ull << (8 * bytes_per)) - 1;
  for (std::int64_t v : s.values) {
    const std::uint64_t word = (((std::uint64_t(v) & mask) << shift) | (s.fill_bits & ~(mask << shift))) & word_mask;
    for (std::size_t b = 0; b < bytes_per; ++b) {
      const std::size_t byte = d.big_endian() ? bytes_per - 1 - b : b;
      pixels.push_back(std::uint8_t(word >> (8 * byte)));
    }
  }
  if (pixels.size() % 2) pixels.push_back(0);
  // Eight-bit samples as OB (a byte stream in every encoding).
  d.raw(0x7FE0, 0x0010, s.bits_allocated == 8 ? "OB" : "OW", pixels);
  return part10_file(s.transfer_syntax_override.value_or(s.transfer_syntax), d.bytes);
}

}  // namespace isomesh::test
