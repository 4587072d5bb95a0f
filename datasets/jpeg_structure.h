// A JPEG file's marker segments, checked before the image is handed to OpenImageIO.
//
// Why: OpenImageIO 2.4's JPEG reader parses IPTC metadata (the APP13 "Photoshop 3.0" segment)
// with a heap over-read on a malformed one (found by tests/fuzz/image_fuzzer under ASan:
// decode_iptc_iim reading past its buffer). Camera and calibration JPEGs carry none, so a file
// with an APP13 segment is refused in our words before the library parses it, as is a file whose
// segments run past its end. ISO/IEC 10918-1, Annex B: SOI, then marker segments (0xFF, a marker
// byte, a 2-byte big-endian length that counts itself) up to SOS, after which the coded data follow.
#pragma once

#include <string>

namespace photomodel {

// True when the file starts with the JPEG SOI marker (0xFF 0xD8 0xFF).
bool HasJpegSignature(const std::string& path);

// What is wrong with a JPEG file's marker segments before its coded data, or "" when they are
// sound (the coded data themselves are left to the decoder).
std::string JpegStructureProblem(const std::string& path);

}  // namespace photomodel
