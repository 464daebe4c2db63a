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

// The slice's samples as stored: bits_allocated-bit words, unpadded.
inline Bytes encode_samples(const TestSlice& s, bool big_endian) {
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
      const std::size_t byte = big_endian ? bytes_per - 1 - b : b;
      pixels.push_back(std::uint8_t(word >> (8 * byte)));
    }
  }
  return pixels;
}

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

  Bytes pixels = encode_samples(s, d.big_endian());
  if (pixels.size() % 2) pixels.push_back(0);
  // Eight-bit samples as OB (a byte stream in every encoding).
  d.raw(0x7FE0, 0x0010, s.bits_allocated == 8 ? "OB" : "OW", pixels);
  return part10_file(s.transfer_syntax_override.value_or(s.transfer_syntax), d.bytes);
}

// How a multi-frame test file gives its frames' geometry.
enum class FrameGeometry {
  enhanced,      // functional groups: orientation and pixel measures shared, positions and rescale per frame
  grid_offsets,  // RT dose style: the first frame's position and GridFrameOffsetVector (3004,000C)
  stacked,       // one ImagePositionPatient and SpacingBetweenSlices, nothing per frame
};

struct MultiFrameOptions {
  FrameGeometry geometry = FrameGeometry::enhanced;
  bool defined_lengths = false;        // sequences and items of defined length (else undefined, delimited)
  std::vector<std::size_t> order;      // frames[order[0]] is stored first; empty: as given
  std::optional<std::int64_t> number_of_frames;  // NumberOfFrames written instead of the frame count
  std::optional<double> dose_grid_scaling;       // (3004,000E)
  std::size_t drop_last_per_frame = 0;  // fewer per-frame entries: functional group items, or grid offsets
};

// A sequence whose items hold `items` (each an encoded data set), of defined
// or undefined length throughout.
inline void put_sequence(DicomEncoder& d, std::uint16_t group, std::uint16_t element, const std::vector<Bytes>& items,
                         bool defined) {
  if (!defined) {
    d.begin_sequence(group, element);
    for (const Bytes& item : items) {
      d.begin_item();
      d.bytes.insert(d.bytes.end(), item.begin(), item.end());
      d.end_item();
    }
    d.end_sequence();
    return;
  }
  DicomEncoder content(d.explicit_vr(), d.big_endian());
  for (const Bytes& item : items) content.item(item);
  d.raw(group, element, "SQ", content.bytes);
}

