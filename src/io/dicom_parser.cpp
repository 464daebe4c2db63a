// DICOM Part 10 parser: an own walk over the data elements (PS3.5 chapter 7),
// reading the tags of an image slice and skipping everything else.
#include "dicom_parser.h"

#include "isomesh/volume/float_sample.h"
#include "header_checks.h"

#include "isomesh/core/error.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace isomesh::detail {
namespace {

constexpr std::size_t kPreamble = 128;
constexpr std::size_t kMagicEnd = kPreamble + 4;
constexpr std::uint32_t kUndefinedLength = 0xFFFFFFFFu;
// Sequences nest a few levels in real files; the bound keeps the walk's
// recursion (one level per nested sequence) safe on hostile input.
constexpr int kMaxSequenceDepth = 32;
// Frames of one file read at most (enhanced CT and MR hold hundreds to a few
// thousand; the bound keeps frames x frame bytes far from overflow).
constexpr std::int64_t kMaxFrames = std::int64_t(1) << 20;

constexpr std::uint32_t tag(std::uint16_t group, std::uint16_t element) {
  return (std::uint32_t(group) << 16) | element;
}
constexpr std::uint32_t kItem = tag(0xFFFE, 0xE000);
constexpr std::uint32_t kItemDelimitation = tag(0xFFFE, 0xE00D);
constexpr std::uint32_t kSequenceDelimitation = tag(0xFFFE, 0xE0DD);
constexpr std::uint32_t kTransferSyntax = tag(0x0002, 0x0010);
constexpr std::uint32_t kPixelData = tag(0x7FE0, 0x0010);

const char kImplicitLittle[] = "1.2.840.10008.1.2";
const char kExplicitLittle[] = "1.2.840.10008.1.2.1";
const char kExplicitBig[] = "1.2.840.10008.1.2.2";
const char kDeflated[] = "1.2.840.10008.1.2.1.99";

// JPEG (all processes), JPEG-LS, JPEG 2000, MPEG and RLE: encapsulated
// pixel data in an explicit VR little-endian data set (PS3.5 A.4).
bool is_encapsulated(const std::string& uid) {
  return uid.rfind("1.2.840.10008.1.2.4.", 0) == 0 || uid == "1.2.840.10008.1.2.5";
}

std::string tag_text(std::uint32_t t) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "(%04X,%04X)", unsigned(t >> 16), unsigned(t & 0xFFFF));
  return buf;
}

struct Encoding {
  bool explicit_vr = true;
  bool big_endian = false;
};

// Explicit VRs whose length is 4 bytes after 2 reserved ones (PS3.5 7.1.2).
bool long_length_vr(char a, char b) {
  static const char* const kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
  for (const char* v : kLong)
    if (v[0] == a && v[1] == b) return true;
  return false;
}

struct Element {
  std::uint32_t tag = 0;
  char vr[2] = {0, 0};  // zero for implicit VR and for item tags
  std::uint32_t length = 0;
  std::size_t offset = 0;  // of the element's start
  std::size_t value = 0;   // of its value
  bool vr_is(const char* v) const { return vr[0] == v[0] && vr[1] == v[1]; }
};

