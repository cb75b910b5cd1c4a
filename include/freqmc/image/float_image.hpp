// SPDX-License-Identifier: MIT
// freqmc/image/float_image.hpp — float images from and to files, so that an error image
// from any renderer can be analysed: the Portable Float Map (PFM), which pbrt, Mitsuba
// and most renderers write.
//
// PFM: the line "Pf" (one channel) or "PF" (three), the line "width height", the line of
// a scale whose sign gives the byte order (negative: little-endian), one whitespace
// byte, then width·height·channels 32-bit floats, rows from the bottom of the image up.
// In memory rows run from the top down (as displayed), pixel (x, y) channel c at
// (y·width + x)·channels + c; an error image of P² pixels is channel(c) with x = j_0 and
// y = j_1. Reading checks everything a malformed file can get wrong and says which; writing
// goes to a temporary file renamed into place, so a failure leaves no partial file.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "freqmc/core/error.hpp"

namespace freqmc {

/// A float image (see the file comment).
struct FloatImage {
  /// Pixels per row.
  std::size_t width = 0;
  /// Rows.
  std::size_t height = 0;
  /// 1 or 3.
  std::size_t channels = 1;
  /// width·height·channels values, rows from the top down, channels interleaved.
  std::vector<float> data;

  /// One channel as doubles, x fastest, rows from the top down: the layout of an
  /// image of the library (j_0 = x, j_1 = y).
  /// @param c the channel, < channels.
  /// @pre c < channels (throws freqmc::invalid_argument).
  /// @return width·height values.
  std::vector<double> channel(std::size_t c) const {
    if (c >= channels) detail::fail("channel ", c, " of an image of ", channels, " channels does not exist");
    std::vector<double> out(width * height);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<double>(data[i * channels + c]);
    return out;
  }
};

namespace detail {

inline bool little_endian_host() noexcept {
  const std::uint32_t one = 1;
  unsigned char byte = 0;
  std::memcpy(&byte, &one, 1);
  return byte == 1;
}

/// The next whitespace-separated token of a PFM header, or fails naming the file.
inline std::string pfm_token(std::istream& in, const std::string& path, const char* what) {
  std::string token;
  if (!(in >> token)) fail("the PFM file ", path, " ends before its ", what);
  return token;
}

}  // namespace detail

/// Reads a PFM image from a stream (see the file comment).
/// @param in the bytes, opened in binary mode.
/// @param path the name the errors give it (the file's path).
/// @pre a well-formed PFM of finite values, and nothing after it (throws
///      freqmc::invalid_argument naming `path` and what is wrong: the magic line, the size,
///      the scale, a truncated body, a value that is not finite, bytes past the end).
/// @return the image, rows from the top down.
inline FloatImage read_pfm(std::istream& in, const std::string& path) {
  FloatImage image;
  const std::string magic = detail::pfm_token(in, path, "magic line");
  if (magic == "Pf")
    image.channels = 1;
  else if (magic == "PF")
    image.channels = 3;
  else
    detail::fail("the PFM file ", path, " starts with '", magic, "', not 'Pf' or 'PF'");
  const std::string w = detail::pfm_token(in, path, "width"), h = detail::pfm_token(in, path, "height");
  auto parse_size = [&](const std::string& s, const char* what) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
      detail::fail("the PFM file ", path, "'s ", what, " '", s, "' is not a size from 1 to 999999999");
    const auto v = static_cast<std::size_t>(std::stoul(s));
    if (v == 0) detail::fail("the PFM file ", path, "'s ", what, " is 0");
    return v;
  };
  image.width = parse_size(w, "width");
  image.height = parse_size(h, "height");
  const std::string scale_text = detail::pfm_token(in, path, "scale");
  char* end = nullptr;
  const double scale = std::strtod(scale_text.c_str(), &end);
  if (end == scale_text.c_str() || *end != '\0' || !std::isfinite(scale) || scale == 0.0)
    detail::fail("the PFM file ", path, "'s scale '", scale_text, "' is not a finite nonzero number");
  if (in.get() == EOF) detail::fail("the PFM file ", path, " ends after its header");
  const std::size_t count = image.width * image.height * image.channels;
  if (count > (std::size_t{1} << 31))
    detail::fail("the PFM file ", path, " says ", image.width, " × ", image.height, ", past 2^31 values");
  // Where the stream can tell its size, a body too short or too long is refused before the
  // allocation (a header that lies about the size allocates nothing).
  const std::streampos body = in.tellg();
  if (body != std::streampos(-1) && in.seekg(0, std::ios::end)) {
    const auto available = static_cast<std::uint64_t>(in.tellg() - body);
    in.seekg(body);
    if (available < count * sizeof(float))
      detail::fail("the PFM file ", path, " is truncated: ", available, " bytes of ", count * sizeof(float), " for ",
                   image.width, " × ", image.height, " × ", image.channels);
    if (available > count * sizeof(float))
      detail::fail("the PFM file ", path, " has bytes past its ", count, " values");
  }
  in.clear();
  std::vector<float> rows(count);
  in.read(reinterpret_cast<char*>(rows.data()), static_cast<std::streamsize>(count * sizeof(float)));
  if (static_cast<std::size_t>(in.gcount()) != count * sizeof(float))
    detail::fail("the PFM file ", path, " is truncated: ", in.gcount(), " bytes of ", count * sizeof(float),
                 " for ", image.width, " × ", image.height, " × ", image.channels);
  if (in.peek() != EOF) detail::fail("the PFM file ", path, " has bytes past its ", count, " values");
  const bool swap = (scale < 0.0) != detail::little_endian_host();
  image.data.resize(count);
  const std::size_t row = image.width * image.channels;
  for (std::size_t y = 0; y < image.height; ++y)
    for (std::size_t i = 0; i < row; ++i) {
      float v = rows[(image.height - 1 - y) * row + i];  // the file's rows run upwards
      if (swap) {
        unsigned char b[4];
        std::memcpy(b, &v, 4);
        const unsigned char r[4] = {b[3], b[2], b[1], b[0]};
        std::memcpy(&v, r, 4);
      }
      if (!std::isfinite(v))
        detail::fail("the PFM file ", path, "'s pixel (", i / image.channels, ", ", y, ") channel ",
                     i % image.channels, " is ", v, ", not finite");
      image.data[y * row + i] = v;
    }
  return image;
}

