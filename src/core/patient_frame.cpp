#include "isomesh/core/patient_frame.h"

#include <algorithm>
#include <cctype>

namespace isomesh {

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

}  // namespace isomesh