class Walker {
 public:
  Walker(const std::uint8_t* data, std::size_t size, const std::string& source)
      : data_(data), size_(size), source_(source) {}

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(source_ + ": " + problem); }
  const std::string& source() const { return source_; }

  std::size_t pos() const { return pos_; }
  void seek(std::size_t p) { pos_ = p; }
  std::size_t left() const { return size_ - pos_; }
  bool at_end() const { return pos_ >= size_; }

  std::uint16_t u16(std::size_t at, bool big) const {
    const std::uint8_t* p = data_ + at;
    return big ? std::uint16_t((p[0] << 8) | p[1]) : std::uint16_t(p[0] | (p[1] << 8));
  }
  std::uint32_t u32(std::size_t at, bool big) const {
    const std::uint8_t* p = data_ + at;
    return big ? (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3]
               : std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
                     (std::uint32_t(p[3]) << 24);
  }

  // Group and element of the tag at the cursor, without moving (needs 4 bytes).
  std::uint32_t peek_tag(Encoding enc) const {
    return tag(u16(pos_, enc.big_endian), u16(pos_ + 2, enc.big_endian));
  }

  // Reads one element header at the cursor and moves past it (not past the value).
  Element header(Encoding enc) {
    Element e;
    e.offset = pos_;
    if (left() < 8) fail("truncated: element header at byte " + std::to_string(pos_) + " cut off by the end of the file");
    e.tag = peek_tag(enc);
    const bool item_tag = (e.tag >> 16) == 0xFFFE;  // items and delimiters have no VR
    if (!enc.explicit_vr || item_tag) {
      e.length = u32(pos_ + 4, enc.big_endian);
      pos_ += 8;
    } else {
      const char a = char(data_[pos_ + 4]), b = char(data_[pos_ + 5]);
      if (a < 'A' || a > 'Z' || b < 'A' || b > 'Z')
        fail("element " + tag_text(e.tag) + " at byte " + std::to_string(pos_) + " has no valid value representation");
      e.vr[0] = a;
      e.vr[1] = b;
      if (long_length_vr(a, b)) {
        if (left() < 12) fail("truncated: element header " + tag_text(e.tag) + " cut off by the end of the file");
        e.length = u32(pos_ + 8, enc.big_endian);
        pos_ += 12;
      } else {
        e.length = u16(pos_ + 6, enc.big_endian);
        pos_ += 8;
      }
    }
    e.value = pos_;
    return e;
  }

  // Fails unless the value of defined length lies within the buffer.
  void require_value(const Element& e) const {
    if (e.length > left())
      fail("element " + tag_text(e.tag) + " at byte " + std::to_string(e.offset) + " has length " +
           std::to_string(e.length) + ", more than the " + std::to_string(left()) +
           " bytes left in the file (truncated file?)");
  }

  // Moves past a value of defined length, checked against the bytes left.
  void skip_value(const Element& e) {
    require_value(e);
    pos_ += e.length;
  }

  // Walks a sequence (or encapsulated fragments) of undefined length, whose
  // header the cursor has just passed, to after its delimiter.
  void skip_sequence(Encoding enc, int depth, const Element& owner) {
    if (depth > kMaxSequenceDepth)
      fail("sequences nested more than " + std::to_string(kMaxSequenceDepth) + " deep at byte " +
           std::to_string(owner.offset));
    while (true) {
      if (at_end()) fail("truncated: sequence " + tag_text(owner.tag) + " has no end before the end of the file");
      const Element item = header(enc);
      if (item.tag == kSequenceDelimitation) return;
      if (item.tag != kItem)
        fail("sequence " + tag_text(owner.tag) + " holds element " + tag_text(item.tag) + " at byte " +
             std::to_string(item.offset) + " where an item was expected");
      if (item.length == kUndefinedLength)
        skip_item(enc, depth, item);
      else
        skip_value(item);
    }
  }

  // Walks the data set of an item of undefined length to after its delimiter.
  void skip_item(Encoding enc, int depth, const Element& owner) {
    while (true) {
      if (at_end()) fail("truncated: item at byte " + std::to_string(owner.offset) + " has no end before the end of the file");
      const Element e = header(enc);
      if (e.tag == kItemDelimitation) return;
      if (e.tag == kItem || e.tag == kSequenceDelimitation)
        fail("misplaced item tag " + tag_text(e.tag) + " at byte " + std::to_string(e.offset));
      skip_element_value(enc, depth, e);
    }
  }

  // Moves past the value of any element: by its length, or by walking it.
  void skip_element_value(Encoding enc, int depth, const Element& e) {
    if (e.length != kUndefinedLength) return skip_value(e);
    // Undefined length: a sequence (SQ, or any element in implicit VR), UN
    // holding an implicit-VR little-endian sequence (PS3.5 6.2.2), or
    // encapsulated fragments (OB/OW), which are items too.
    if (enc.explicit_vr && !(e.vr_is("SQ") || e.vr_is("UN") || e.vr_is("OB") || e.vr_is("OW")))
      fail("element " + tag_text(e.tag) + " at byte " + std::to_string(e.offset) + " has undefined length with VR " +
           std::string(e.vr, 2));
    const Encoding inner = (enc.explicit_vr && e.vr_is("UN")) ? Encoding{false, false} : enc;
    skip_sequence(inner, depth + 1, e);
  }

  // Walks the items of a sequence whose header the cursor has just passed
  // (sequence and items of defined or undefined length), calling begin() at
  // each item and element(e, encoding, depth) for each element of the
  // item's data set with the cursor at e's value; element() moves past it.
  template <class Begin, class OnElement>
  void walk_sequence(Encoding enc, int depth, const Element& seq, Begin&& begin, OnElement&& element) {
    if (depth > kMaxSequenceDepth)
      fail("sequences nested more than " + std::to_string(kMaxSequenceDepth) + " deep at byte " + std::to_string(seq.offset));
    if (enc.explicit_vr && !(seq.vr_is("SQ") || seq.vr_is("UN")))
      fail("element " + tag_text(seq.tag) + " at byte " + std::to_string(seq.offset) + " has VR " + std::string(seq.vr, 2) +
           ", not a sequence (SQ)");
    const Encoding inner = (enc.explicit_vr && seq.vr_is("UN")) ? Encoding{false, false} : enc;
    const bool defined = seq.length != kUndefinedLength;
    if (defined) require_value(seq);
    const std::size_t end = defined ? seq.value + seq.length : size_;
    auto overrun = [&](const char* what, std::size_t start) {
      fail(std::string(what) + " at byte " + std::to_string(start) + " runs past the end of sequence " + tag_text(seq.tag));
    };
    while (true) {
      if (defined && pos_ >= end) {
        if (pos_ > end) overrun("an element", seq.offset);
        return;
      }
      if (at_end()) fail("truncated: sequence " + tag_text(seq.tag) + " has no end before the end of the file");
      const Element item = header(inner);
      if (!defined && item.tag == kSequenceDelimitation) return;
      if (item.tag != kItem)
        fail("sequence " + tag_text(seq.tag) + " holds element " + tag_text(item.tag) + " at byte " +
             std::to_string(item.offset) + " where an item was expected");
      const bool item_defined = item.length != kUndefinedLength;
      if (item_defined) {
        require_value(item);
        if (item.value + item.length > end) overrun("an item", item.offset);
      }
      const std::size_t item_end = item_defined ? item.value + item.length : end;
      begin();
      while (true) {
        if (item_defined && pos_ >= item_end) {
          if (pos_ > item_end) overrun("an element of the item", item.offset);
          break;
        }
        if (at_end()) fail("truncated: item at byte " + std::to_string(item.offset) + " has no end before the end of the file");
        const Element e = header(inner);
        if (!item_defined && e.tag == kItemDelimitation) break;
        if ((e.tag >> 16) == 0xFFFE) fail("misplaced item tag " + tag_text(e.tag) + " at byte " + std::to_string(e.offset));
        element(e, inner, depth + 1);
      }
    }
  }

  std::string_view text(const Element& e) const {
    return std::string_view(reinterpret_cast<const char*>(data_ + e.value), e.length);
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const std::string& source_;
};

