#pragma once

// A built-in 5 x 7 pixel font for labels drawn as quads: no font files, no
// FreeType, the same pixels everywhere.

#include <array>
#include <cstdint>
#include <string>

namespace wb {
namespace internal {

constexpr int kGlyphColumns = 5;
constexpr int kGlyphRows = 7;
// Horizontal advance per character and line height, in font pixels (before scale).
constexpr int kGlyphAdvance = 6;
constexpr int kLineHeight = 9;

// Row r (0 = top) of a glyph; bit 4 is the leftmost column.
using Glyph = std::array<uint8_t, kGlyphRows>;

// The glyph of 'c': digits, A-Z, a-z and " .,:;-+/()[]_%=#?!'*<>"; any other
// character is drawn as '?'.
const Glyph& GlyphFor(char c);

// Font pixels by which the glyph of 'c' is drawn below the others (2 for the
// descenders g, p, q, y; 0 otherwise). kLineHeight leaves room for them.
int GlyphDescent(char c);

// Width in screen pixels of 'text' drawn with 'scale' screen pixels per font pixel
// (no trailing gap).
int TextWidthPx(const std::string& text, int scale);

}  // namespace internal
}  // namespace wb
