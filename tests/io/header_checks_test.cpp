// The header checks every volume reader shares (src/io/header_checks.h), on
// inputs built to break them: NaN and infinity in each position, wrong
// counts, axes just inside and just outside the condition bound, values too
// large or too small for a naive length, and each sample type's range edges.
#include "header_checks.h"

#include "isomesh/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace isomesh::detail {
namespace {

const std::filesystem::path kSource = "head.hdr";

// The message of the InputError `f` throws ("" if it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_FAILS_WITH(expr, part)                                       \
  do {                                                                      \
    const std::string message_ = error_of([&] { (void)(expr); });          \
    EXPECT_NE(message_.find(part), std::string::npos) << "message: " << message_; \
    EXPECT_EQ(message_.rfind("head.hdr: ", 0), 0u) << message_;            \
  } while (0)

// ---- finite_numbers ----------------------------------------------------------------

TEST(FiniteNumbers, ReadsExactlyTheCount) {
  const std::vector<double> v = finite_numbers("  0.5\t-2 +3e2\n", 3, kSource, "Spacing");
  EXPECT_EQ(v, (std::vector<double>{0.5, -2.0, 300.0}));
}

TEST(FiniteNumbers, WrongCountsFail) {
  EXPECT_FAILS_WITH(finite_numbers("1 1", 3, kSource, "Spacing"), "Spacing: expected 3 numbers, found 2 in '1 1'");
  EXPECT_FAILS_WITH(finite_numbers("1 1 1 1", 3, kSource, "Spacing"), "found 4");
  EXPECT_FAILS_WITH(finite_numbers("", 3, kSource, "Spacing"), "Spacing: expected 3 numbers, found none");
  EXPECT_FAILS_WITH(finite_numbers("   \n", 1, kSource, "Origin"), "Origin: expected 1 number, found none");
}

TEST(FiniteNumbers, NonFiniteInEachPositionFails) {
  for (const std::string bad : {"nan", "NaN", "inf", "-inf", "infinity"}) {
    for (int at = 0; at < 9; ++at) {
      std::string text;
      for (int n = 0; n < 9; ++n) text += (n == at ? bad : std::to_string(n + 1)) + " ";
      SCOPED_TRACE(text);
      EXPECT_FAILS_WITH(finite_numbers(text, 9, kSource, "Direction"), "Direction: '" + bad + "' is not finite");
    }
  }
}

TEST(FiniteNumbers, NumbersBeyondDoubleAndGarbageFail) {
  EXPECT_FAILS_WITH(finite_numbers("1 1e999 1", 3, kSource, "Origin"), "Origin: bad number '1e999'");
  EXPECT_FAILS_WITH(finite_numbers("1 1,5 1", 3, kSource, "Origin"), "bad number '1,5'");
  EXPECT_FAILS_WITH(finite_numbers("1 0x10 1", 3, kSource, "Origin"), "bad number '0x10'");
  EXPECT_FAILS_WITH(finite_numbers("1 + 1", 3, kSource, "Origin"), "bad number '+'");
  // The largest double is a number.
  EXPECT_EQ(finite_numbers("1.7976931348623157e308", 1, kSource, "x")[0], std::numeric_limits<double>::max());
}

// ---- axes_condition / require_regular_axes ----------------------------------------------

const double kSqrt3 = std::sqrt(3.0);

// Axes 0 and 1 at angle t in the xy plane, axis 2 along z: the condition
// number is sqrt(3) sqrt(2 + sin^2 t) / sin t (worked out by hand from
// ||U||_F ||adj U||_F / det U).
std::array<Vec3, 3> sheared(double t) { return {Vec3(1, 0, 0), Vec3(std::cos(t), std::sin(t), 0), Vec3(0, 0, 1)}; }
double sheared_condition(double t) { return kSqrt3 * std::sqrt(2.0 + std::sin(t) * std::sin(t)) / std::sin(t); }
// The angle whose sheared axes have condition number c (solving the above for sin t).
double angle_for_condition(double c) { return std::asin(std::sqrt(6.0 / (c * c - 3.0))); }

TEST(AxesCondition, OrthogonalAxesHaveThreeWhateverTheirScaleRotationOrMirror) {
  EXPECT_NEAR(axes_condition({Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}), 3.0, 1e-12);
  EXPECT_NEAR(axes_condition({Vec3(-2, 0, 0), Vec3(0, 0.001, 0), Vec3(0, 0, 700)}), 3.0, 1e-12);
  const double c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_NEAR(axes_condition({Vec3(c, s, 0), Vec3(-s, c, 0), Vec3(0, 0, -1)}), 3.0, 1e-12);
  // Lengths whose squares overflow or underflow a double.
  EXPECT_NEAR(axes_condition({Vec3(1e308, 1e308, 0), Vec3(-1e308, 1e308, 0), Vec3(0, 0, 1e308)}), 3.0, 1e-12);
  EXPECT_NEAR(axes_condition({Vec3(1e-310, 1e-310, 0), Vec3(-1e-310, 1e-310, 0), Vec3(0, 0, 4e-320)}), 3.0, 1e-9);
  EXPECT_NO_THROW(require_regular_axes({Vec3(1e308, 1e308, 0), Vec3(-1e308, 1e308, 0), Vec3(0, 0, 1e308)}, kSource, "x"));
}

TEST(AxesCondition, ShearedAxesMatchTheClosedForm) {
  for (double t : {1.5, 1.0, 0.3, 1e-2, 1e-4, 1e-7}) {
    SCOPED_TRACE(t);
    EXPECT_NEAR(axes_condition(sheared(t)), sheared_condition(t), 1e-9 * sheared_condition(t));
  }
}

TEST(AxesCondition, DependentZeroOrNonFiniteAxesAreInfinite) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(axes_condition({Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 0, 1)}), kInf);          // parallel
  EXPECT_EQ(axes_condition({Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)}), kInf);          // coplanar
  EXPECT_EQ(axes_condition({Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 1)}), kInf);          // zero
  EXPECT_EQ(axes_condition({Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)}), kInf);          // all zero
  for (int at = 0; at < 9; ++at) {
    for (double bad : {std::nan(""), kInf, -kInf}) {
      std::array<Vec3, 3> d{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
      d[std::size_t(at / 3)][at % 3] = bad;
      SCOPED_TRACE(at);
      EXPECT_EQ(axes_condition(d), kInf);
      EXPECT_FAILS_WITH(require_regular_axes(d, kSource, "Direction"),
                        "Direction: the direction of axis " + std::to_string(at / 3) + " is not finite");
    }
  }
}

