#pragma once
// Options that take three numbers X,Y,Z (points, directions, colours), parsed
// alike by every command: one-line InputErrors naming the option.
#include "isomesh/core/vec.h"

#include <optional>
#include <string>
#include <string_view>

namespace isomesh::cli {

// Coordinates and directions within +-1e30: their squares (lengths, dot
// products) stay finite, so cameras and lights cannot turn to NaN.
inline constexpr double kLargestCoordinate = 1e30;

std::optional<double> parse_number(std::string_view s);
// "X,Y,Z" of finite numbers; nullopt otherwise.
std::optional<Vec3> parse_vec3(std::string_view s);

// Three numbers within +-1e30; `what` names them in the error ("a point").
Vec3 vec3_option(const std::string& option, const std::string& text, const char* what);
// A direction scaled to a largest component of 1 (1e-300,0,0 is a direction
// too, though its length underflows); throws if it is zero.
Vec3 direction_option(const std::string& option, const std::string& text);
// A linear colour R,G,B with components >= 0.
Vec3 color_option(const std::string& option, const std::string& text);

// "X,Y,Z" with each number in its shortest exact form, for summaries.
std::string vec3_text(const Vec3& v);

}  // namespace isomesh::cli
