// VideoWriter's files read back by FFmpeg's own demuxer and decoder: the stream, its size,
// rate and frame count, and the colours of what was drawn; and each error as one line.
#include "host_sim/video_writer.hpp"

#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/host_sim/recording.hpp"

namespace teleop::host_sim {
namespace {

constexpr int kW = 64;
constexpr int kH = 48;

/// A solid BGRA frame.
std::vector<unsigned char> solid(unsigned char b, unsigned char g, unsigned char r) {
  std::vector<unsigned char> px(static_cast<std::size_t>(kW * kH * 4));
  for (std::size_t i = 0; i < px.size(); i += 4) {
    px[i] = b;
    px[i + 1] = g;
    px[i + 2] = r;
    px[i + 3] = 255;
  }
  return px;
}

struct Decoded {
  std::string codec;
  int width = 0;
  int height = 0;
  double fps = 0.0;
  std::vector<int> luma;  ///< the centre pixel's Y of each decoded frame, in order
};

Decoded decode(const std::string& path) {
  Decoded d;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) {
    return d;
  }
  avformat_find_stream_info(fmt, nullptr);
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (si >= 0) {
    const AVStream* st = fmt->streams[si];
    const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
    AVCodecContext* ctx = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(ctx, st->codecpar);
    avcodec_open2(ctx, codec, nullptr);
    d.codec = avcodec_get_name(st->codecpar->codec_id);
    d.width = st->codecpar->width;
    d.height = st->codecpar->height;
    d.fps = av_q2d(st->avg_frame_rate);
    AVPacket* pkt = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    auto drain = [&] {
      while (avcodec_receive_frame(ctx, frame) == 0) {
        d.luma.push_back(frame->data[0][(kH / 2) * frame->linesize[0] + kW / 2]);
      }
    };
    while (av_read_frame(fmt, pkt) >= 0) {
      if (pkt->stream_index == si) {
        avcodec_send_packet(ctx, pkt);
        drain();
      }
      av_packet_unref(pkt);
    }
    avcodec_send_packet(ctx, nullptr);
    drain();
    av_frame_free(&frame);
    av_packet_free(&pkt);
    avcodec_free_context(&ctx);
  }
  avformat_close_input(&fmt);
  return d;
}

TEST(VideoWriter, WritesAnMp4ThatFfmpegPlaysBack_WithEveryFrame) {
  const std::string path = recording::fresh_dir("video_ok") + "/v.mp4";
  VideoWriter v;
  ASSERT_EQ(v.open(path, kW, kH, 10), "");
  // 5 black, 5 white: the decoded luma says which is which and in what order.
  const std::vector<unsigned char> black = solid(0, 0, 0);
  const std::vector<unsigned char> white = solid(255, 255, 255);
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(v.write(i < 5 ? black.data() : white.data(), kW * 4), "");
  }
  ASSERT_EQ(v.close(), "");
  EXPECT_EQ(v.frames(), 10);
  const Decoded d = decode(path);
  EXPECT_EQ(d.codec, v.codec() == "libx264" ? "h264" : "mpeg4");
  EXPECT_EQ(d.width, kW);
  EXPECT_EQ(d.height, kH);
  EXPECT_NEAR(d.fps, 10.0, 1e-9);
  ASSERT_EQ(d.luma.size(), 10U);
  for (int i = 0; i < 10; ++i) {
    if (i < 5) {
      EXPECT_LT(d.luma[static_cast<std::size_t>(i)], 40) << i;  // video black is 16
    } else {
      EXPECT_GT(d.luma[static_cast<std::size_t>(i)], 215) << i;  // video white is 235
    }
  }
}

TEST(VideoWriter, SameFramesGiveTheSameBytes) {
  const std::string dir = recording::fresh_dir("video_same");
  const std::vector<unsigned char> grey = solid(90, 120, 150);
  for (const char* name : {"/a.mp4", "/b.mp4"}) {
    VideoWriter v;
    ASSERT_EQ(v.open(dir + name, kW, kH, 25), "");
    for (int i = 0; i < 5; ++i) {
      ASSERT_EQ(v.write(grey.data(), kW * 4), "");
    }
    ASSERT_EQ(v.close(), "");
  }
  const std::string a = recording::read_bytes(dir + "/a.mp4");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, recording::read_bytes(dir + "/b.mp4"));
}

TEST(VideoWriter, OneLineErrors_WhenItCannotWrite) {
  VideoWriter v;
  EXPECT_NE(v.open("/tmp/x.mp4", 63, 48, 25).find("even"), std::string::npos);
  EXPECT_NE(v.write(solid(0, 0, 0).data(), kW * 4).find("not open"), std::string::npos);
  const std::string missing = "/nonexistent-dir/v.mp4";
  EXPECT_EQ(v.open(missing, kW, kH, 25).rfind("cannot write " + missing + ": ", 0), 0U);
  EXPECT_FALSE(v.is_open());
  if (std::filesystem::exists("/dev/full")) {
    // A full disk: the header and frames are buffered, so it shows at the latest on close.
    const std::string path = recording::fresh_dir("video_full") + "/v.mp4";
    std::filesystem::create_symlink("/dev/full", path);
    std::string err = v.open(path, kW, kH, 25);
    const std::vector<unsigned char> noise = solid(10, 200, 30);
    for (int i = 0; i < 50 && err.empty(); ++i) {
      err = v.write(noise.data(), kW * 4);
    }
    if (err.empty()) {
      err = v.close();
    }
    EXPECT_EQ(err, "cannot write " + path + ": No space left on device");
  }
}

}  // namespace
}  // namespace teleop::host_sim
