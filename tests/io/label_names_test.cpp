// Label names and colours: text tables in their several dialects, MRIcron's
// .lut, a 3D Slicer .seg.nrrd header, the files found beside a volume, and
// the atlas of mricron-data (aal.nii.gz with aal.nii.txt and aal.nii.lut).
#include "isomesh/io/label_names.h"

#include "isomesh/core/error.h"
#include "scratch_folder.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace {

using isomesh::InputError;
using isomesh::LabelNames;
using isomesh::LabelStyle;
using isomesh::test::ScratchFolder;
using Rgb = std::array<std::uint8_t, 3>;

// The message of the InputError that f() throws ("" and a failure if none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

LabelNames table(const ScratchFolder& scratch, const std::string& text) {
  return isomesh::read_label_names(scratch.file("names.txt", text));
}

TEST(LabelNames, TabsSpacesCommentsAndBlankLines) {
  ScratchFolder scratch("label-names");
  const LabelNames names = table(scratch,
                                 "# a comment\n"
                                 "\n"
                                 "0\tBackground\n"
                                 "  1   Liver   \n"
                                 "   # an indented comment\n"
                                 "2 \t Left_kidney\r\n"
                                 "-3 Below_zero\n"
                                 "+7 Seven\n"
                                 "2147483647 Largest\n");
  ASSERT_EQ(names.size(), 6u);
  EXPECT_EQ(names.at(0), (LabelStyle{"Background", std::nullopt}));
  EXPECT_EQ(names.at(1).name, "Liver");
  EXPECT_EQ(names.at(2).name, "Left_kidney");  // the CR of a CRLF line is not part of the name
  EXPECT_EQ(names.at(-3).name, "Below_zero");
  EXPECT_EQ(names.at(7).name, "Seven");
  EXPECT_EQ(names.at(2147483647).name, "Largest");
  for (const auto& [label, style] : names) EXPECT_FALSE(style.color) << label;
}

TEST(LabelNames, HeaderOnlyAsTheFirstLine) {
  ScratchFolder scratch("label-names");
  // Comments and a UTF-8 byte-order mark may come before the header.
  const LabelNames names = table(scratch, "\xEF\xBB\xBF# exported\nValue\tName\tR\tG\tB\n4 Spleen\n");
  ASSERT_EQ(names.size(), 1u);
  EXPECT_EQ(names.at(4).name, "Spleen");
  // A second line that is not a label is an error, not a header.
  const auto p = scratch.path("names.txt");
  EXPECT_EQ(error_of([&] { table(scratch, "Value Name\n4 Spleen\nLabel Name\n"); }),
            p.string() + ":3: label value \"Label\" is not an integer");
  EXPECT_EQ(error_of([&] { table(scratch, "4 Spleen\nValue Name\n"); }),
            p.string() + ":2: label value \"Value\" is not an integer");
  // A first field that is a number but not an integer is a bad value, not a header.
  EXPECT_EQ(error_of([&] { table(scratch, "1.5 Half\n"); }), p.string() + ":1: label value \"1.5\" is not an integer");
}

TEST(LabelNames, ColourColumns) {
  ScratchFolder scratch("label-names");
  const LabelNames names = table(scratch,
                                 "# 3D Slicer colour table: VALUE NAME R G B A\n"
                                 "0 Background 0 0 0 0\n"
                                 "1 tissue 128 174 128 255\n"
                                 "2\tbone\t241\t214\t145\t255\n"
                                 "3 muscle 192 104 88\n"              // no alpha: still a colour
                                 "4 two_only 12 13\n"                 // two columns: no colour
                                 "5 out_of_range 12 13 256 255\n"     // 256: no colour
                                 "6 negative 12 -1 14 255\n"          // -1: no colour
                                 "7 not_integers 0.5 0.5 0.5\n"       // floats: no colour
                                 "8 \"Left Lung\" 255 0 0 255\n");   // quoted name with a space
  ASSERT_EQ(names.size(), 9u);
  EXPECT_EQ(names.at(0).color, (Rgb{0, 0, 0}));
  EXPECT_EQ(names.at(1), (LabelStyle{"tissue", Rgb{128, 174, 128}}));
  EXPECT_EQ(names.at(2), (LabelStyle{"bone", Rgb{241, 214, 145}}));
  EXPECT_EQ(names.at(3).color, (Rgb{192, 104, 88}));
  for (int v : {4, 5, 6, 7}) EXPECT_FALSE(names.at(v).color) << v;
  EXPECT_EQ(names.at(5).name, "out_of_range");
  EXPECT_EQ(names.at(8), (LabelStyle{"Left Lung", Rgb{255, 0, 0}}));
}

