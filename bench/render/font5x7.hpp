// Private to bench/render: a 5×7 pixel bitmap font (letters, digits, common signs).
#pragma once

#include <array>
#include <cstdint>

namespace mwf::render::font {

inline constexpr int kWidth = 5;
inline constexpr int kHeight = 7;
inline constexpr int kAdvance = 6;  // glyph width + 1 px spacing

// Rows top to bottom, bit 4 = leftmost column. nullptr when the character has no glyph.
const std::array<std::uint8_t, kHeight>* Glyph(char c);

}  // namespace mwf::render::font
