// A PNG file's chunk structure, checked before the image is handed to OpenImageIO.
//
// Why: OpenImageIO 2.4's PNG reader lets libpng print its own "libpng error: ..." line on
// stderr for a damaged file, before (or interleaved with) the project's message naming the file
// and what is wrong (issue 14). Walking the chunks first (ISO/IEC 15948, section 5: signature,
// then length, type, data and CRC-32 per chunk, IHDR first, IEND last) refuses a truncated
// file, a garbled chunk or a failed checksum in our words, and libpng never sees it. A file whose
// chunks are sound but whose compressed pixel data is not (valid CRCs over a bad zlib stream,
// which only a crafted file has) still reaches libpng and may still print its line.
#pragma once

#include <string>

namespace photomodel {

// True when the file starts with the 8-byte PNG signature (whatever its extension).
bool HasPngSignature(const std::string& path);

// What is wrong with a PNG file's chunk structure, or "" when it is sound. `headers_only`
// stops at the first IDAT chunk (what a header probe decodes; the chunk must still fit in the
// file, so a truncated file is found without reading it); otherwise every chunk up to IEND
// is walked and its CRC-32 verified.
std::string PngStructureProblem(const std::string& path, bool headers_only);

}  // namespace photomodel