TEST(LabelNames, AalStyleAtlasCodeIsNotAColour) {
  ScratchFolder scratch("label-names");
  // aal.nii.txt's own lines: CRLF, an atlas code after the name.
  const LabelNames names = table(scratch, "1 Precentral_L 2001\r\n2 Precentral_R 2002\r\n116 Vermis_10 9170\r\n\r\n");
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names.at(1), (LabelStyle{"Precentral_L", std::nullopt}));
  EXPECT_EQ(names.at(116), (LabelStyle{"Vermis_10", std::nullopt}));
  // A code of three small numbers would be a colour: the rule is "three
  // integers 0..255 after the name", nothing cleverer.
  EXPECT_EQ(table(scratch, "1 a 20 1 0\n").at(1).color, (Rgb{20, 1, 0}));
}

TEST(LabelNames, ItkSnapLabelDescriptionFile) {
  ScratchFolder scratch("label-names");
  const LabelNames names = table(scratch,
                                 "################################################\n"
                                 "# ITK-SnAP Label Description File\n"
                                 "#    IDX   -R-  -G-  -B-  -A--  VIS MSH  LABEL\n"
                                 "    0     0    0    0        0  0  0    \"Clear Label\"\n"
                                 "    1   255    0    0        1  1  1    \"Label 1\"\n"
                                 "    2     0  255    0     0.75  1  1    \"Right hippocampus\"\n");
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names.at(0), (LabelStyle{"Clear Label", Rgb{0, 0, 0}}));
  EXPECT_EQ(names.at(1), (LabelStyle{"Label 1", Rgb{255, 0, 0}}));
  EXPECT_EQ(names.at(2), (LabelStyle{"Right hippocampus", Rgb{0, 255, 0}}));
}

TEST(LabelNames, EachErrorNamesFileLineAndProblem) {
  ScratchFolder scratch("label-names");
  const std::string p = scratch.path("names.txt").string();
  auto error = [&](const std::string& text) { return error_of([&] { table(scratch, text); }); };
  EXPECT_EQ(error("1 a\n# note\n2 b\n1 c\n"), p + ":4: label 1 is listed twice (first on line 1)");
  EXPECT_EQ(error("1 a\n2x b\n"), p + ":2: label value \"2x\" is not an integer");
  EXPECT_EQ(error("1 a\n2147483648 b\n"), p + ":2: label value 2147483648 is out of range (32-bit integers)");
  EXPECT_EQ(error("1 a\n-2147483649 b\n"), p + ":2: label value -2147483649 is out of range (32-bit integers)");
  EXPECT_EQ(error("1 a\n99999999999999999999999 b\n"),
            p + ":2: label value 99999999999999999999999 is out of range (32-bit integers)");
  EXPECT_EQ(error("1 a\n2\n"), p + ":2: label 2 has no name");
  EXPECT_EQ(error("1 a\n2 \"\"\n"), p + ":2: label 2 has an empty name");
  EXPECT_EQ(error("1 \"Left Lung\n"), p + ":1: unterminated quote");
  EXPECT_EQ(error(""), p + ": empty file (no labels)");
  EXPECT_EQ(error("# only comments\n\nValue Name\n"), p + ": no labels in the table");
  EXPECT_EQ(error(std::string("1 a\n\0\1\2", 7)), p + ": not a text table (it holds binary bytes)");
  const auto missing = scratch.path("missing.txt");
  EXPECT_EQ(error_of([&] { isomesh::read_label_names(missing); }),
            missing.string() + ": cannot open (No such file or directory)");
  EXPECT_EQ(error_of([&] { isomesh::read_label_names(scratch.dir()); }), scratch.dir().string() + ": is a directory");
}

