// Binary and ASCII PGM (netpbm) reading and writing.
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "bench/export/map_io.hpp"

namespace mwf::exporter {
namespace {

// A cursor over a PGM file's bytes that reads header tokens (skipping whitespace and comments).
struct Cursor {
  const std::string& path;
  const std::string& data;
  std::size_t pos = 0;

  [[noreturn]] void Fail(const std::string& what) const {
    throw ExportError(path + ": byte " + std::to_string(pos) + ": " + what);
  }
  void SkipSpaceAndComments() {
    while (pos < data.size()) {
      const unsigned char c = static_cast<unsigned char>(data[pos]);
      if (c == '#') {
        while (pos < data.size() && data[pos] != '\n') ++pos;
      } else if (std::isspace(c)) {
        ++pos;
      } else {
        return;
      }
    }
  }
  long Number(const char* what) {
    SkipSpaceAndComments();
    const std::size_t start = pos;
    long v = 0;
    while (pos < data.size() && std::isdigit(static_cast<unsigned char>(data[pos]))) {
      v = v * 10 + (data[pos] - '0');
      if (v > 1000000000L) Fail(std::string("number too large for ") + what);
      ++pos;
    }
    if (pos == start) {
      pos = start;
      Fail(std::string("expected ") + what + (pos < data.size() ? "" : ", got end of file"));
    }
    return v;
  }
};

}  // namespace

void WritePgm(const GreyImage& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height)
    throw ExportError(path + ": image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                      " does not match its " + std::to_string(image.pixels.size()) + " pixels");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw ExportError(path + ": cannot open for writing: " + std::strerror(errno));
  std::fprintf(f, "P5\n# mwf map\n%d %d\n255\n", image.width, image.height);
  const std::size_t n = std::fwrite(image.pixels.data(), 1, image.pixels.size(), f);
  const bool closed = std::fclose(f) == 0;
  if (n != image.pixels.size() || !closed) throw ExportError(path + ": write failed");
}

// Trailing data: netpbm defines a PGM file as "a sequence of one or more PGM images ... no data,
// delimiters, or padding before, after, or between images", and map_server maps are a single image, so
// anything after the raster is an error — it is what a header whose width or height is smaller than
// the data looks like. Tolerated: one whitespace byte after a raw (P5) raster (a newline appended by an
// editor or a careless writer), any whitespace after a plain (P2) raster (its lines end in newlines).
GreyImage ReadPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ExportError(path + ": cannot open: " + std::strerror(errno));
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Cursor cur{path, data};
  if (data.size() < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '2'))
    cur.Fail("expected a PGM magic 'P5' or 'P2'");
  const bool binary = data[1] == '5';
  cur.pos = 2;
  GreyImage img;
  const long w = cur.Number("the image width");
  const long h = cur.Number("the image height");
  const long maxval = cur.Number("the maximum grey value");
  if (w < 1 || h < 1 || w * h > 400000000L) cur.Fail("image size " + std::to_string(w) + "x" + std::to_string(h) + " is not in 1..4e8 pixels");
  if (maxval < 1 || maxval > 255) cur.Fail("maximum grey value " + std::to_string(maxval) + " is not in 1..255 (16-bit PGM unsupported)");
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  img.pixels.resize(n);
  if (binary) {
    if (cur.pos >= data.size() || !std::isspace(static_cast<unsigned char>(data[cur.pos])))
      cur.Fail("expected one whitespace byte before the pixel data");
    ++cur.pos;
    if (data.size() - cur.pos < n)
      cur.Fail("truncated pixel data: " + std::to_string(n) + " bytes expected, " +
               std::to_string(data.size() - cur.pos) + " present");
    for (std::size_t i = 0; i < n; ++i) {
      const long v = static_cast<unsigned char>(data[cur.pos + i]);
      if (v > maxval) {
        cur.pos += i;
        cur.Fail("pixel value " + std::to_string(v) + " exceeds the maximum " + std::to_string(maxval));
      }
      img.pixels[i] = static_cast<std::uint8_t>(maxval == 255 ? v : (v * 255 + maxval / 2) / maxval);
    }
    cur.pos += n;
    // At most one whitespace byte (a newline some tools append) may follow the raster.
    if (cur.pos < data.size() && std::isspace(static_cast<unsigned char>(data[cur.pos]))) ++cur.pos;
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const long v = cur.Number("a pixel value");
      if (v > maxval) cur.Fail("pixel value " + std::to_string(v) + " exceeds the maximum " + std::to_string(maxval));
      img.pixels[i] = static_cast<std::uint8_t>(maxval == 255 ? v : (v * 255 + maxval / 2) / maxval);
    }
    // Plain PGM values are whitespace-separated text: any whitespace may end the file.
    while (cur.pos < data.size() && std::isspace(static_cast<unsigned char>(data[cur.pos]))) ++cur.pos;
  }
  if (cur.pos < data.size())
    cur.Fail(std::to_string(data.size() - cur.pos) + " bytes after the " + std::to_string(w) + "x" + std::to_string(h) +
             " image's pixel data (a header height or width smaller than the data, or trailing garbage); "
             "expected the file to end");
  return img;
}

}  // namespace mwf::exporter
