#pragma once
// An MP4 file from cairo frames, through Debian's FFmpeg libraries: H.264 (libx264, CRF 23,
// yuv420p, which every player plays) or, where libavcodec has no libx264, MPEG-4 part 2.
// Frames are BGRA (cairo's ARGB32 on a little-endian machine), converted by libswscale.
// Errors (an unwritable path, a full disk, an encoder failure) come back as one line.

#include <cstdint>
#include <string>

struct AVFormatContext;
struct AVCodecContext;
struct AVStream;
struct AVFrame;
struct AVPacket;
struct SwsContext;

namespace teleop::host_sim {

class VideoWriter {
 public:
  VideoWriter() = default;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  ~VideoWriter();

  /// Creates `path` for `width` x `height` frames (both even, > 0) at `fps` frames a
  /// second. Returns "" or why not.
  std::string open(const std::string& path, int width, int height, int fps);

  /// Encodes one frame: `height` rows of `width` BGRA pixels, `stride` bytes apart.
  std::string write(const unsigned char* bgra, int stride);

  /// Flushes the encoder and finishes the file. Returns "" or why it is not complete.
  std::string close();

  bool is_open() const noexcept { return format_ != nullptr; }
  const std::string& codec() const noexcept { return codec_; }
  std::int64_t frames() const noexcept { return frames_; }

 private:
  std::string drain(bool flushing);
  void release() noexcept;

  AVFormatContext* format_ = nullptr;
  AVCodecContext* encoder_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* scale_ = nullptr;
  std::string path_;
  std::string codec_;
  std::int64_t frames_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace teleop::host_sim