std::string synthetic_lut() {
  std::string lut(768, '\0');
  for (int v = 0; v < 256; ++v) {
    lut[std::size_t(v)] = char(v);                  // reds
    lut[std::size_t(256 + v)] = char(255 - v);      // greens
    lut[std::size_t(512 + v)] = char((v * 7) % 256);  // blues
  }
  return lut;
}

TEST(MricronLut, PlanarRedsGreensBlues) {
  ScratchFolder scratch("label-names");
  const auto lut = scratch.file("colours.lut", synthetic_lut());
  // No names: every value 0..255, unnamed.
  LabelNames all;
  isomesh::read_mricron_lut(lut, all);
  ASSERT_EQ(all.size(), 256u);
  EXPECT_EQ(all.at(0), (LabelStyle{"", Rgb{0, 255, 0}}));
  EXPECT_EQ(all.at(10), (LabelStyle{"", Rgb{10, 245, 70}}));
  EXPECT_EQ(all.at(255), (LabelStyle{"", Rgb{255, 0, 249}}));
  // Names given: only their values take a colour; none is added.
  LabelNames some{{3, {"three", std::nullopt}}, {200, {"two hundred", Rgb{1, 2, 3}}}, {300, {"beyond", std::nullopt}},
                  {-1, {"negative", std::nullopt}}};
  isomesh::read_mricron_lut(lut, some);
  ASSERT_EQ(some.size(), 4u);
  EXPECT_EQ(some.at(3), (LabelStyle{"three", Rgb{3, 252, 21}}));
  EXPECT_EQ(some.at(200), (LabelStyle{"two hundred", Rgb{200, 55, 120}}));  // the table's colour wins
  EXPECT_FALSE(some.at(300).color);
  EXPECT_FALSE(some.at(-1).color);
}

TEST(MricronLut, WrongSizeIsAnError) {
  ScratchFolder scratch("label-names");
  const auto short_lut = scratch.file("short.lut", synthetic_lut().substr(0, 767));
  LabelNames names;
  EXPECT_EQ(error_of([&] { isomesh::read_mricron_lut(short_lut, names); }),
            short_lut.string() + ": not an MRIcron colour table (768 bytes expected, 767 found)");
  const auto long_lut = scratch.file("long.lut", synthetic_lut() + "x");
  EXPECT_EQ(error_of([&] { isomesh::read_mricron_lut(long_lut, names); }),
            long_lut.string() + ": not an MRIcron colour table (768 bytes expected, 769 found)");
  const auto empty = scratch.file("empty.lut", "");
  EXPECT_EQ(error_of([&] { isomesh::read_mricron_lut(empty, names); }),
            empty.string() + ": not an MRIcron colour table (768 bytes expected, 0 found)");
  EXPECT_TRUE(names.empty());
}

// A .seg.nrrd as 3D Slicer 5 writes it (raw data here instead of gzip).
std::string seg_nrrd(const std::string& segments) {
  std::string header =
      "NRRD0004\n"
      "# Complete NRRD file format specification at:\n"
      "# http://teem.sourceforge.net/nrrd/format.html\n"
      "type: unsigned char\n"
      "dimension: 3\n"
      "space: left-posterior-superior\n"
      "sizes: 2 2 2\n"
      "space directions: (1,0,0) (0,1,0) (0,0,1)\n"
      "kinds: domain domain domain\n"
      "encoding: raw\n"
      "space origin: (0,0,0)\n"
      "Segmentation_MasterRepresentation:=Binary labelmap\n"
      "Segmentation_ContainedRepresentationNames:=Binary labelmap|Closed surface|\n";
  return header + segments + "\n" + std::string("\0\1\2\0\0\5\1\0", 8);
}