// One file holding `frames` (the layout, type, series and transfer syntax
// of frames[0]; each frame's position, rescale and values).
inline Bytes encode_multi_frame(const std::vector<TestSlice>& frames, const MultiFrameOptions& o = {}) {
  const TestSlice& f0 = frames.front();
  std::vector<std::size_t> order = o.order;
  if (order.empty())
    for (std::size_t k = 0; k < frames.size(); ++k) order.push_back(k);
  DicomEncoder d = DicomEncoder::for_syntax(f0.transfer_syntax);
  auto encoder = [&] { return DicomEncoder(d.explicit_vr(), d.big_endian()); };
  auto one = [&](DicomEncoder& e, std::uint16_t group, std::uint16_t element, const DicomEncoder& inner) {
    put_sequence(e, group, element, {inner.bytes}, o.defined_lengths);
  };
  const bool enhanced = o.geometry == FrameGeometry::enhanced;
  d.text(0x0008, 0x0016, "UI", enhanced ? "1.2.840.10008.5.1.4.1.1.4.1" : "1.2.840.10008.5.1.4.1.1.481.2");
  d.text(0x0008, 0x0018, "UI", "1.2.3.4.5.6");  // SOPInstanceUID, as the meta information's
  d.text(0x0008, 0x0060, "CS", o.geometry == FrameGeometry::grid_offsets ? "RTDOSE" : f0.modality);
  if (!enhanced && f0.slice_thickness) d.ds<1>(0x0018, 0x0050, {*f0.slice_thickness});
  if (o.geometry == FrameGeometry::stacked && f0.spacing_between_slices)
    d.ds<1>(0x0018, 0x0088, {*f0.spacing_between_slices});
  d.text(0x0020, 0x000E, "UI", f0.series_uid);
  d.text(0x0020, 0x0013, "IS", "1");
  const TestSlice& first_stored = frames[order.front()];
  if (!enhanced && first_stored.position) d.ds<3>(0x0020, 0x0032, *first_stored.position);
  if (!enhanced && f0.orientation) d.ds<6>(0x0020, 0x0037, *f0.orientation);
  d.us(0x0028, 0x0002, f0.samples_per_pixel);
  d.text(0x0028, 0x0004, "CS", f0.photometric);
  d.text(0x0028, 0x0008, "IS", std::to_string(o.number_of_frames.value_or(std::int64_t(frames.size()))));
  d.us(0x0028, 0x0010, f0.rows);
  d.us(0x0028, 0x0011, f0.columns);
  if (!enhanced && f0.pixel_spacing) d.ds<2>(0x0028, 0x0030, *f0.pixel_spacing);
  d.us(0x0028, 0x0100, f0.bits_allocated);
  d.us(0x0028, 0x0101, f0.bits_stored);
  d.us(0x0028, 0x0102, f0.high_bit);
  d.us(0x0028, 0x0103, f0.pixel_representation);
  if (!enhanced && f0.rescale_intercept) d.ds<1>(0x0028, 0x1052, {*f0.rescale_intercept});
  if (!enhanced && f0.rescale_slope) d.ds<1>(0x0028, 0x1053, {*f0.rescale_slope});
  if (o.geometry == FrameGeometry::grid_offsets) {
    std::string offsets;
    for (std::size_t n = 0; n + o.drop_last_per_frame < order.size(); ++n) {
      const auto& p = *frames[order[n]].position;
      const auto& q = *first_stored.position;
      // The offset along the normal: the frames lie on it, so the distance is the signed length.
      const auto& r = *f0.orientation;
      const double normal[3] = {r[1] * r[5] - r[2] * r[4], r[2] * r[3] - r[0] * r[5], r[0] * r[4] - r[1] * r[3]};
      const double along = (p[0] - q[0]) * normal[0] + (p[1] - q[1]) * normal[1] + (p[2] - q[2]) * normal[2];
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", along);
      offsets += (offsets.empty() ? "" : "\\") + std::string(buf);
    }
    d.text(0x3004, 0x000C, "DS", offsets);
  }
  if (o.dose_grid_scaling) d.ds<1>(0x3004, 0x000E, {*o.dose_grid_scaling});
  if (enhanced) {
    // Shared: Plane Orientation (0020,9116) and Pixel Measures (0028,9110).
    DicomEncoder shared = encoder();
    if (f0.orientation) {
      DicomEncoder orientation = encoder();
      orientation.ds<6>(0x0020, 0x0037, *f0.orientation);
      one(shared, 0x0020, 0x9116, orientation);
    }
    DicomEncoder measures = encoder();
    if (f0.slice_thickness) measures.ds<1>(0x0018, 0x0050, {*f0.slice_thickness});
    if (f0.pixel_spacing) measures.ds<2>(0x0028, 0x0030, *f0.pixel_spacing);
    one(shared, 0x0028, 0x9110, measures);
    one(d, 0x5200, 0x9229, shared);
    // Per frame: Frame Content (0020,9111, skipped by readers of geometry),
    // Plane Position (0020,9113), Pixel Value Transformation (0028,9145).
    std::vector<Bytes> items;
    for (std::size_t n = 0; n + o.drop_last_per_frame < order.size(); ++n) {
      const TestSlice& f = frames[order[n]];
      DicomEncoder item = encoder();
      DicomEncoder content = encoder();
      content.ds<3>(0x0020, 0x0032, {999.0, 999.0, 999.0});  // a decoy outside Plane Position
      one(item, 0x0020, 0x9111, content);
      if (f.position) {
        DicomEncoder position = encoder();
        position.ds<3>(0x0020, 0x0032, *f.position);
        one(item, 0x0020, 0x9113, position);
      }
      if (f.rescale_slope || f.rescale_intercept) {
        DicomEncoder rescale = encoder();
        if (f.rescale_intercept) rescale.ds<1>(0x0028, 0x1052, {*f.rescale_intercept});
        if (f.rescale_slope) rescale.ds<1>(0x0028, 0x1053, {*f.rescale_slope});
        one(item, 0x0028, 0x9145, rescale);
      }
      items.push_back(item.bytes);
    }
    put_sequence(d, 0x5200, 0x9230, items, o.defined_lengths);
  }
  Bytes pixels;
  for (std::size_t k : order) {
    const Bytes frame = encode_samples(frames[k], d.big_endian());
    pixels.insert(pixels.end(), frame.begin(), frame.end());
  }
  if (pixels.size() % 2) pixels.push_back(0);
  d.raw(0x7FE0, 0x0010, f0.bits_allocated == 8 ? "OB" : "OW", pixels);
  return part10_file(f0.transfer_syntax, d.bytes);
}

}  // namespace isomesh::test