// A string value without the padding DICOM adds (spaces, a NUL for UIDs).
std::string trimmed(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.remove_suffix(1);
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return std::string(s);
}

// What a value shows in a message: printable and short.
std::string shown(std::string_view s) {
  std::string out = "'";
  for (char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
  if (s.size() > 40) out += "...";
  return out + "'";
}

std::optional<double> to_double(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\0')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> to_integer(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\0')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

bool blank(std::string_view s) {
  for (char c : s)
    if (c != ' ' && c != '\0') return false;
  return true;
}

// N decimal strings separated by backslashes; empty value: absent.
template <std::size_t N>
std::optional<std::array<double, N>> decimals(const Walker& w, const Element& e, const char* name) {
  const std::string_view s = w.text(e);
  if (blank(s)) return std::nullopt;
  std::array<double, N> out{};
  std::size_t start = 0;
  for (std::size_t n = 0; n < N; ++n) {
    const std::size_t stop = n + 1 < N ? s.find('\\', start) : s.size();
    const auto v = stop == std::string_view::npos ? std::nullopt : to_double(s.substr(start, stop - start));
    if (!v)
      w.fail(std::string(name) + " " + tag_text(e.tag) + " is " + shown(s) + ", not " + std::to_string(N) +
             (N == 1 ? " number" : " numbers"));
    out[n] = *v;
    start = stop + 1;
  }
  return out;
}

std::optional<double> decimal(const Walker& w, const Element& e, const char* name) {
  const auto v = decimals<1>(w, e, name);
  if (!v) return std::nullopt;
  return (*v)[0];
}

std::optional<std::int64_t> integer_string(const Walker& w, const Element& e, const char* name) {
  const std::string_view s = w.text(e);
  if (blank(s)) return std::nullopt;
  // A multi-valued IS keeps its first value.
  const auto v = to_integer(s.substr(0, s.find('\\')));
  if (!v) w.fail(std::string(name) + " " + tag_text(e.tag) + " is " + shown(s) + ", not an integer");
  return v;
}

std::uint16_t binary_u16(const Walker& w, const Element& e, Encoding enc, const char* name) {
  if (e.length < 2)
    w.fail(std::string(name) + " " + tag_text(e.tag) + " has length " + std::to_string(e.length) + ", not 2");
  return w.u16(e.value, enc.big_endian);
}

// Every decimal of a multi-valued DS (at most one per two bytes of value).
std::vector<double> decimal_list(const Walker& w, const Element& e, const char* name) {
  const std::string_view s = w.text(e);
  std::vector<double> out;
  if (blank(s)) return out;
  for (std::size_t start = 0;;) {
    const std::size_t stop = s.find('\\', start);
    const auto v = to_double(s.substr(start, stop == std::string_view::npos ? std::string_view::npos : stop - start));
    if (!v) w.fail(std::string(name) + " " + tag_text(e.tag) + " is " + shown(s) + ", not numbers");
    out.push_back(*v);
    if (stop == std::string_view::npos) return out;
    start = stop + 1;
  }
}

constexpr std::uint32_t kSharedGroups = tag(0x5200, 0x9229);
constexpr std::uint32_t kPerFrameGroups = tag(0x5200, 0x9230);

// The functional group sequences whose values isomesh takes.
bool is_taken_group(std::uint32_t t) {
  return t == tag(0x0020, 0x9113) || t == tag(0x0020, 0x9116) || t == tag(0x0028, 0x9110) || t == tag(0x0028, 0x9145);
}

// An element inside a taken functional group's item.
void take_group_value(Walker& w, const Element& e, Encoding enc, int depth, DicomFrameGroups& g) {
  if (e.length == kUndefinedLength) return w.skip_element_value(enc, depth, e);
  w.require_value(e);
  switch (e.tag) {
    case tag(0x0020, 0x0032): g.position = decimals<3>(w, e, "ImagePositionPatient"); break;
    case tag(0x0020, 0x0037): g.orientation = decimals<6>(w, e, "ImageOrientationPatient"); break;
    case tag(0x0028, 0x0030): g.pixel_spacing = decimals<2>(w, e, "PixelSpacing"); break;
    case tag(0x0018, 0x0050): g.slice_thickness = decimal(w, e, "SliceThickness"); break;
    case tag(0x0018, 0x0088): g.spacing_between_slices = decimal(w, e, "SpacingBetweenSlices"); break;
    case tag(0x0028, 0x1052): g.rescale_intercept = decimal(w, e, "RescaleIntercept"); break;
    case tag(0x0028, 0x1053): g.rescale_slope = decimal(w, e, "RescaleSlope"); break;
    default: break;
  }
  w.skip_value(e);
}

// One item of a functional groups sequence: the taken groups are walked,
// every other element skipped.
void take_groups_element(Walker& w, const Element& e, Encoding enc, int depth, DicomFrameGroups& g) {
  if (!is_taken_group(e.tag)) return w.skip_element_value(enc, depth, e);
  w.walk_sequence(enc, depth, e, [] {}, [&](const Element& v, Encoding inner, int d) { take_group_value(w, v, inner, d, g); });
}

// (5200,9229) or (5200,9230), whose header the cursor has just passed.
void take_functional_groups(Walker& w, const Element& seq, Encoding enc, DicomSlice& s) {
  const bool per_frame = seq.tag == kPerFrameGroups;
  DicomFrameGroups* current = &s.shared_groups;
  std::size_t items = 0;
  w.walk_sequence(
      enc, 1, seq,
      [&] {
        ++items;
        if (!per_frame) {
          if (items > 1) w.fail("SharedFunctionalGroupsSequence (5200,9229) holds more than one item");
          return;
        }
        // NumberOfFrames (0028,0008) precedes the groups: it bounds the items kept.
        if (items > std::size_t(s.number_of_frames))
          w.fail("PerFrameFunctionalGroupsSequence (5200,9230) holds more items than the " +
                 std::to_string(s.number_of_frames) + " frames NumberOfFrames (0028,0008) gives");
        current = &s.per_frame_groups.emplace_back();
      },
      [&](const Element& e, Encoding inner, int depth) { take_groups_element(w, e, inner, depth, *current); });
}

// Records the value of an element the slice needs (the caller has checked
// that the value lies in the buffer).
void take(const Walker& w, const Element& e, Encoding enc, DicomSlice& s) {
  switch (e.tag) {
    case tag(0x0008, 0x0016): s.sop_class_uid = trimmed(w.text(e)); break;
    case tag(0x0008, 0x0060): s.modality = trimmed(w.text(e)); break;
    case tag(0x0018, 0x0050): s.slice_thickness = decimal(w, e, "SliceThickness"); break;
    case tag(0x0018, 0x0088): s.spacing_between_slices = decimal(w, e, "SpacingBetweenSlices"); break;
    case tag(0x0018, 0x1164): s.imager_pixel_spacing = decimals<2>(w, e, "ImagerPixelSpacing"); break;
    case tag(0x0020, 0x000E): s.series_uid = trimmed(w.text(e)); break;
    case tag(0x0020, 0x0013): s.instance_number = integer_string(w, e, "InstanceNumber"); break;
    case tag(0x0020, 0x0032): s.position = decimals<3>(w, e, "ImagePositionPatient"); break;
    case tag(0x0020, 0x0037): s.orientation = decimals<6>(w, e, "ImageOrientationPatient"); break;
    case tag(0x0028, 0x0002): s.samples_per_pixel = binary_u16(w, e, enc, "SamplesPerPixel"); break;
    case tag(0x0028, 0x0004): s.photometric = trimmed(w.text(e)); break;
    case tag(0x0028, 0x0008): {
      const auto frames = integer_string(w, e, "NumberOfFrames");
      if (frames) s.number_of_frames = *frames;
      if (s.number_of_frames < 1)
        w.fail("number of frames is " + std::to_string(s.number_of_frames) + " (NumberOfFrames (0028,0008) must be positive)");
      break;
    }
    case tag(0x0028, 0x0010): s.rows = binary_u16(w, e, enc, "Rows"); break;
    case tag(0x0028, 0x0011): s.columns = binary_u16(w, e, enc, "Columns"); break;
    case tag(0x0028, 0x0030): s.pixel_spacing = decimals<2>(w, e, "PixelSpacing"); break;
    case tag(0x0028, 0x0100): s.bits_allocated = binary_u16(w, e, enc, "BitsAllocated"); break;
    case tag(0x0028, 0x0101):
      s.bits_stored = binary_u16(w, e, enc, "BitsStored");
      s.bits_stored_given = true;
      break;
    case tag(0x0028, 0x0102): s.high_bit = binary_u16(w, e, enc, "HighBit"); break;
    case tag(0x0028, 0x0103): s.pixel_representation = binary_u16(w, e, enc, "PixelRepresentation"); break;
    case tag(0x0028, 0x1052): s.rescale_intercept = decimal(w, e, "RescaleIntercept"); break;
    case tag(0x0028, 0x1053): s.rescale_slope = decimal(w, e, "RescaleSlope"); break;
    case tag(0x3004, 0x000C): s.grid_frame_offsets = decimal_list(w, e, "GridFrameOffsetVector"); break;
    case tag(0x3004, 0x000E): s.dose_grid_scaling = decimal(w, e, "DoseGridScaling"); break;
    default: break;
  }
}

// What decoding needs, checked once the whole header is read.
void check_image(const Walker& w, DicomSlice& s) {
  if (s.samples_per_pixel != 1)
    w.fail("samples per pixel is " + std::to_string(s.samples_per_pixel) +
           "; only single-sample (grey-scale) images are supported");
  if (s.photometric == "PALETTE COLOR" || s.photometric.rfind("RGB", 0) == 0 || s.photometric.rfind("YBR", 0) == 0)
    w.fail("photometric interpretation " + s.photometric + " is not supported (grey-scale MONOCHROME1/2 only)");
  if (s.rows == 0 || s.columns == 0)
    w.fail("image size " + std::to_string(s.rows) + " rows x " + std::to_string(s.columns) +
           " columns (Rows (0028,0010) and Columns (0028,0011) must be positive)");
  if (s.bits_allocated != 8 && s.bits_allocated != 16 && s.bits_allocated != 32)
    w.fail("bits allocated is " + std::to_string(s.bits_allocated) + "; only 8, 16 or 32 are supported");
  if (s.bits_stored_given && s.bits_stored == 0)
    w.fail("bits stored is 0 (BitsStored (0028,0101) must be 1 to the " + std::to_string(s.bits_allocated) + " bits allocated)");
  if (!s.bits_stored_given) s.bits_stored = s.bits_allocated;
  if (s.bits_stored > s.bits_allocated)
    w.fail("bits stored " + std::to_string(s.bits_stored) + " exceeds bits allocated " +
           std::to_string(s.bits_allocated));
  const unsigned high = s.high_bit ? *s.high_bit : unsigned(s.bits_stored - 1);
  if (high >= s.bits_allocated || high + 1 < s.bits_stored)
    w.fail("high bit " + std::to_string(high) + " does not fit " + std::to_string(s.bits_stored) + " stored bits in " +
           std::to_string(s.bits_allocated) + " allocated");
  s.high_bit = std::uint16_t(high);
  if (s.pixel_representation > 1)
    w.fail("pixel representation is " + std::to_string(s.pixel_representation) + " (0 unsigned or 1 signed)");
  if (s.number_of_frames > kMaxFrames)
    w.fail("number of frames is " + std::to_string(s.number_of_frames) + ", more than the " + std::to_string(kMaxFrames) +
           " read");
  // Encapsulated samples are checked once decoded.
  if (!s.pixel_encapsulated) check_pixel_length(s, w.source());
  if (!s.per_frame_groups.empty() && s.per_frame_groups.size() != std::size_t(s.number_of_frames))
    w.fail("PerFrameFunctionalGroupsSequence (5200,9230) holds " + std::to_string(s.per_frame_groups.size()) +
           " items for " + std::to_string(s.number_of_frames) + " frames");
  if (!s.grid_frame_offsets.empty() && s.grid_frame_offsets.size() != std::size_t(s.number_of_frames))
    w.fail("GridFrameOffsetVector (3004,000C) holds " + std::to_string(s.grid_frame_offsets.size()) + " offsets for " +
           std::to_string(s.number_of_frames) + " frames");
}

}  // namespace