const char* kSegments =
    "Segment0_Color:=0.501961 0.682353 0.501961\n"
    "Segment0_ColorAutoGenerated:=1\n"
    "Segment0_Extent:=0 1 0 1 0 1\n"
    "Segment0_ID:=Segment_1\n"
    "Segment0_LabelValue:=1\n"
    "Segment0_Layer:=0\n"
    "Segment0_Name:=liver\n"
    "Segment0_NameAutoGenerated:=0\n"
    "Segment0_Tags:=TerminologyEntry:Segmentation category and type - 3D Slicer General Anatomy list~SCT^85756007~Tissue|\n"
    "Segment1_Color:=1 0 0\n"
    "Segment1_LabelValue:=2\n"
    "Segment1_Layer:=0\n"
    "Segment1_Name:=left kidney\\nlower pole\n"
    "Segment10_Color:=0 0 1\n"
    "Segment10_LabelValue:=5\n"
    "Segment10_Name:=spleen\n"
    "Segment3_Name:=no value written\n";

TEST(SegNrrd, KeyValuesOfTheHeaderOnly) {
  ScratchFolder scratch("label-names");
  const auto file = scratch.file("seg.seg.nrrd", seg_nrrd(kSegments));
  const auto fields = isomesh::nrrd_key_values(file);
  EXPECT_EQ(fields.at("Segmentation_MasterRepresentation"), "Binary labelmap");
  EXPECT_EQ(fields.at("Segment0_Name"), "liver");
  EXPECT_EQ(fields.at("Segment1_Name"), "left kidney\nlower pole");  // NRRD's \n escape undone
  EXPECT_EQ(fields.count("type"), 0u);  // fields are not key/value pairs
  EXPECT_EQ(fields.size(), 19u);
  // Gzip data after the header is not read (here: bytes that are not gzip at all).
  const auto gz = scratch.file("gz.seg.nrrd", "NRRD0004\r\nencoding: gzip\r\nk:=v\r\n\r\n\x1f\x8b\xff\xff:=x\n");
  EXPECT_EQ(isomesh::nrrd_key_values(gz), (std::map<std::string, std::string>{{"k", "v"}}));
  const auto detached = scratch.file("d.nhdr", "NRRD0005\ndata file: d.raw\nk:=a:=b\ncontent: x:=y");
  EXPECT_EQ(isomesh::nrrd_key_values(detached), (std::map<std::string, std::string>{{"k", "a:=b"}}));

  const auto not_nrrd = scratch.file("x.nrrd", "P5 2 2 255\n");
  EXPECT_EQ(error_of([&] { isomesh::nrrd_key_values(not_nrrd); }), not_nrrd.string() + ": not an NRRD file (no NRRD magic)");
  const auto empty = scratch.file("e.nrrd", "");
  EXPECT_EQ(error_of([&] { isomesh::nrrd_key_values(empty); }), empty.string() + ": empty file (not an NRRD file)");
  const auto endless = scratch.file("endless.nrrd", "NRRD0004\n" + std::string(std::size_t(1) << 20, 'a'));
  EXPECT_EQ(error_of([&] { isomesh::nrrd_key_values(endless); }),
            endless.string() + ": NRRD header longer than 1 MiB (no blank line ends it)");
}