TEST(RequireRegularAxes, TheBoundSeparatesNearlySingularFromSheared) {
  const double inside = angle_for_condition(0.99 * kMaxAxesCondition);
  const double outside = angle_for_condition(1.01 * kMaxAxesCondition);
  ASSERT_LT(sheared_condition(inside), kMaxAxesCondition);
  ASSERT_GT(sheared_condition(outside), kMaxAxesCondition);
  EXPECT_NO_THROW(require_regular_axes(sheared(inside), kSource, "space directions"));
  EXPECT_FAILS_WITH(require_regular_axes(sheared(outside), kSource, "space directions"),
                    "space directions: singular axes (axes 0 and 1 are (nearly) parallel; condition number 1.01e+04");
  // A real gantry tilt (30 degrees) is far inside.
  EXPECT_NO_THROW(require_regular_axes(sheared(M_PI / 3), kSource, "x"));
}

TEST(RequireRegularAxes, NamesWhatIsSingular) {
  EXPECT_FAILS_WITH(require_regular_axes({Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 0)}, kSource, "TransformMatrix"),
                    "TransformMatrix: the direction of axis 2 is zero");
  EXPECT_FAILS_WITH(require_regular_axes({Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(0, 0, -3)}, kSource, "d"),
                    "d: singular axes (axes 0 and 2 are (nearly) parallel): the grid would be flat");
  EXPECT_FAILS_WITH(require_regular_axes({Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, -1, 0)}, kSource, "d"),
                    "singular axes (the three axes are (nearly) coplanar)");
  // Coplanar up to rounding: no pair is close, the three nearly share a plane.
  EXPECT_FAILS_WITH(require_regular_axes({Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 1e-9)}, kSource, "d"),
                    "the three axes are (nearly) coplanar; condition number");
}

