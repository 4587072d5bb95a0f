#include "datasets/png_structure.h"

#include <zlib.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <vector>

namespace photomodel {
namespace {

constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr uint32_t kMaxChunkLength = 0x7fffffffu;  // the standard's limit, 2^31 - 1

uint32_t BigEndian32(const unsigned char* b) {
  return (uint32_t{b[0]} << 24) | (uint32_t{b[1]} << 16) | (uint32_t{b[2]} << 8) | uint32_t{b[3]};
}

bool IsChunkTypeByte(unsigned char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

// The chunk type as text, non-letters as [hex] (as libpng writes them), for the message.
std::string ChunkTypeText(const unsigned char* type) {
  static const char* kHex = "0123456789abcdef";
  std::string text;
  for (int i = 0; i < 4; ++i) {
    if (IsChunkTypeByte(type[i])) {
      text += static_cast<char>(type[i]);
    } else {
      text += '[';
      text += kHex[type[i] >> 4];
      text += kHex[type[i] & 15];
      text += ']';
    }
  }
  return text;
}

}  // namespace

bool HasPngSignature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 8> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  return in.gcount() == static_cast<std::streamsize>(head.size()) && head == kSignature;
}

std::string PngStructureProblem(const std::string& path, bool headers_only) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  in.seekg(0, std::ios::end);
  const uint64_t size = static_cast<uint64_t>(in.tellg());
  in.seekg(0);
  std::array<unsigned char, 8> signature{};
  in.read(reinterpret_cast<char*>(signature.data()), signature.size());
  if (!in || signature != kSignature) return "not a PNG file (no PNG signature)";

  uint64_t offset = signature.size();
  std::vector<unsigned char> data;
  for (int index = 1;; ++index) {
    const std::string where = "chunk " + std::to_string(index) + " at byte " + std::to_string(offset);
    if (offset == size) return "the file ends after " + std::to_string(index - 1) + " chunk(s) without IEND (truncated?)";
    std::array<unsigned char, 8> header{};  // length, then type
    in.read(reinterpret_cast<char*>(header.data()), header.size());
    if (!in) return where + ": the file ends inside the chunk header (truncated?)";
    const uint32_t length = BigEndian32(header.data());
    const unsigned char* type = header.data() + 4;
    const std::string type_text = ChunkTypeText(type);
    for (int i = 0; i < 4; ++i)
      if (!IsChunkTypeByte(type[i])) return where + ": invalid chunk type \"" + type_text + "\"";
    if (length > kMaxChunkLength) return where + " (" + type_text + "): length " + std::to_string(length) + " exceeds 2^31 - 1";
    if (offset + 12 + length > size)
      return where + " (" + type_text + "): the file ends inside the chunk, " + std::to_string(length) +
             " data bytes announced, " + std::to_string(size - offset - 8) + " left (truncated?)";
    const std::string type_name(reinterpret_cast<const char*>(type), 4);
    if (index == 1 && (type_name != "IHDR" || length != 13))
      return where + ": the first chunk must be IHDR of 13 bytes, found " + type_text + " of " + std::to_string(length);
    if (headers_only && type_name == "IDAT") return "";
    data.resize(length);
    in.read(reinterpret_cast<char*>(data.data()), length);
    std::array<unsigned char, 4> crc_bytes{};
    in.read(reinterpret_cast<char*>(crc_bytes.data()), crc_bytes.size());
    if (!in) return where + " (" + type_text + "): read error";
    uLong crc = crc32(0L, type, 4);
    crc = crc32(crc, data.data(), static_cast<uInt>(length));
    if (static_cast<uint32_t>(crc) != BigEndian32(crc_bytes.data()))
      return where + " (" + type_text + "): CRC mismatch (corrupt data)";
    offset += 12 + uint64_t{length};
    if (type_name == "IEND") return "";
  }
}

}  // namespace photomodel