TEST(SegNrrd, SegmentsNamesColoursAndValues) {
  ScratchFolder scratch("label-names");
  const auto file = scratch.file("seg.seg.nrrd", seg_nrrd(kSegments));
  const LabelNames names = isomesh::segment_names_from_nrrd(isomesh::nrrd_key_values(file), file.string());
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names.at(1), (LabelStyle{"liver", Rgb{128, 174, 128}}));  // 0.501961 * 255 = 128.0
  EXPECT_EQ(names.at(2), (LabelStyle{"left kidney\nlower pole", Rgb{255, 0, 0}}));
  EXPECT_EQ(names.at(5), (LabelStyle{"spleen", Rgb{0, 0, 255}}));
  EXPECT_EQ(names.at(4), (LabelStyle{"no value written", std::nullopt}));  // Segment3: value 3 + 1
  EXPECT_TRUE(isomesh::segment_names_from_nrrd({{"k", "v"}, {"Segmentation_X", "y"}}, "f").empty());
}

TEST(SegNrrd, ErrorsNameTheSegment) {
  using Fields = std::map<std::string, std::string>;
  auto error = [](const Fields& fields) { return error_of([&] { isomesh::segment_names_from_nrrd(fields, "s.seg.nrrd"); }); };
  EXPECT_EQ(error({{"Segment0_Name", "a"}, {"Segment1_Name", "bone"}, {"Segment1_Layer", "1"}}),
            "s.seg.nrrd: segment 1 (bone) is in layer 1: only one layer (0) is supported (segments in other layers "
            "overlap those in the first)");
  EXPECT_EQ(error({{"Segment0_Name", "a"}, {"Segment0_Layer", "zero"}}), "s.seg.nrrd: Segment0_Layer \"zero\" is not an integer");
  EXPECT_EQ(error({{"Segment2_LabelValue", "2.5"}}), "s.seg.nrrd: Segment2_LabelValue \"2.5\" is not an integer");
  EXPECT_EQ(error({{"Segment2_LabelValue", "4294967296"}}),
            "s.seg.nrrd: Segment2_LabelValue \"4294967296\" is out of range (32-bit integers)");
  EXPECT_EQ(error({{"Segment0_Color", "1 0"}}), "s.seg.nrrd: Segment0_Color \"1 0\" is not three numbers in [0, 1]");
  EXPECT_EQ(error({{"Segment0_Color", "1 0 255"}}), "s.seg.nrrd: Segment0_Color \"1 0 255\" is not three numbers in [0, 1]");
  EXPECT_EQ(error({{"Segment0_Color", "1 0 x"}}), "s.seg.nrrd: Segment0_Color \"1 0 x\" is not three numbers in [0, 1]");
  EXPECT_EQ(error({{"Segment0_Name", "a"}, {"Segment0_LabelValue", "3"}, {"Segment1_Name", "b"}, {"Segment1_LabelValue", "3"}}),
            "s.seg.nrrd: segments 0 (a) and 1 (b) have the same label value 3");
  // Without LabelValue, Segment1 is value 2: the same as Segment0's written 2.
  EXPECT_EQ(error({{"Segment0_LabelValue", "2"}, {"Segment1_Name", "b"}}),
            "s.seg.nrrd: segments 0 and 1 (b) have the same label value 2");
}