// ---- text samples -----------------------------------------------------------------------

// The decimal text of n + 1, for n given as decimal text (non-negative).
std::string plus_one(std::string n) {
  for (std::size_t i = n.size(); i-- > 0;) {
    if (n[i] != '9') {
      ++n[i];
      return n;
    }
    n[i] = '0';
  }
  return "1" + n;
}
// The decimal text of -(m) - 1 for m = -min given as text: "-" + plus_one(m).
template <class T>
void expect_integer_edges(TextSampleType type) {
  const std::string max = std::to_string(std::numeric_limits<T>::max());
  const std::string min = std::to_string(std::numeric_limits<T>::min());
  SCOPED_TRACE(max);
  EXPECT_TRUE(text_sample_fits(max, type));
  EXPECT_TRUE(text_sample_fits(min, type));
  EXPECT_TRUE(text_sample_fits("+" + max, type));
  EXPECT_FALSE(text_sample_fits(plus_one(max), type));
  const std::string below = min == "0" ? "-1" : "-" + plus_one(min.substr(1));
  EXPECT_FALSE(text_sample_fits(below, type));
  EXPECT_FALSE(text_sample_fits(std::string(100, '9'), type));
  for (const char* bad : {"", "+", "-", "3.0", "1e2", "0x10", "1 ", " 1", "nan", "inf", "--1", "+-1", "1-"}) {
    EXPECT_FALSE(text_sample_fits(bad, type)) << "'" << bad << "'";
  }
}

TEST(TextSampleFits, IntegerTypesTakeExactlyTheirRange) {
  expect_integer_edges<std::int8_t>(TextSampleType::int8);
  expect_integer_edges<std::uint8_t>(TextSampleType::uint8);
  expect_integer_edges<std::int16_t>(TextSampleType::int16);
  expect_integer_edges<std::uint16_t>(TextSampleType::uint16);
  expect_integer_edges<std::int32_t>(TextSampleType::int32);
  expect_integer_edges<std::uint32_t>(TextSampleType::uint32);
  expect_integer_edges<std::int64_t>(TextSampleType::int64);
  expect_integer_edges<std::uint64_t>(TextSampleType::uint64);
  EXPECT_FALSE(text_sample_fits("-5", TextSampleType::uint16));
  EXPECT_FALSE(text_sample_fits("300", TextSampleType::uint8));
  EXPECT_TRUE(text_sample_fits("-0", TextSampleType::uint8));
}

TEST(TextSampleFits, RealTypesTakeTheirFiniteRangeAndSpecialValues) {
  char flt_max[64];
  std::snprintf(flt_max, sizeof flt_max, "%.17g", double(std::numeric_limits<float>::max()));  // exact
  EXPECT_TRUE(text_sample_fits(flt_max, TextSampleType::float32));
  EXPECT_TRUE(text_sample_fits(std::string("-") + flt_max, TextSampleType::float32));
  EXPECT_FALSE(text_sample_fits("3.5e38", TextSampleType::float32));
  EXPECT_TRUE(text_sample_fits("3.5e38", TextSampleType::float64));
  EXPECT_TRUE(text_sample_fits("1.7976931348623157e308", TextSampleType::float64));
  EXPECT_FALSE(text_sample_fits("1e309", TextSampleType::float64));
  EXPECT_FALSE(text_sample_fits("-1e309", TextSampleType::float64));
  // Too small for the type: it rounds to zero, which is a value of it.
  EXPECT_TRUE(text_sample_fits("1e-400", TextSampleType::float64));
  EXPECT_TRUE(text_sample_fits("-1e-50", TextSampleType::float32));
  for (TextSampleType t : {TextSampleType::float32, TextSampleType::float64}) {
    for (const char* ok : {"0", "-1.5", "+2", "1e3", "nan", "inf", "-inf", ".5"}) EXPECT_TRUE(text_sample_fits(ok, t)) << ok;
    for (const char* bad : {"", "+", "1,5", "1.5.5", "0x1p3", "e5"}) EXPECT_FALSE(text_sample_fits(bad, t)) << bad;
  }
  for (const char* ok : {"0", "1", "0.5", "1e-400"}) EXPECT_TRUE(text_sample_fits(ok, TextSampleType::unit_interval)) << ok;
  for (const char* bad : {"-0.1", "1.0000001", "nan", "inf", "2"}) EXPECT_FALSE(text_sample_fits(bad, TextSampleType::unit_interval)) << bad;
}

