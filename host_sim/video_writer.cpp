#include "host_sim/video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "host_sim/output_file.hpp"

namespace teleop::host_sim {

namespace {
// "cannot write PATH: [WHAT: ]REASON", as every other output says it; a failed write or
// create gives the system's reason alone (a full disk: "No space left on device").
std::string av_error(const std::string& path, const char* what, int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return output_error(
      path, what == nullptr ? std::string(buf) : std::string(what).append(": ").append(buf));
}
}  // namespace

VideoWriter::~VideoWriter() {
  release();
}

void VideoWriter::release() noexcept {
  sws_freeContext(scale_);
  scale_ = nullptr;
  av_packet_free(&packet_);
  av_frame_free(&frame_);
  avcodec_free_context(&encoder_);
  if (format_ != nullptr) {
    if (format_->pb != nullptr) {
      avio_closep(&format_->pb);
    }
    avformat_free_context(format_);
    format_ = nullptr;
  }
  stream_ = nullptr;
}

std::string VideoWriter::open(const std::string& path, int width, int height, int fps) {
  release();
  path_ = path;
  frames_ = 0;
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0 || fps <= 0) {
    return output_error(path, "a video needs an even, positive size and a positive frame rate");
  }
  width_ = width;
  height_ = height;
  av_log_set_level(AV_LOG_ERROR);
  int rc = avformat_alloc_output_context2(&format_, nullptr, "mp4", path.c_str());
  if (rc < 0 || format_ == nullptr) {
    return av_error(path, "no MP4 muxer", rc);
  }
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (codec == nullptr) {
    codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  }
  if (codec == nullptr) {
    release();
    return output_error(path, "libavcodec has neither libx264 nor an MPEG-4 encoder");
  }
  codec_ = codec->name;
  stream_ = avformat_new_stream(format_, nullptr);
  encoder_ = avcodec_alloc_context3(codec);
  frame_ = av_frame_alloc();
  packet_ = av_packet_alloc();
  if (stream_ == nullptr || encoder_ == nullptr || frame_ == nullptr || packet_ == nullptr) {
    release();
    return output_error(path, "out of memory for the encoder");
  }
  encoder_->width = width;
  encoder_->height = height;
  encoder_->time_base = AVRational{1, fps};
  encoder_->framerate = AVRational{fps, 1};
  encoder_->pix_fmt = AV_PIX_FMT_YUV420P;
  encoder_->gop_size = 2 * fps;
  if ((format_->oformat->flags & AVFMT_GLOBALHEADER) != 0) {
    encoder_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  // One encoder thread: frame threads made the bytes depend on the machine's load (seen
  // once in 6 runs of the same frames on a busy machine); one thread is repeatable.
  encoder_->thread_count = 1;
  if (codec_ == "libx264") {
    // veryfast: a run's video costs about as much as drawing it; CRF 23 is x264's default
    // quality.
    av_opt_set(encoder_->priv_data, "preset", "veryfast", 0);
    av_opt_set(encoder_->priv_data, "crf", "23", 0);
  } else {
    encoder_->bit_rate = 4'000'000;
  }
  rc = avcodec_open2(encoder_, codec, nullptr);
  if (rc < 0) {
    release();
    return av_error(path, "cannot open the encoder", rc);
  }
  rc = avcodec_parameters_from_context(stream_->codecpar, encoder_);
  stream_->time_base = encoder_->time_base;
  if (rc < 0) {
    release();
    return av_error(path, "cannot describe the stream", rc);
  }
  rc = avio_open(&format_->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) {
    release();
    return av_error(path, nullptr, rc);
  }
  rc = avformat_write_header(format_, nullptr);
  if (rc < 0) {
    release();
    return av_error(path, nullptr, rc);
  }
  frame_->format = AV_PIX_FMT_YUV420P;
  frame_->width = width;
  frame_->height = height;
  rc = av_frame_get_buffer(frame_, 0);
  scale_ = sws_getContext(width, height, AV_PIX_FMT_BGRA, width, height, AV_PIX_FMT_YUV420P,
                          SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (rc < 0 || scale_ == nullptr) {
    release();
    return output_error(path, "out of memory for the frames");
  }
  return {};
}

std::string VideoWriter::drain(bool flushing) {
  for (;;) {
    const int rc = avcodec_receive_packet(encoder_, packet_);
    if (rc == AVERROR(EAGAIN) || (flushing && rc == AVERROR_EOF)) {
      return {};
    }
    if (rc < 0) {
      return av_error(path_, "the encoder failed", rc);
    }
    // One frame each: without it the MP4 muxer cannot know the last frame's length and
    // players drop it.
    if (packet_->duration == 0) {
      packet_->duration = 1;
    }
    av_packet_rescale_ts(packet_, encoder_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    const int w = av_interleaved_write_frame(format_, packet_);  // takes the packet
    if (w < 0) {
      return av_error(path_, nullptr, w);
    }
  }
}

std::string VideoWriter::write(const unsigned char* bgra, int stride) {
  if (!is_open()) {
    return output_error(path_, "the video is not open");
  }
  int rc = av_frame_make_writable(frame_);
  if (rc < 0) {
    return av_error(path_, "no frame buffer", rc);
  }
  const std::uint8_t* const src[1] = {bgra};
  const int src_stride[1] = {stride};
  sws_scale(scale_, src, src_stride, 0, height_, frame_->data, frame_->linesize);
  frame_->pts = frames_++;
  rc = avcodec_send_frame(encoder_, frame_);
  if (rc < 0) {
    return av_error(path_, "the encoder refused a frame", rc);
  }
  return drain(false);
}

std::string VideoWriter::close() {
  if (!is_open()) {
    return {};
  }
  std::string err;
  const int rc = avcodec_send_frame(encoder_, nullptr);
  if (rc < 0) {
    err = av_error(path_, "cannot flush the encoder", rc);
  }
  if (err.empty()) {
    err = drain(true);
  }
  if (err.empty()) {
    const int t = av_write_trailer(format_);
    if (t < 0) {
      err = av_error(path_, "cannot finish the file", t);
    }
  }
  // A full disk can surface only here, as the buffered bytes are written.
  if (err.empty() && format_->pb != nullptr) {
    avio_flush(format_->pb);
    if (format_->pb->error < 0) {
      err = av_error(path_, nullptr, format_->pb->error);
    }
    const int c = avio_closep(&format_->pb);
    if (err.empty() && c < 0) {
      err = av_error(path_, nullptr, c);
    }
  }
  release();
  return err;
}

}  // namespace teleop::host_sim