TEST(NamesBeside, TablesBesideTheVolume) {
  ScratchFolder scratch("label-names");
  scratch.file("atlas.nii.gz", "not read");
  std::vector<std::filesystem::path> found{"stale"};
  EXPECT_TRUE(isomesh::names_beside(scratch.path("atlas.nii.gz"), &found).empty());
  EXPECT_TRUE(found.empty());

  // MRIcron's naming: the name less .gz, then .txt and .lut.
  scratch.file("atlas.nii.txt", "1 one 2001\r\n2 two 2002\r\n");
  scratch.file("atlas.nii.lut", synthetic_lut());
  scratch.file("atlas.txt", "1 shadowed\n");  // the .nii.txt comes first
  LabelNames names = isomesh::names_beside(scratch.path("atlas.nii.gz"), &found);
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names.at(1), (LabelStyle{"one", Rgb{1, 254, 7}}));
  EXPECT_EQ(names.at(2), (LabelStyle{"two", Rgb{2, 253, 14}}));
  EXPECT_EQ(found, (std::vector<std::filesystem::path>{scratch.path("atlas.nii.txt"), scratch.path("atlas.nii.lut")}));

  // The bare stem: "scan.txt" beside "scan.mha"; a lut alone gives 256 unnamed colours.
  scratch.file("scan.txt", "7\tseven\n");
  EXPECT_EQ(isomesh::names_beside(scratch.path("scan.mha"), &found), (LabelNames{{7, {"seven", std::nullopt}}}));
  EXPECT_EQ(found, (std::vector<std::filesystem::path>{scratch.path("scan.txt")}));
  scratch.file("colours.lut", synthetic_lut());
  names = isomesh::names_beside(scratch.path("colours.nii"), &found);
  EXPECT_EQ(names.size(), 256u);
  EXPECT_EQ(names.at(9), (LabelStyle{"", Rgb{9, 246, 63}}));

  // A broken table beside the volume is an error naming it.
  scratch.file("broken.nii.txt", "1 a\n1 b\n");
  EXPECT_EQ(error_of([&] { isomesh::names_beside(scratch.path("broken.nii")); }),
            scratch.path("broken.nii.txt").string() + ":2: label 1 is listed twice (first on line 1)");
}

TEST(NamesBeside, SegmentsOfASegNrrdComeFirst) {
  ScratchFolder scratch("label-names");
  const auto seg = scratch.file("chest.seg.nrrd", seg_nrrd(kSegments));
  scratch.file("chest.seg.txt", "1 ignored\n");
  std::vector<std::filesystem::path> found;
  const LabelNames names = isomesh::names_beside(seg, &found);
  EXPECT_EQ(names.size(), 4u);
  EXPECT_EQ(names.at(5).name, "spleen");
  EXPECT_EQ(found, (std::vector<std::filesystem::path>{seg}));
  // A NRRD without segments: the table beside it.
  const auto plain = scratch.file("plain.nrrd", seg_nrrd(""));
  scratch.file("plain.txt", "1 from_the_table\n");
  EXPECT_EQ(isomesh::names_beside(plain, &found), (LabelNames{{1, {"from_the_table", std::nullopt}}}));
  EXPECT_EQ(found, (std::vector<std::filesystem::path>{scratch.path("plain.txt")}));
}

