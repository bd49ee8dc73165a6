#include "mp4_probe.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

namespace buoysim::test {

namespace {

// Whether the 'moov' box comes before 'mdat' among the top-level boxes.
bool moovFirst(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  for (;;) {
    unsigned char header[8];
    if (!in.read(reinterpret_cast<char*>(header), 8)) return false;
    const std::uint64_t size = (std::uint64_t{header[0]} << 24) | (header[1] << 16) | (header[2] << 8) | header[3];
    const std::string type(reinterpret_cast<char*>(header + 4), 4);
    if (type == "moov") return true;
    if (type == "mdat" || size < 8) return false;
    in.seekg(static_cast<std::streamoff>(size - 8), std::ios::cur);
  }
}

}  // namespace

Mp4Facts probeMp4(const std::filesystem::path& file) {
  Mp4Facts facts;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, file.c_str(), nullptr, nullptr) < 0) return facts;
  facts.opened = true;
  avformat_find_stream_info(format, nullptr);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) {
    avformat_close_input(&format);
    return facts;
  }
  AVStream* stream = format->streams[index];
  const AVCodecParameters* parameters = stream->codecpar;
  facts.codec = avcodec_get_name(parameters->codec_id);
  facts.width = parameters->width;
  facts.height = parameters->height;
  const char* pixelFormat = av_get_pix_fmt_name(static_cast<AVPixelFormat>(parameters->format));
  facts.pixelFormat = pixelFormat != nullptr ? pixelFormat : "?";
  facts.bt709 = parameters->color_space == AVCOL_SPC_BT709 && parameters->color_primaries == AVCOL_PRI_BT709 &&
                parameters->color_trc == AVCOL_TRC_BT709;
  facts.streamDuration_s = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
  facts.containerDuration_s = static_cast<double>(format->duration) / AV_TIME_BASE;

  const AVCodec* decoder = avcodec_find_decoder(parameters->codec_id);
  AVCodecContext* codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(codec, parameters);
  avcodec_open2(codec, decoder, nullptr);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const auto receiveAll = [&] {
    while (avcodec_receive_frame(codec, frame) == 0) {
      if (facts.decodedFrames == 0) {
        double sum = 0.0;
        for (int y = 0; y < frame->height; ++y) {
          for (int x = 0; x < frame->width; ++x) sum += frame->data[0][y * frame->linesize[0] + x];
        }
        facts.firstFrameMeanLuma = sum / (frame->width * frame->height);
      }
      ++facts.decodedFrames;
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      avcodec_send_packet(codec, packet);
      receiveAll();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(codec, nullptr);
  receiveAll();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
  facts.moovBeforeMdat = moovFirst(file);
  return facts;
}

void expectOurMp4(const Mp4Facts& facts, const ExpectedMp4& expected) {
  ASSERT_TRUE(facts.opened);
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_EQ(facts.pixelFormat, "yuv420p");
  EXPECT_EQ(facts.width, expected.width);
  EXPECT_EQ(facts.height, expected.height);
  EXPECT_EQ(facts.decodedFrames, expected.frames);
  EXPECT_NEAR(facts.streamDuration_s, expected.frames / expected.fps, expected.durationTolerance_s);
  EXPECT_NEAR(facts.containerDuration_s, expected.frames / expected.fps, 0.5 / expected.fps);
  EXPECT_TRUE(facts.bt709);
  EXPECT_TRUE(facts.moovBeforeMdat);
}

}  // namespace buoysim::test
