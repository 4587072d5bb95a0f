#include "datasets/jpeg_structure.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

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
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t size = bytes.size();
  if (size < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) return "not a JPEG file (no SOI marker)";
  size_t offset = 2;
  while (true) {
    if (offset >= size) return "the file ends before the image data (no SOS marker; truncated?)";
    if (bytes[offset] != 0xFF)
      return "byte " + std::to_string(offset) + ": expected a marker (0xFF), found garbage";
    while (offset < size && bytes[offset] == 0xFF) ++offset;  // fill bytes
    if (offset >= size) return "the file ends inside a marker (truncated?)";
    const unsigned char marker = bytes[offset++];
    const size_t at = offset - 2;
    if (marker == kEoi) return "the image ends (EOI) before any image data";
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (offset + 2 > size) return "marker " + Hex(marker) + " at byte " + std::to_string(at) + ": the file ends in its length";
    const size_t length = (size_t{bytes[offset]} << 8) | bytes[offset + 1];
    if (length < 2) return "marker " + Hex(marker) + " at byte " + std::to_string(at) + ": length " + std::to_string(length) + " is below 2";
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
