// RGBA images and PNG files (libpng). Rows are stored top row first, 4 bytes per pixel.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mwf::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An 8-bit RGBA colour (alpha 255 = opaque).
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};

namespace colors {
inline constexpr Rgba kWhite{255, 255, 255, 255};
inline constexpr Rgba kBlack{0, 0, 0, 255};
inline constexpr Rgba kGrey{160, 160, 160, 255};
inline constexpr Rgba kLightGrey{205, 205, 205, 255};
inline constexpr Rgba kRed{220, 0, 0, 255};
inline constexpr Rgba kBlue{0, 0, 220, 255};
inline constexpr Rgba kGreen{0, 160, 0, 255};
inline constexpr Rgba kOrange{255, 140, 0, 255};
inline constexpr Rgba kMagenta{200, 0, 200, 255};
inline constexpr Rgba kCyan{0, 170, 200, 255};
inline constexpr Rgba kTransparent{0, 0, 0, 0};
}  // namespace colors

// A fixed palette of distinguishable colours for ids (people, tracks): entry id mod palette size.
Rgba PaletteColor(int id);

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, top row first

  Image() = default;
  Image(int w, int h, Rgba fill = colors::kWhite);
  // Pixel (x right, y down from the top-left corner); requires 0 <= x < width, 0 <= y < height.
  Rgba At(int x, int y) const;
  void Set(int x, int y, Rgba c);
};

// PNG bytes of an image (8-bit RGBA, no timestamps or text chunks: same image → same bytes).
std::vector<std::uint8_t> EncodePng(const Image& image);
// Writes EncodePng(image) to `path`; throws RenderError naming the path on failure.
void WritePng(const Image& image, const std::string& path);
// Reads any 8-bit or 16-bit PNG as RGBA; throws RenderError naming the path on failure.
Image ReadPng(const std::string& path);

}  // namespace mwf::render