void check_pixel_length(const DicomSlice& s, const std::string& source) {
  // Exactly the frames (values have even lengths: an odd total has a pad
  // byte): more bytes mean Rows, Columns, BitsAllocated or NumberOfFrames
  // are wrong, and decoding would shear the image.
  const std::string frames_text =
      s.number_of_frames == 1 ? std::string() : std::to_string(s.number_of_frames) + " frames of ";
  if (std::uint64_t(s.number_of_frames) > s.pixel_length / s.frame_bytes() + 1)
    throw InputError(source + ": " + "pixel data holds " + std::to_string(s.pixel_length) + " bytes, too few for " + frames_text +
           std::to_string(s.rows) + " x " + std::to_string(s.columns) + " samples of " + std::to_string(s.bits_allocated) +
           " bits");
  const std::size_t needed = s.pixel_bytes_needed();
  require_exact_size(s.pixel_length, needed + (needed & 1), source,
                     "pixel data holds " + std::to_string(s.pixel_length) + " bytes; " + frames_text +
                         std::to_string(s.rows) + " x " + std::to_string(s.columns) + " samples of " +
                         std::to_string(s.bits_allocated) + " bits need " + std::to_string(needed) +
                         (needed & 1 ? " and a pad byte" : ""));
}

bool has_dicom_magic(const std::uint8_t* data, std::size_t size) {
  return size >= kMagicEnd && std::memcmp(data + kPreamble, "DICM", 4) == 0;
}

