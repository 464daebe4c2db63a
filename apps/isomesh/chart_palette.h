#pragma once
// The colours and markers of the chart series (chart.cpp), in the order the
// series are first named in a chart: each name keeps its style in every panel
// and in the shared legend. Colours are far from each other, from black (text,
// frames) and from grey (the grid); the tests look for them by value.
#include <array>
#include <cstddef>
#include <cstdint>

namespace isomesh::cli {

struct ChartColour {
  std::uint8_t r, g, b;
};

inline constexpr std::array<ChartColour, 12> kChartColours = {{
    {0x1f, 0x77, 0xb4},  // blue
    {0xff, 0x7f, 0x0e},  // orange
    {0x2c, 0xa0, 0x2c},  // green
    {0xd6, 0x27, 0x28},  // red
    {0x94, 0x67, 0xbd},  // purple
    {0x8c, 0x56, 0x4b},  // brown
    {0xe3, 0x77, 0xc2},  // pink
    {0xbc, 0xbd, 0x22},  // olive
    {0x17, 0xbe, 0xcf},  // cyan
    {0x00, 0x00, 0x80},  // navy
    {0xff, 0x00, 0xff},  // magenta
    {0x80, 0x00, 0x00},  // maroon
}};

// gnuplot point types: filled circle, square, triangles up and down, diamond,
// pentagon, then the open ones, then + x *. Beyond the colours' count the
// colours repeat with another dash pattern and marker.
inline constexpr std::array<int, 15> kChartPoints = {7, 5, 9, 11, 13, 15, 6, 4, 8, 10, 12, 14, 1, 2, 3};

}  // namespace isomesh::cli