TEST(RequireTextSamples, ReadsTheCountAndNamesTheFirstBadValue) {
  std::istringstream good("1 2\n\t3 4 rest");
  EXPECT_NO_THROW(require_text_samples(good, 4, TextSampleType::uint8, "UInt8", '<', kSource, ""));
  std::istringstream wrapped("7 8 -5 9");
  EXPECT_FAILS_WITH(require_text_samples(wrapped, 4, TextSampleType::uint16, "UInt16", '<', kSource, "array 's': "),
                    "array 's': value 2 '-5' is out of range for UInt16 (0 to 65535)");
  std::istringstream big("0 300");
  EXPECT_FAILS_WITH(require_text_samples(big, 2, TextSampleType::uint8, "unsigned_char", '\0', kSource, ""),
                    "value 1 '300' is out of range for unsigned_char (0 to 255)");
  std::istringstream fraction("1.5");
  EXPECT_FAILS_WITH(require_text_samples(fraction, 1, TextSampleType::int16, "short", '\0', kSource, ""),
                    "value 0 '1.5' is not an integer (short)");
  std::istringstream word("1 SCALARS");
  EXPECT_FAILS_WITH(require_text_samples(word, 2, TextSampleType::float32, "float", '\0', kSource, ""),
                    "value 1 'SCALARS' is not a number (float)");
  std::istringstream huge("1e39");
  EXPECT_FAILS_WITH(require_text_samples(huge, 1, TextSampleType::float32, "Float32", '<', kSource, ""),
                    "'1e39' is out of range for Float32");
}

TEST(RequireTextSamples, TooFewValuesFailAtTheEndOrAtTheStop) {
  std::istringstream short_text("1 2 3 ");
  EXPECT_FAILS_WITH(require_text_samples(short_text, 4, TextSampleType::int32, "Int32", '<', kSource, ""),
                    "the text data holds 3 values, expected 4");
  std::istringstream stopped("1 2<3 4");
  EXPECT_FAILS_WITH(require_text_samples(stopped, 4, TextSampleType::int32, "Int32", '<', kSource, ""),
                    "the text data holds 2 values, expected 4");
  std::istringstream stopped_after_space("1 2 </DataArray> 3 4");
  EXPECT_FAILS_WITH(require_text_samples(stopped_after_space, 3, TextSampleType::int32, "Int32", '<', kSource, ""),
                    "the text data holds 2 values, expected 3");
  std::istringstream exact("1 2</DataArray>");
  EXPECT_NO_THROW(require_text_samples(exact, 2, TextSampleType::int32, "Int32", '<', kSource, ""));
  std::istringstream empty("");
  EXPECT_FAILS_WITH(require_text_samples(empty, 1, TextSampleType::int32, "Int32", '<', kSource, ""), "holds 0 values");
}

// ---- exact sizes ------------------------------------------------------------------------

TEST(RequireExactSize, SaysByHowMuchEitherWay) {
  EXPECT_NO_THROW(require_exact_size(24, 24, kSource, "x"));
  EXPECT_FAILS_WITH(require_exact_size(32, 24, kSource, "pixel data holds 32 bytes; 3 x 4 need 24"),
                    "pixel data holds 32 bytes; 3 x 4 need 24 (8 bytes too many)");
  EXPECT_FAILS_WITH(require_exact_size(0, std::uint64_t(1) << 40, kSource, "d"), "(1099511627776 bytes short)");
  EXPECT_FAILS_WITH(require_exact_size(std::numeric_limits<std::uint64_t>::max(), 0, kSource, "d"),
                    "(18446744073709551615 bytes too many)");
}

}  // namespace
}  // namespace isomesh::detail
