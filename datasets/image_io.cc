#include "datasets/image_io.h"

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "datasets/jpeg_structure.h"
#include "datasets/png_structure.h"
#include "engine/error.h"
#include "engine/input_file.h"

namespace photomodel {
namespace {

// The structural checks made before OpenImageIO sees the file (datasets/png_structure.h,
// jpeg_structure.h): "" when sound or of another format, else the message after the path.
std::string PreDecodeProblem(const std::string& path, bool headers_only) {
  if (HasPngSignature(path)) {
    const std::string problem = PngStructureProblem(path, headers_only);
    if (!problem.empty()) return "cannot decode image (damaged PNG: " + problem + ")";
  } else if (HasJpegSignature(path)) {
    const std::string problem = JpegStructureProblem(path);
    if (!problem.empty()) return "cannot decode image (JPEG: " + problem + ")";
  }
  return "";
}

}  // namespace

cv::Mat ReadImageRaw(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "image file not found");
  // A FIFO would block the decoder, /dev/zero never end (engine/input_file.h).
  if (RequireRegularInput(path, InputKind::kImage) == 0) throw InputError(path, "image file is empty");
  if (const std::string problem = PreDecodeProblem(path, /*headers_only=*/false); !problem.empty())
    throw InputError(path, problem);
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    throw InputError(path, "cannot decode image (" + OIIO::geterror() + ")");
  }
  const OIIO::ImageSpec& spec = in->spec();
  const int channels = spec.nchannels;
  if (spec.width <= 0 || spec.height <= 0 || channels < 1 || channels > 4 || channels == 2)
    throw InputError(path, "unsupported image layout: " + std::to_string(channels) + " channels");
  // A corrupt header can claim any size, and the whole image is allocated before decoding (a
  // 4x4 TIFF patched to claim 60000x60000 pixels took 21 GB of memory).
  if (static_cast<int64_t>(spec.width) * spec.height > kMaxImagePixels)
    throw InputError(path, "image of " + std::to_string(spec.width) + "x" +
                               std::to_string(spec.height) + " pixels exceeds the limit of " +
                               std::to_string(kMaxImagePixels / 1000000) +
                               " megapixels (corrupt header?)");
  const bool sixteen = spec.format.size() > 1;
  const int depth = sixteen ? CV_16U : CV_8U;
  cv::Mat image(spec.height, spec.width, CV_MAKETYPE(depth, channels));
  const bool ok = in->read_image(0, 0, 0, channels, sixteen ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8,
                                 image.data);
  const std::string error = in->geterror();
  in->close();
  if (!ok) throw InputError(path, "cannot read image data (truncated or corrupt): " + error);
  return image;
}

cv::Mat ReadImageRgb8(const std::string& path) {
  cv::Mat raw = ReadImageRaw(path);
  if (raw.depth() == CV_16U) raw.convertTo(raw, CV_8U, 1.0 / 257.0);
  cv::Mat rgb;
  switch (raw.channels()) {
    case 1: cv::merge(std::vector<cv::Mat>{raw, raw, raw}, rgb); break;
    case 3: rgb = raw; break;
    case 4: {
      std::vector<cv::Mat> planes;
      cv::split(raw, planes);
      planes.pop_back();
      cv::merge(planes, rgb);
      break;
    }
    default: throw InputError(path, "unsupported channel count");
  }
  return rgb;
}

void WriteImage(const std::string& path, const cv::Mat& image) {
  if (image.empty()) throw InputError(path, "refusing to write an empty image");
  if (image.depth() != CV_8U && image.depth() != CV_16U)
    throw InputError(path, "only 8- or 16-bit images can be written");
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError(path, "no writer for this file type (" + OIIO::geterror() + ")");
  const OIIO::TypeDesc type = image.depth() == CV_16U ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(image.cols, image.rows, image.channels(), type);
  cv::Mat contiguous = image.isContinuous() ? image : image.clone();
  if (!out->open(path, spec)) throw InputError(path, "cannot open for writing: " + out->geterror());
  if (!out->write_image(type, contiguous.data)) throw InputError(path, "write failed: " + out->geterror());
  if (!out->close()) throw InputError(path, "close failed (disk full?): " + out->geterror());
}

}  // namespace photomodel

namespace photomodel {

bool ProbeImage(const std::string& path, int* width, int* height, int* channels, std::string* error) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    *error = "image file not found";
    return false;
  }
  try {
    if (RequireRegularInput(path, InputKind::kImage) == 0) {
      *error = "image file is empty";
      return false;
    }
  } catch (const InputError& e) {  // "PATH: what": the caller names the path
    *error = e.what();
    if (error->rfind(path + ": ", 0) == 0) error->erase(0, path.size() + 2);
    return false;
  }
  if (std::string problem = PreDecodeProblem(path, /*headers_only=*/true); !problem.empty()) {
    *error = std::move(problem);
    return false;
  }
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    *error = "cannot decode image (" + OIIO::geterror() + ")";
    return false;
  }
  *width = in->spec().width;
  *height = in->spec().height;
  *channels = in->spec().nchannels;
  in->close();
  return true;
}

}  // namespace photomodel
