#pragma once
// Names and colours of the labels of a label map (a segmentation), from the
// files that come with one: a text table (MRIcron's aal.nii.txt, a 3D Slicer
// or FreeSurfer colour table, ITK-SNAP's label description file, or any
// "VALUE NAME" list), MRIcron's binary .lut, or the Segment fields of a 3D
// Slicer .seg.nrrd header. Also what a label needs in a file name, and a
// colour for labels that have none.
//
// Every failure throws InputError with one line: "<path>:<line>: <problem>"
// for a line of a table, "<path>: <problem>" for the file as a whole (cannot
// be read, empty, wrong size, a header field).
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace isomesh {

struct LabelStyle {
  std::string name;  // may be empty (a colour table without names)
  std::optional<std::array<std::uint8_t, 3>> color;

  bool operator==(const LabelStyle&) const = default;
};

using LabelNames = std::map<std::int32_t, LabelStyle>;

// A text table, one label a line: "VALUE NAME [more columns]", fields
// separated by spaces or tabs (CRLF line ends and a UTF-8 byte-order mark are
// fine). Blank lines and lines starting with '#' are skipped, and so is a
// header: a first non-comment line whose first field is not a number.
// A name holding spaces is written in double quotes ("Left Lung").
// Colours: "VALUE NAME R G B [A ...]" with at least three integer columns
// after the name, all in 0..255 (3D Slicer's and FreeSurfer's colour tables);
// anything else after the name is ignored, so AAL's "1 Precentral_L 2001"
// (an atlas code) gives no colour. ITK-SNAP's label files, "VALUE R G B A VIS
// MSH "NAME"" (the quoted name last), take their colour from the three
// columns after the value.
// Errors: a value that is not an integer or beyond int32, a value listed
// twice, a missing name, an unterminated quote; a file that cannot be read,
// holds binary bytes, or lists no label.
LabelNames read_label_names(const std::filesystem::path& file);

// MRIcron's colour table (.lut): exactly 768 bytes, the 256 reds, then the
// 256 greens, then the 256 blues of values 0..255 (so AAL's lut gives the
// left and right halves of each region, values 2k-1 and 2k, one colour).
// With `names` non-empty, sets the colour of the values 0..255 it holds (its
// names decide which labels exist; others are left as they are); with
// `names` empty, adds all 256 values with empty names. Errors: a file that
// cannot be read or is not 768 bytes long.
void read_mricron_lut(const std::filesystem::path& file, LabelNames& names);

// The labels of a 3D Slicer segmentation (.seg.nrrd) from its header's
// key:=value fields: SegmentN_Name, SegmentN_Color ("r g b", each in [0, 1]),
// SegmentN_LabelValue (an integer; when absent, N + 1) and SegmentN_Layer
// (absent or 0: a file whose segments lie in several layers, overlapping,
// is not a label map of one value a voxel). Empty when there are no Segment
// fields. `source` names the file in messages ("<source>: <problem>"):
// a segment in another layer, a value or colour that does not parse, two
// segments of one value.
LabelNames segment_names_from_nrrd(const std::map<std::string, std::string>& fields, const std::string& source);

// The key:=value pairs of a NRRD header (.nrrd or .nhdr), keys and values as
// written (values with NRRD's escapes \n and \\ undone). Reads only the text
// header, up to the blank line that ends it, so it works whatever the data's
// encoding. Errors: no NRRD magic, a header longer than 1 MiB, a file that
// cannot be read.
std::map<std::string, std::string> nrrd_key_values(const std::filesystem::path& file);

// The names that come with a volume without being asked for: for a .nrrd or
// .nhdr whose header has Segment fields, those; else the tables beside it:
// for "dir/aal.nii.gz", names from "dir/aal.nii.txt" or else "dir/aal.txt",
// and colours from "dir/aal.nii.lut" or else "dir/aal.lut". `found` (if
// given) is set to the files used, in that order. Empty if there are none.
// A file found but broken throws its error (the user should hear why the
// names are missing, not get numbers silently).
LabelNames names_beside(const std::filesystem::path& volume, std::vector<std::filesystem::path>* found = nullptr);

// A label's name made safe as a part of a file name: ASCII letters, digits,
// '-', '_' and '.' kept, every run of other bytes (spaces, slashes, UTF-8
// sequences) one '_', '_' at either end and '.' at the start dropped (no
// hidden files, no "..") , at most 64 bytes; "label" if nothing is left.
std::string file_name_part(const std::string& name);

// A colour for a label that has none: a fixed walk round the hue circle by
// the golden angle, with saturation and brightness varied in short cycles,
// so that neighbouring values differ clearly and values 1..256 all differ;
// never near black, white or grey.
std::array<std::uint8_t, 3> palette_color(std::int32_t label);

}  // namespace isomesh