/// Reads a PFM file (see the file comment).
/// @param path the file.
/// @pre the file exists and is a well-formed PFM of finite values (throws
///      freqmc::invalid_argument naming the file and what is wrong, as the stream reader).
/// @return the image, rows from the top down.
inline FloatImage read_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) detail::fail("cannot open the PFM file ", path);
  return read_pfm(in, path);
}

namespace detail {

/// Refuses an image that is not 1 or 3 channels of width·height·channels values.
inline void check_float_image(const FloatImage& image) {
  if (image.channels != 1 && image.channels != 3) fail("a PFM image has 1 or 3 channels, not ", image.channels);
  if (image.width == 0 || image.height == 0) fail("a PFM image needs at least one pixel");
  if (image.data.size() != image.width * image.height * image.channels)
    fail("a ", image.width, " × ", image.height, " × ", image.channels, " image has ",
         image.width * image.height * image.channels, " values, not ", image.data.size());
}

}  // namespace detail

/// Writes a PFM image to a stream in the host's byte order.
/// @param out the stream, opened in binary mode.
/// @param image the image, rows from the top down.
/// @pre 1 or 3 channels, width and height ≥ 1, data.size() = width·height·channels
///      (throws freqmc::invalid_argument).
inline void write_pfm(std::ostream& out, const FloatImage& image) {
  detail::check_float_image(image);
  out << (image.channels == 1 ? "Pf" : "PF") << '\n'
      << image.width << ' ' << image.height << '\n'
      << (detail::little_endian_host() ? "-1.0" : "1.0") << '\n';
  const std::size_t row = image.width * image.channels;
  for (std::size_t y = image.height; y-- > 0;)
    out.write(reinterpret_cast<const char*>(image.data.data() + y * row), static_cast<std::streamsize>(row * sizeof(float)));
}

/// Writes a PFM file in the host's byte order, through a temporary file renamed into
/// place (no partial file on failure).
/// @param path the file.
/// @param image the image, rows from the top down.
/// @pre 1 or 3 channels, width and height ≥ 1, data.size() = width·height·channels
///      (throws freqmc::invalid_argument); the file can be written (throws
///      freqmc::invalid_argument naming it).
inline void write_pfm(const std::string& path, const FloatImage& image) {
  detail::check_float_image(image);
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) detail::fail("cannot write the PFM file ", temporary);
    write_pfm(out, image);
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      detail::fail("writing the PFM file ", temporary, " failed");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    detail::fail("cannot rename ", temporary, " to ", path);
  }
}

}  // namespace freqmc
