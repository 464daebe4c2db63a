#pragma once
// The checks every volume reader applies to what a header states, so that a
// damaged header is one InputError line and never a plausible default: its
// numbers (all finite, as many as the field needs), its index-to-world axes
// (a frame, not a plane or a line), its text samples (values of the sample
// type, not wrapped into it) and its data sizes (exact). Internal to the io
// layer; every failure throws InputError "<source>: <problem>".
#include "isomesh/core/vec.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace isomesh::detail {

// Exactly `count` numbers separated by white space, each finite. `field`
// names the field in messages ("Spacing", "line 4: ElementSpacing").
std::vector<double> finite_numbers(std::string_view text, std::size_t count, const std::filesystem::path& source,
                                   const std::string& field);

// The largest condition number (see axes_condition) a header's axes may
// have. 3 is a perfect frame; 1e4 is two axes 0.01 degrees apart, where the
// float32 rounding of a header field (6e-8) already moves world-to-index
// positions by 6e-4 of the grid: no scanner writes such axes, a damaged
// header does.
inline constexpr double kMaxAxesCondition = 1e4;

// The Frobenius-norm condition number ||U|| ||U^-1|| of the matrix U whose
// columns are the directions scaled to unit length (so that voxel sizes do
// not count, only the angles): 3 for orthogonal axes, growing without bound
// as the axes approach a plane or a line; infinity for a zero, non-finite or
// linearly dependent set.
double axes_condition(const std::array<Vec3, 3>& directions);

// Fails unless the directions are finite, non-zero, and span space with an
// axes_condition of at most kMaxAxesCondition.
void require_regular_axes(const std::array<Vec3, 3>& directions, const std::filesystem::path& source,
                          const std::string& field);

// Sample types of text (ASCII) data. unit_interval: VTK's text
// COLOR_SCALARS, numbers in [0, 1] that the reader scales to bytes.
enum class TextSampleType { int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64, unit_interval };

// Whether `token` is a value of `type`: an integer within its range for the
// integer types (no fraction, no exponent: "3.0" is not an int), a number
// within its finite range (or nan, inf) for the floating-point types. A
// leading '+' is allowed; values too small for the type round to zero.
bool text_sample_fits(std::string_view token, TextSampleType type);

// Reads `count` white-space separated values from `in`, which stops at the
// end of the stream or at the character `stop` (e.g. '<' ending an XML
// element); fails on the first value that does not fit `type` (naming its
// index, its text and `type_name`, the file's own name for the type) and if
// fewer than `count` values are there. `what` prefixes the problem
// ("point data array 's': ").
void require_text_samples(std::istream& in, std::uint64_t count, TextSampleType type, const std::string& type_name,
                          char stop, const std::filesystem::path& source, const std::string& what);

// Fails unless `found` == `expected` (bytes): "<described> (<n> bytes too
// many)" or "(<n> bytes short)"; `described` says what was expected and
// found in the reader's terms.
void require_exact_size(std::uint64_t found, std::uint64_t expected, const std::filesystem::path& source,
                        const std::string& described);

}  // namespace isomesh::detail
