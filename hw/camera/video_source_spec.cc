#include "hw/camera/video_source_spec.h"

#include <cctype>
#include <regex>

#include "engine/error.h"

namespace photomodel {
namespace {

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

bool AllDigits(const std::string& text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

VideoSourceSpec Device(const std::string& target, const std::string& where) {
  VideoSourceSpec spec;
  spec.kind = VideoSourceKind::kV4l2Device;
  spec.target = target;
  if (AllDigits(target)) {
    spec.device_index = std::stoi(target);
  } else if (StartsWith(target, "/dev/video") && AllDigits(target.substr(10))) {
    spec.device_index = std::stoi(target.substr(10));
  } else if (!StartsWith(target, "/dev/")) {
    throw InputError(where, "\"" + target + "\": expected a V4L2 device number or /dev/videoN");
  }
  return spec;
}

}  // namespace

std::string ToString(VideoSourceKind kind) {
  switch (kind) {
    case VideoSourceKind::kV4l2Device:
      return "v4l2";
    case VideoSourceKind::kGStreamer:
      return "gst";
    case VideoSourceKind::kImageSequence:
      return "images";
    case VideoSourceKind::kVideoFile:
      return "file";
  }
  return "?";
}

std::string VideoSourceSpec::ToString() const { return photomodel::ToString(kind) + ":" + target; }

int VideoSourceSpec::ApiPreference() const {
  switch (kind) {
    case VideoSourceKind::kV4l2Device:
      return cv::CAP_V4L2;
    case VideoSourceKind::kGStreamer:
      return cv::CAP_GSTREAMER;
    case VideoSourceKind::kImageSequence:
      return cv::CAP_IMAGES;
    case VideoSourceKind::kVideoFile:
      return cv::CAP_ANY;
  }
  return cv::CAP_ANY;
}

VideoSourceSpec ParseVideoSourceSpec(const std::string& text, const std::string& where) {
  if (text.empty())
    throw InputError(where,
                     "empty video source: expected e.g. v4l2:0, gst:PIPELINE, "
                     "images:left_%02d.png or file:NAME");
  const auto colon = text.find(':');
  if (colon != std::string::npos && colon > 1) {  // "C:..." is not a prefix
    const std::string prefix = text.substr(0, colon);
    const std::string rest = text.substr(colon + 1);
    if (rest.empty())
      throw InputError(where, "\"" + text + "\": nothing after \"" + prefix + ":\"");
    if (prefix == "v4l2") return Device(rest, where);
    if (prefix == "gst") return {VideoSourceKind::kGStreamer, rest, -1};
    if (prefix == "images") return {VideoSourceKind::kImageSequence, rest, -1};
    if (prefix == "file") return {VideoSourceKind::kVideoFile, rest, -1};
    if (prefix.find_first_of("/. !") == std::string::npos) {
      throw InputError(where, "\"" + text + "\": unknown source prefix \"" + prefix +
                                  "\", expected v4l2:, gst:, images: or file:");
    }
  }
  if (AllDigits(text) || StartsWith(text, "/dev/video")) return Device(text, where);
  if (text.find(" ! ") != std::string::npos) return {VideoSourceKind::kGStreamer, text, -1};
  static const std::regex kPrintfField("%0?[0-9]*d");
  if (std::regex_search(text, kPrintfField)) return {VideoSourceKind::kImageSequence, text, -1};
  return {VideoSourceKind::kVideoFile, text, -1};
}

void OpenVideoCapture(const VideoSourceSpec& spec, const std::string& where,
                      cv::VideoCapture* capture) {
  bool opened = false;
  try {
    if (spec.kind == VideoSourceKind::kV4l2Device && spec.device_index >= 0) {
      opened = capture->open(spec.device_index, spec.ApiPreference());
    } else {
      opened = capture->open(spec.target, spec.ApiPreference());
    }
  } catch (const cv::Exception& e) {
    throw InputError(where, spec.ToString() + ": OpenCV failed to open it: " + e.what());
  }
  if (!opened || !capture->isOpened()) {
    std::string hint;
    if (spec.kind == VideoSourceKind::kGStreamer) {
      hint = " (is OpenCV built with GStreamer and does the pipeline end in appsink?)";
    } else if (spec.kind == VideoSourceKind::kImageSequence) {
      hint = " (no file matches the pattern's first indices?)";
    } else if (spec.kind == VideoSourceKind::kV4l2Device) {
      hint = " (device present and not in use?)";
    }
    throw InputError(where, "cannot open " + spec.ToString() + hint);
  }
}

}  // namespace photomodel