std::string transfer_syntax_name(const std::string& uid) {
  struct Name {
    const char* uid;
    const char* name;
  };
  static const Name kNames[] = {
      {kImplicitLittle, "Implicit VR Little Endian"},
      {kExplicitLittle, "Explicit VR Little Endian"},
      {kExplicitBig, "Explicit VR Big Endian"},
      {"1.2.840.10008.1.2.1.99", "Deflated Explicit VR Little Endian"},
      {"1.2.840.10008.1.2.4.50", "JPEG Baseline (Process 1)"},
      {"1.2.840.10008.1.2.4.51", "JPEG Extended (Process 2 & 4)"},
      {"1.2.840.10008.1.2.4.57", "JPEG Lossless (Process 14)"},
      {"1.2.840.10008.1.2.4.70", "JPEG Lossless (Process 14, Selection Value 1)"},
      {"1.2.840.10008.1.2.4.80", "JPEG-LS Lossless"},
      {"1.2.840.10008.1.2.4.81", "JPEG-LS Near-Lossless"},
      {"1.2.840.10008.1.2.4.90", "JPEG 2000 (Lossless Only)"},
      {"1.2.840.10008.1.2.4.91", "JPEG 2000"},
      {"1.2.840.10008.1.2.4.201", "High-Throughput JPEG 2000 (Lossless Only)"},
      {"1.2.840.10008.1.2.4.203", "High-Throughput JPEG 2000"},
      {"1.2.840.10008.1.2.4.100", "MPEG2 Main Profile"},
      {"1.2.840.10008.1.2.4.102", "MPEG-4 AVC/H.264"},
      {"1.2.840.10008.1.2.5", "RLE Lossless"},
  };
  for (const Name& n : kNames)
    if (uid == n.uid) return n.name;
  return uid;
}

