// surface()'s PNG heightmap as OpenSCAD 2021.01 reads it (surface.cc, with lodepng): the image
// decoded to 8-bit RGBA (palettes and low bit depths expanded, gray copied to R, G and B, 16-bit
// samples cut to their high byte, no gamma correction), each pixel's height
// 100/255 * (0.2126 R + 0.7152 G + 0.0722 B), or 100/255 * (1 - that luminance) with invert (sic:
// OpenSCAD subtracts from 1, not 255), rows numbered from the bottom.
#include <png.h>

#include <csetjmp>
#include <cstring>
#include <vector>

#include "engine/geometry/imports.hpp"

namespace csgeval::geometry {

namespace {

struct Reader {
  const std::string& bytes;
  size_t at = 0;
};

extern "C" void read_from_memory(png_structp png, png_bytep out, png_size_t n) {
  auto* r = static_cast<Reader*>(png_get_io_ptr(png));
  if (r->at + n > r->bytes.size()) png_error(png, "the file ends inside the image");
  std::memcpy(out, r->bytes.data() + r->at, n);
  r->at += n;
}

// libpng's messages stay quiet: a failure becomes OpenSCAD's one warning.
extern "C" void ignore_warning(png_structp, png_const_charp) {}
extern "C" void fail_quietly(png_structp png, png_const_charp) { png_longjmp(png, 1); }

// The 8-bit RGBA pixels, row by row from the top; false when libpng cannot decode the image.
bool decode_rgba8(const std::string& bytes, std::vector<unsigned char>& rgba, unsigned& width, unsigned& height) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, fail_quietly, ignore_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  Reader reader{bytes};
  std::vector<png_bytep> rows;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    return false;
  }
  png_set_read_fn(png, &reader, read_from_memory);
  png_read_info(png, info);
  width = png_get_image_width(png, info);
  height = png_get_image_height(png, info);
  // lodepng's conversion to LCT_RGBA, 8 bits: expand, strip (not scale) 16 bits, gray to RGB,
  // an opaque alpha where there is none; no png_set_gamma, so no gamma correction.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != size_t(width) * 4) png_error(png, "unexpected row size");
  rgba.assign(size_t(width) * height * 4, 0);
  rows.resize(height);
  for (unsigned y = 0; y < height; ++y) rows[y] = rgba.data() + size_t(y) * width * 4;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

bool is_png(const std::string& bytes) {
  static const unsigned char kSignature[8] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a};
  return bytes.size() >= 8 && std::memcmp(bytes.data(), kSignature, 8) == 0;
}

std::map<std::pair<int, int>, double> png_heightmap(const std::string& bytes, bool invert, const std::string& name) {
  std::vector<unsigned char> img;
  unsigned width = 0, height = 0;
  if (!decode_rgba8(bytes, img, width, height)) throw ImportFailure("Can't read PNG image '" + name + "'");  // surface.cc's words
  std::map<std::pair<int, int>, double> data;
  for (unsigned y = 0; y < height; ++y)
    for (unsigned x = 0; x < width; ++x) {
      const size_t i = 4 * (size_t(y) * width + x);
      const double pixel = 0.2126 * img[i] + 0.7152 * img[i + 1] + 0.0722 * img[i + 2];
      data[{int(height - 1 - y), int(x)}] = 100.0 / 255 * (invert ? 1 - pixel : pixel);
    }
  return data;
}

}  // namespace csgeval::geometry