TEST(FileNamePart, OddNames) {
  using isomesh::file_name_part;
  EXPECT_EQ(file_name_part("Precentral_L"), "Precentral_L");
  EXPECT_EQ(file_name_part("Left Lung (upper lobe)"), "Left_Lung_upper_lobe");
  EXPECT_EQ(file_name_part("a/b\\c:d*e?f\"g<h>i|j"), "a_b_c_d_e_f_g_h_i_j");
  EXPECT_EQ(file_name_part("Cerebelum_Crus1_L v2.0-beta"), "Cerebelum_Crus1_L_v2.0-beta");
  EXPECT_EQ(file_name_part("caf\xC3\xA9 cr\xC3\xA8me"), "caf_cr_me");  // UTF-8 sequences: one '_' a run
  EXPECT_EQ(file_name_part("a  \t\n b"), "a_b");
  EXPECT_EQ(file_name_part(".."), "label");
  EXPECT_EQ(file_name_part("../../etc/passwd"), "etc_passwd");
  EXPECT_EQ(file_name_part(".hidden"), "hidden");
  EXPECT_EQ(file_name_part(""), "label");
  EXPECT_EQ(file_name_part("   "), "label");
  EXPECT_EQ(file_name_part("\xE2\x9D\xA4"), "label");
  EXPECT_EQ(file_name_part(std::string("a\0b", 3)), "a_b");
  const std::string longer(100, 'x');
  EXPECT_EQ(file_name_part(longer), std::string(64, 'x'));
  // Cut at 64 bytes, then no '_' left dangling at the end.
  EXPECT_EQ(file_name_part(std::string(63, 'y') + " z"), std::string(63, 'y'));
  for (const std::string& s : {std::string("x/y"), std::string(200, '#'), std::string("a b c")}) {
    const std::string part = file_name_part(s);
    EXPECT_FALSE(part.empty());
    EXPECT_LE(part.size(), 64u);
    EXPECT_EQ(part.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_."), std::string::npos);
  }
}

double distance(const Rgb& a, const Rgb& b) {
  double s = 0;
  for (int c = 0; c < 3; ++c) s += (double(a[c]) - double(b[c])) * (double(a[c]) - double(b[c]));
  return std::sqrt(s);
}

TEST(PaletteColor, DistinctFixedAndColourful) {
  std::set<Rgb> seen;
  double closest = 1e9, closest_neighbours = 1e9;
  for (int label = 1; label <= 256; ++label) {
    const Rgb c = isomesh::palette_color(label);
    EXPECT_EQ(c, isomesh::palette_color(label));  // fixed, not random
    seen.insert(c);
    const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
    EXPECT_GE(hi, 150) << label;       // not near black
    EXPECT_GE(hi - lo, 60) << label;   // not near white or grey
    for (int other = 1; other < label; ++other) closest = std::min(closest, distance(c, isomesh::palette_color(other)));
    if (label > 1) closest_neighbours = std::min(closest_neighbours, distance(c, isomesh::palette_color(label - 1)));
  }
  EXPECT_EQ(seen.size(), 256u);
  EXPECT_GE(closest, 10.0);             // no two of 1..256 alike
  EXPECT_GE(closest_neighbours, 100.0);  // neighbouring labels clearly apart
  // Any int32, negative too, gives a colour.
  const Rgb negative = isomesh::palette_color(-5);
  EXPECT_GE(std::max({negative[0], negative[1], negative[2]}), 150);
}

// The atlas of mricron-data with its own tables, from the data cache.
TEST(LabelNamesAal, AtlasNamesAndColours) {
  const auto atlas = isomesh::test::data_file("aal.nii.gz");
  for (const char* name : {"aal.nii.gz", "aal.nii.txt", "aal.nii.lut"})
    if (!std::filesystem::exists(isomesh::test::data_file(name)))
      GTEST_SKIP() << isomesh::test::data_file(name).string() << " is not in the data cache (scripts/fetch_data.sh)";
  std::vector<std::filesystem::path> found;
  const LabelNames names = isomesh::names_beside(atlas, &found);
  EXPECT_EQ(found, (std::vector<std::filesystem::path>{isomesh::test::data_file("aal.nii.txt"),
                                                       isomesh::test::data_file("aal.nii.lut")}));
  ASSERT_EQ(names.size(), 116u);
  EXPECT_EQ(names.begin()->first, 1);
  EXPECT_EQ(names.rbegin()->first, 116);
  EXPECT_EQ(names.at(1).name, "Precentral_L");
  EXPECT_EQ(names.at(2).name, "Precentral_R");
  EXPECT_EQ(names.at(116).name, "Vermis_10");
  for (const auto& [label, style] : names) {
    EXPECT_TRUE(style.color) << label;
    EXPECT_EQ(style.name, isomesh::file_name_part(style.name)) << label;  // AAL names are file-name safe
  }
  // The planar layout, as read from the real file: the left and right
  // halves of each region (2k-1, 2k for k = 1..54) share a colour, and
  // neighbouring regions differ.
  EXPECT_EQ(names.at(1).color, (Rgb{204, 204, 204}));
  EXPECT_EQ(names.at(3).color, (Rgb{203, 149, 149}));
  EXPECT_EQ(names.at(5).color, (Rgb{61, 61, 203}));
  for (int k = 1; k <= 54; ++k) EXPECT_EQ(names.at(2 * k - 1).color, names.at(2 * k).color) << k;
  int differ = 0;
  for (int k = 1; k < 54; ++k) differ += names.at(2 * k).color != names.at(2 * k + 1).color;
  EXPECT_GE(differ, 40);
}

}  // namespace