namespace {

// The magic and the file meta information (explicit VR little endian, group
// 0002), leaving the walker at the data set: the transfer syntax's UID.
std::string read_file_meta(Walker& w, const std::uint8_t* data, std::size_t size) {
  if (!has_dicom_magic(data, size))
    w.fail(size < kMagicEnd ? "truncated: " + std::to_string(size) + " bytes, too short for a DICOM file"
                            : std::string("not a DICOM file (no DICM after the 128-byte preamble)"));
  w.seek(kMagicEnd);
  const Encoding meta{true, false};
  std::optional<std::string> syntax;
  while (!w.at_end()) {
    if (w.left() >= 4 && (w.peek_tag(meta) >> 16) != 0x0002) break;
    const Element e = w.header(meta);  // fails if cut off
    if (e.length == kUndefinedLength) w.fail("file meta element " + tag_text(e.tag) + " has undefined length");
    w.require_value(e);
    if (e.tag == kTransferSyntax) syntax = trimmed(w.text(e));
    w.skip_value(e);
  }
  if (!syntax) w.fail("the file meta information has no transfer syntax (0002,0010)");
  return *syntax;
}

}  // namespace

std::string dicom_transfer_syntax(const std::uint8_t* data, std::size_t size, const std::string& source) {
  Walker w(data, size, source);
  return read_file_meta(w, data, size);
}

