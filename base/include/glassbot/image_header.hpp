// The size an image file claims, read from its header before any decoder runs, so that a file
// claiming more pixels than memory holds (a decompression bomb) is refused instead of decoded.
// Covers the formats glassbot reads: PNG, JPEG, BMP and PNM (P1-P6).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "glassbot/error.hpp"

namespace glassbot {

// The largest image glassbot decodes: 100 megapixels (300 MB as 8-bit BGR), more than any camera
// of the paper's kind makes; the detector analyses at 640 px width anyway.
inline constexpr std::int64_t kMaxImagePixels = 100'000'000;

struct ImageHeader {
  const char* format = "";  // "PNG", "JPEG", "BMP", "PNM"
  std::int64_t width = 0, height = 0;
};

namespace internal {

inline std::uint32_t BigEndian(std::string_view b, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}
inline std::int64_t LittleEndian(std::string_view b, std::size_t at, int bytes, bool is_signed) {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  if (is_signed && bytes == 4) return static_cast<std::int32_t>(v);
  if (is_signed && bytes == 2) return static_cast<std::int16_t>(v);
  return v;
}

// JPEG: the first start-of-frame segment (SOF0-SOF15 but DHT, JPG, DAC) holds height and width.
inline std::optional<ImageHeader> JpegHeader(std::string_view b) {
  std::size_t at = 2;
  while (at + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[at]) != 0xFF) return std::nullopt;
    const unsigned marker = static_cast<unsigned char>(b[at + 1]);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // no length
      at += 2;
      continue;
    }
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end, or scan before a frame
    const std::uint32_t length = BigEndian(b, at + 2, 2);
    if (length < 2) return std::nullopt;
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 &&
                       marker != 0xCC;
    if (frame) {
      if (at + 9 > b.size() || length < 7) return std::nullopt;
      return ImageHeader{"JPEG", BigEndian(b, at + 7, 2), BigEndian(b, at + 5, 2)};
    }
    at += 2 + length;
  }
  return std::nullopt;
}

// PNM: magic, then width and height as decimal text, with # comments between tokens.
inline std::optional<ImageHeader> PnmHeader(std::string_view b) {
  std::size_t at = 2;
  std::int64_t values[2] = {0, 0};
  for (std::int64_t& value : values) {
    while (at < b.size()) {
      const char c = b[at];
      if (c == '#') {
        while (at < b.size() && b[at] != '\n' && b[at] != '\r') ++at;
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
        ++at;
      } else {
        break;
      }
    }
    const std::size_t start = at;
    while (at < b.size() && b[at] >= '0' && b[at] <= '9' && at - start < 12)
      value = value * 10 + (b[at++] - '0');
    if (at == start) return std::nullopt;
  }
  return ImageHeader{"PNM", values[0], values[1]};
}

}  // namespace internal

// The format and size the bytes claim; nullopt when they are none of the formats above or their
// header is cut short.
inline std::optional<ImageHeader> ReadImageHeader(std::string_view b) {
  using internal::BigEndian;
  using internal::LittleEndian;
  if (b.size() >= 24 && b.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8) &&
      b.substr(12, 4) == "IHDR")
    return ImageHeader{"PNG", BigEndian(b, 16, 4), BigEndian(b, 20, 4)};
  if (b.size() >= 4 && static_cast<unsigned char>(b[0]) == 0xFF &&
      static_cast<unsigned char>(b[1]) == 0xD8)
    return internal::JpegHeader(b);
  if (b.size() >= 26 && b.substr(0, 2) == "BM") {
    const std::int64_t info = LittleEndian(b, 14, 4, false);
    if (info == 12) return ImageHeader{"BMP", LittleEndian(b, 18, 2, false), LittleEndian(b, 20, 2, false)};
    if (info >= 40) {
      const std::int64_t height = LittleEndian(b, 22, 4, true);  // < 0: rows top-down
      return ImageHeader{"BMP", LittleEndian(b, 18, 4, true), height < 0 ? -height : height};
    }
    return std::nullopt;
  }
  if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6') return internal::PnmHeader(b);
  return std::nullopt;
}

// Throws Error naming `path` unless the bytes are a PNG, JPEG, BMP or PNM image of at least one
// pixel and at most kMaxImagePixels.
inline ImageHeader CheckImageHeader(const std::string& path, std::string_view bytes) {
  const std::optional<ImageHeader> header = ReadImageHeader(bytes);
  if (!header)
    throw Error(path + ": not an image glassbot reads (PNG, JPEG, BMP or PNM), or its header is cut short");
  const std::string size = std::to_string(header->width) + "x" + std::to_string(header->height);
  if (header->width <= 0 || header->height <= 0)
    throw Error(path + ": " + header->format + " header claims " + size + " pixels");
  if (header->width > kMaxImagePixels / header->height)
    throw Error(path + ": " + header->format + " image of " + size +
                " pixels is more than the 100 megapixels glassbot decodes; scale it down first");
  return *header;
}

}  // namespace glassbot
