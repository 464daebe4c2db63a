#include "isomesh/io/world_frame.h"

#include "isomesh/core/error.h"
#include "isomesh/core/patient_frame.h"


namespace isomesh {

std::optional<FrameChoice> frame_choice_from_name(std::string_view name) {
  if (name == "auto") return FrameChoice::automatic;
  if (name == "ras") return FrameChoice::ras;
  if (name == "lps") return FrameChoice::lps;
  if (name == "index") return FrameChoice::index;
  return std::nullopt;
}

namespace {

// +1 where world axis a of `from` points as that of `to`, -1 where opposite.
// Both name one of R/L, A/P, S/I per axis, in that order.
Vec3 axis_signs(const std::string& from, const std::string& to) {
  Vec3 s(1.0);
  for (int a = 0; a < 3; ++a) s[a] = from[std::size_t(a)] == to[std::size_t(a)] ? 1.0 : -1.0;
  return s;
}

bool is_patient_frame(const std::string& f) {
  auto one_of = [](char c, char p, char q) { return c == p || c == q; };
  return f.size() == 3 && one_of(f[0], 'R', 'L') && one_of(f[1], 'A', 'P') && one_of(f[2], 'S', 'I');
}

}  // namespace

GridGeometry in_frame(const GridGeometry& grid, const std::string& file_frame, FrameChoice choice, std::string& frame,
                      const std::filesystem::path& path) {
  GridGeometry g = grid;
  const bool patient = is_patient_frame(file_frame);
  if (choice == FrameChoice::index) {
    g.spacing = Vec3(1.0);
    g.origin = Vec3(0.0);
    g.axes = glm::dmat3(1.0);
    frame = "index";
    return g;
  }
  if (!patient) {
    if (choice != FrameChoice::automatic)
      throw InputError(path.string() + ": --frame " + (choice == FrameChoice::ras ? "ras" : "lps") +
                       ": the file names no patient frame (positions are as stored; --frame index gives sample indices)");
    frame = "";
    return g;
  }
  const std::string target = choice == FrameChoice::lps ? "LPS" : "RAS";
  const Vec3 s = axis_signs(file_frame, target);
  // world' = S world: the origin and each axis direction change sign where
  // the frames' axes point opposite ways (S is a rotation for LPS to RAS, a
  // mirror for LAS to RAS: the meshers orient by the axes, so either is fine).
  // (+ 0.0 turns the -0 of a negated zero into 0, which prints as such.)
  g.origin = g.origin * s + Vec3(0.0);
  for (int c = 0; c < 3; ++c) g.axes[c] = g.axes[c] * s + Vec3(0.0);
  frame = target;
  return g;
}

std::string nrrd_patient_frame(std::string_view space) {
  const std::optional<PatientFrame> f = patient_frame_from_code(space);
  return f ? f->name : std::string();
}

}  // namespace isomesh
