#include "datasets/jpeg_structure.h"

#include <cstdint>
#include <cstdio>
#include <fstream>

namespace photomodel {
namespace {

constexpr unsigned char kApp13 = 0xED, kSos = 0xDA, kEoi = 0xD9;

std::string Hex(unsigned char marker) {
  char text[8];
  std::snprintf(text, sizeof(text), "0xFF%02X", marker);
  return text;
}

}  // namespace

bool HasJpegSignature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[3] = {};
  in.read(reinterpret_cast<char*>(head), 3);
  return in.gcount() == 3 && head[0] == 0xFF && head[1] == 0xD8 && head[2] == 0xFF;
}

std::string JpegStructureProblem(const std::string& path) {
  // Only the segments before the coded data are read: each header, then a seek past its data.
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  in.seekg(0, std::ios::end);
  const uint64_t size = static_cast<uint64_t>(in.tellg());
  in.seekg(0);
  auto byte_at = [&](uint64_t offset) -> int {  // -1 past the end
    if (offset >= size) return -1;
    in.seekg(static_cast<std::streamoff>(offset));
    return in.get();
  };
  if (byte_at(0) != 0xFF || byte_at(1) != 0xD8) return "not a JPEG file (no SOI marker)";
  uint64_t offset = 2;
  while (true) {
    if (offset >= size) return "the file ends before the image data (no SOS marker; truncated?)";
    if (byte_at(offset) != 0xFF)
      return "byte " + std::to_string(offset) + ": expected a marker (0xFF), found garbage";
    while (byte_at(offset) == 0xFF) ++offset;  // fill bytes
    const int marker_byte = byte_at(offset++);
    if (marker_byte < 0) return "the file ends inside a marker (truncated?)";
    const auto marker = static_cast<unsigned char>(marker_byte);
    const uint64_t at = offset - 2;
    if (marker == kEoi) return "the image ends (EOI) before any image data";
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    const int high = byte_at(offset), low = byte_at(offset + 1);
    if (high < 0 || low < 0)
      return "marker " + Hex(marker) + " at byte " + std::to_string(at) + ": the file ends in its length";
    const uint64_t length = (uint64_t(high) << 8) | uint64_t(low);
    if (length < 2)
      return "marker " + Hex(marker) + " at byte " + std::to_string(at) + ": length " + std::to_string(length) + " is below 2";
    if (offset + length > size)
      return "marker " + Hex(marker) + " at byte " + std::to_string(at) + ": its " + std::to_string(length) +
             "-byte segment runs past the end of the file (truncated?)";
    if (marker == kApp13)
      return "an APP13 (IPTC/Photoshop) metadata segment at byte " + std::to_string(at) +
             " is not read (OpenImageIO 2.4 mis-parses a malformed one); save the image without "
             "its IPTC metadata";
    if (marker == kSos) return "";
    offset += length;
  }
}

}  // namespace photomodel