std::size_t dicom_data_set_offset(const std::uint8_t* data, std::size_t size, const std::string& source) {
  Walker w(data, size, source);
  (void)read_file_meta(w, data, size);
  return w.pos();
}

bool is_uncompressed_syntax(const std::string& uid) {
  return uid == kImplicitLittle || uid == kExplicitLittle || uid == kExplicitBig;
}

DicomSlice parse_dicom(const std::uint8_t* data, std::size_t size, const std::string& source) {
  Walker w(data, size, source);
  DicomSlice s;
  s.transfer_syntax = read_file_meta(w, data, size);

  Encoding enc;
  if (s.transfer_syntax == kImplicitLittle) {
    enc = {false, false};
  } else if (s.transfer_syntax == kExplicitLittle) {
    enc = {true, false};
  } else if (s.transfer_syntax == kExplicitBig) {
    enc = {true, true};
  } else if (s.transfer_syntax == kDeflated || is_encapsulated(s.transfer_syntax)) {
    // Deflated: the caller has inflated the data set (dicom_deflate.h).
    enc = {true, false};
  } else {
    const std::string name = transfer_syntax_name(s.transfer_syntax);
    w.fail("unsupported transfer syntax " + (name == s.transfer_syntax ? shown(name) : name + " (" + s.transfer_syntax + ")") +
           "; only the uncompressed syntaxes (implicit VR little endian, explicit VR little and big endian), deflate and "
           "the encapsulated (compressed) ones are read");
  }
  const bool encapsulated = is_encapsulated(s.transfer_syntax);
  s.explicit_vr = enc.explicit_vr;
  s.big_endian = enc.big_endian;

  // The data set, to the pixel data.
  while (!w.at_end()) {
    const Element e = w.header(enc);
    if ((e.tag >> 16) == 0xFFFE)
      w.fail("item tag " + tag_text(e.tag) + " at byte " + std::to_string(e.offset) + " outside a sequence");
    if (e.tag == kSharedGroups || e.tag == kPerFrameGroups) {
      take_functional_groups(w, e, enc, s);
      continue;
    }
    if (e.length == kUndefinedLength) {
      if (e.tag == kPixelData && encapsulated) {
        // Fragments for GDCM to decode (dicom_decompression.h).
        s.has_pixel_data = true;
        s.pixel_encapsulated = true;
        s.pixel_offset = e.value;
        s.pixel_length = 0;
        break;
      }
      if (e.tag == kPixelData)
        w.fail("pixel data is encapsulated (compressed) although the transfer syntax " +
               transfer_syntax_name(s.transfer_syntax) + " is uncompressed");
      w.skip_element_value(enc, 0, e);
      continue;
    }
    w.require_value(e);
    if (e.tag == kPixelData && encapsulated)
      w.fail("pixel data is not encapsulated although the transfer syntax " + transfer_syntax_name(s.transfer_syntax) +
             " is a compressed one");
    if (e.tag == kPixelData) {
      s.has_pixel_data = true;
      s.pixel_offset = e.value;
      s.pixel_length = e.length;
      // Eight-bit samples in big-endian OW are byte-swapped within each word;
      // record that by flagging the VR (OB is a plain byte stream).
      s.pixel_words = enc.big_endian && !e.vr_is("OB");
      break;
    }
    take(w, e, enc, s);
    w.skip_value(e);
  }
  if (s.has_pixel_data) check_image(w, s);
  return s;
}

