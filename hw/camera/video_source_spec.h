// What one camera of a live stereo pair is: a V4L2 device, a GStreamer pipeline, a video file or
// an image sequence, parsed from one text so a command line can name it (`--live LEFT,RIGHT`).
//
//   "v4l2:0", "/dev/video0", "0"              V4L2 device (cv::CAP_V4L2)
//   "gst:videotestsrc ! videoconvert ! appsink"  GStreamer pipeline (cv::CAP_GSTREAMER); a text
//   with
//                                              " ! " is taken as a pipeline without the prefix
//   "images:left_%02d.png", "left_%02d.png"    image sequence (cv::CAP_IMAGES); a text with a
//                                              printf-style %d field is a sequence
//   "file:run.avi", "run.avi"                  video file (any backend that opens it)
#pragma once

#include <opencv2/videoio.hpp>
#include <string>

namespace photomodel {

enum class VideoSourceKind { kV4l2Device, kGStreamer, kImageSequence, kVideoFile };

std::string ToString(VideoSourceKind kind);

struct VideoSourceSpec {
  VideoSourceKind kind = VideoSourceKind::kVideoFile;
  std::string target;     // device path or index, pipeline, pattern or file name (without prefix)
  int device_index = -1;  // for kV4l2Device given as a number

  std::string ToString() const;  // round-trips through ParseVideoSourceSpec
  int ApiPreference() const;     // the cv::VideoCaptureAPIs value used to open it
};

// Throws InputError naming `where` for an empty text or an unknown prefix.
VideoSourceSpec ParseVideoSourceSpec(const std::string& text, const std::string& where);

// Opens the source; throws InputError naming `where` if the backend cannot open it.
void OpenVideoCapture(const VideoSourceSpec& spec, const std::string& where,
                      cv::VideoCapture* capture);

}  // namespace photomodel
