#include "patient_frame.h"

#include <algorithm>
#include <cctype>

namespace isomesh::cli {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return out;
}

// "right-anterior-superior(-time)" to "ras"; three letters stay as they are.
std::string letters_of(std::string_view code) {
  std::string s = lower(code);
  if (s.ends_with("-time")) s.resize(s.size() - 5);
  if (s.size() == 4 && s.back() == 't') s.pop_back();  // "rast", "lpst"
  if (s.find('-') == std::string::npos) return s;
  std::string letters;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t dash = std::min(s.find('-', start), s.size());
    if (dash > start) letters += s[start];
    start = dash + 1;
  }
  return letters;
}

}  // namespace

std::optional<PatientFrame> patient_frame_from_code(std::string_view code) {
  const std::string l = letters_of(code);
  if (l.size() != 3) return std::nullopt;
  PatientFrame f;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 e(0.0);
    e[axis] = 1.0;
    switch (l[std::size_t(axis)]) {
      case 'r': case 'l': break;
      case 'a': f.anterior = e; break;
      case 'p': f.anterior = Vec3(0.0) - e; break;  // not -e: no -0 components
      case 's': f.superior = e; break;
      case 'i': f.superior = Vec3(0.0) - e; break;
      default: return std::nullopt;
    }
  }
  // Each of the three anatomical axes exactly once.
  int ap = 0, si = 0, rl = 0;
  for (char c : l) {
    rl += c == 'r' || c == 'l';
    ap += c == 'a' || c == 'p';
    si += c == 's' || c == 'i';
  }
  if (rl != 1 || ap != 1 || si != 1) return std::nullopt;
  for (char& c : f.name = l) c = char(std::toupper(static_cast<unsigned char>(c)));
  return f;
}

std::optional<PatientFrame> patient_frame(const VolumeInfo& info) {
  // What the reader said of the world frame ("world frame: RAS+ from the
  // sform", "world frame: left-posterior-superior (the file's space)").
  for (const std::string& note : info.notes) {
    const std::string prefix = "world frame: ";
    if (!note.starts_with(prefix)) continue;
    std::string code = note.substr(prefix.size());
    code = code.substr(0, code.find_first_of(" +"));
    return patient_frame_from_code(code);
  }
  // DICOM's patient coordinates are LPS+ (PS3.3 C.7.6.2.1.1); so are ITK's
  // MetaImage files, when they name an anatomical orientation at all.
  if (info.format == "DICOM") return patient_frame_from_code("LPS");
  if (info.format == "MetaImage")
    for (const std::string& note : info.notes)
      if (note.starts_with("anatomical orientation")) return patient_frame_from_code("LPS");
  return std::nullopt;
}

}  // namespace isomesh::cli