namespace {

// Calls out(n, stored) for every pixel n of the slice, stored the pixel's
// BitsStored bits, sign-extended for pixel representation 1.
template <class Out>
void for_each_stored(const DicomSlice& s, const std::uint8_t* data, std::size_t size, const std::string& source, Out&& out) {
  if (!s.has_pixel_data || s.pixel_offset > size || size - s.pixel_offset < s.pixel_bytes_needed() ||
      (s.bits_allocated != 8 && s.bits_allocated != 16 && s.bits_allocated != 32) || s.bits_stored == 0 ||
      s.bits_stored > s.bits_allocated || !s.high_bit || *s.high_bit >= s.bits_allocated ||
      *s.high_bit + 1 < s.bits_stored)
    throw InputError(source + ": no decodable pixel data");
  const std::uint8_t* p = data + s.pixel_offset;
  const std::size_t count = std::size_t(s.rows) * std::size_t(s.columns);
  const unsigned shift = unsigned(*s.high_bit + 1 - s.bits_stored);
  const std::uint64_t mask = (std::uint64_t(1) << s.bits_stored) - 1;
  const std::uint64_t sign = std::uint64_t(1) << (s.bits_stored - 1);
  const bool is_signed = s.pixel_representation == 1;
  const std::size_t bytes = s.bits_allocated / 8u;
  for (std::size_t n = 0; n < count; ++n) {
    std::uint64_t raw = 0;
    if (bytes == 1) {
      raw = p[s.pixel_words ? (n ^ 1u) : n];
    } else {
      const std::uint8_t* q = p + n * bytes;
      for (std::size_t b = 0; b < bytes; ++b) raw |= std::uint64_t(q[s.big_endian ? bytes - 1 - b : b]) << (8 * b);
    }
    const std::uint64_t bits = (raw >> shift) & mask;
    out(n, is_signed && (bits & sign) ? std::int64_t(bits) - std::int64_t(mask) - 1 : std::int64_t(bits));
  }
}

template <typename T>
void decode_stored(const DicomSlice& s, const std::uint8_t* data, std::size_t size, T* out, const std::string& source) {
  for_each_stored(s, data, size, source, [out](std::size_t n, std::int64_t stored) { out[n] = T(stored); });
}

}  // namespace

void decode_dicom_pixels(const DicomSlice& s, const std::uint8_t* data, std::size_t size, float* out,
                         const std::string& source) {
  const double slope = s.rescale_slope.value_or(1.0);
  const double intercept = s.rescale_intercept.value_or(0.0);
  for_each_stored(s, data, size, source,
                  [&](std::size_t n, std::int64_t stored) { out[n] = to_float_sample(slope * double(stored) + intercept); });
}

StoredType dicom_stored_type(const DicomSlice& s) {
  const bool is_signed = s.pixel_representation == 1;
  if (s.bits_allocated == 8) return is_signed ? StoredType::int8 : StoredType::uint8;
  if (s.bits_allocated == 16) return is_signed ? StoredType::int16 : StoredType::uint16;
  return StoredType::float32;
}

void decode_dicom_stored(const DicomSlice& s, const std::uint8_t* data, std::size_t size, void* out, const std::string& source) {
  switch (dicom_stored_type(s)) {
    case StoredType::uint8: return decode_stored(s, data, size, static_cast<std::uint8_t*>(out), source);
    case StoredType::int8: return decode_stored(s, data, size, static_cast<std::int8_t*>(out), source);
    case StoredType::uint16: return decode_stored(s, data, size, static_cast<std::uint16_t*>(out), source);
    case StoredType::int16: return decode_stored(s, data, size, static_cast<std::int16_t*>(out), source);
    case StoredType::float32: break;
  }
  throw std::logic_error("decode_dicom_stored: " + source + " has no kept type");
}

}  // namespace isomesh::detail
