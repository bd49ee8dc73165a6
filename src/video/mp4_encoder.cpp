#include "video/mp4_encoder.hpp"

#include <fmt/core.h>

#include "io/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <system_error>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace buoysim {

namespace {

std::string describe(int error) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(error, text, sizeof text);
  return text;
}

void check(int result, const char* what) {
  if (result < 0) throw std::runtime_error(fmt::format("MP4 encoder: {} failed: {}", what, describe(result)));
}

}  // namespace

struct Mp4Encoder::Impl {
  std::filesystem::path partial;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int width = 0;
  int height = 0;
  int frames = 0;
  bool finished = false;
  bool committed = false;  // renamed to the target by finish()

  // Also when the constructor throws half-way: whatever was opened is closed, and a
  // temporary file that never became the target is removed.
  ~Impl() {
    if (!committed) discard();
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(scaler);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // Closes the temporary file without a trailer and removes it.
  void discard() {
    if (format != nullptr && format->pb != nullptr) avio_closep(&format->pb);
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
  }

  // Moves every packet the encoder has ready into the file.
  void drain() {
    for (;;) {
      const int result = avcodec_receive_packet(codec, packet);
      if (result == AVERROR(EAGAIN) || result == AVERROR_EOF) return;
      check(result, "avcodec_receive_packet");
      // One frame lasts one tick of the codec's 1/fps time base; without it the last
      // frame would have no duration and the file would be a frame short.
      if (packet->duration == 0) packet->duration = 1;
      // The muxer chose the stream's time base in avformat_write_header.
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "av_interleaved_write_frame");
    }
  }
};

Mp4Encoder::Mp4Encoder(std::filesystem::path target, const Mp4Settings& settings)
    : target_(std::move(target)), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (settings.width <= 0 || settings.height <= 0 || settings.width % 2 != 0 || settings.height % 2 != 0) {
    throw std::runtime_error(
        fmt::format("MP4 encoder: {}x{} is not a valid yuv420p size (even, positive)", settings.width, settings.height));
  }
  if (!(settings.fps > 0.0)) throw std::runtime_error("MP4 encoder: the frame rate must be positive");
  m.width = settings.width;
  m.height = settings.height;
  m.partial = temporaryNameFor(target_);

  av_log_set_level(AV_LOG_ERROR);  // x264 and the muxer report their settings at info level
  check(avformat_alloc_output_context2(&m.format, nullptr, "mp4", m.partial.c_str()), "avformat_alloc_output_context2");
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  if (encoder == nullptr) throw std::runtime_error("MP4 encoder: FFmpeg was built without libx264");
  m.stream = avformat_new_stream(m.format, nullptr);
  m.codec = avcodec_alloc_context3(encoder);
  if (m.stream == nullptr || m.codec == nullptr) throw std::runtime_error("MP4 encoder: out of memory");

  const AVRational frameRate = av_d2q(settings.fps, 100000);
  m.codec->width = settings.width;
  m.codec->height = settings.height;
  m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  m.codec->time_base = av_inv_q(frameRate);
  m.codec->framerate = frameRate;
  m.codec->gop_size = std::max(1, static_cast<int>(std::lround(2.0 * settings.fps)));  // a key frame every 2 s
  m.codec->thread_count = settings.threads;
  m.codec->color_range = AVCOL_RANGE_MPEG;
  m.codec->colorspace = AVCOL_SPC_BT709;
  m.codec->color_primaries = AVCOL_PRI_BT709;
  m.codec->color_trc = AVCOL_TRC_BT709;
  if ((m.format->oformat->flags & AVFMT_GLOBALHEADER) != 0) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  check(av_opt_set(m.codec->priv_data, "preset", settings.preset.c_str(), 0), "setting the x264 preset");
  check(av_opt_set_double(m.codec->priv_data, "crf", settings.crf, 0), "setting the x264 CRF");
  check(avcodec_open2(m.codec, encoder, nullptr), "avcodec_open2 (libx264)");
  check(avcodec_parameters_from_context(m.stream->codecpar, m.codec), "avcodec_parameters_from_context");
  m.stream->time_base = m.codec->time_base;
  m.stream->avg_frame_rate = frameRate;

  check(avio_open(&m.format->pb, m.partial.c_str(), AVIO_FLAG_WRITE), "opening the output file");
  AVDictionary* muxerOptions = nullptr;
  av_dict_set(&muxerOptions, "movflags", "+faststart", 0);
  const int header = avformat_write_header(m.format, &muxerOptions);
  av_dict_free(&muxerOptions);
  check(header, "avformat_write_header");

  // Full-range RGB in, limited-range BT.709 YUV out, as tagged above.
  m.scaler = sws_getContext(m.width, m.height, AV_PIX_FMT_RGBA, m.width, m.height, AV_PIX_FMT_YUV420P, SWS_POINT,
                            nullptr, nullptr, nullptr);
  if (m.scaler == nullptr) throw std::runtime_error("MP4 encoder: sws_getContext failed");
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(m.scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);

  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (m.frame == nullptr || m.packet == nullptr) throw std::runtime_error("MP4 encoder: out of memory");
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = m.width;
  m.frame->height = m.height;
  m.frame->color_range = AVCOL_RANGE_MPEG;
  m.frame->colorspace = AVCOL_SPC_BT709;
  m.frame->color_primaries = AVCOL_PRI_BT709;
  m.frame->color_trc = AVCOL_TRC_BT709;
  check(av_frame_get_buffer(m.frame, 0), "av_frame_get_buffer");
}

Mp4Encoder::~Mp4Encoder() = default;

void Mp4Encoder::write(const RgbaImage& image) {
  Impl& m = *impl_;
  if (m.finished) throw std::runtime_error("MP4 encoder: write after finish");
  if (image.width != m.width || image.height != m.height) {
    throw std::runtime_error(fmt::format("MP4 encoder: frame is {}x{}, the video {}x{}", image.width, image.height,
                                         m.width, m.height));
  }
  check(av_frame_make_writable(m.frame), "av_frame_make_writable");
  const std::uint8_t* source[1] = {image.pixels.data()};
  const int sourceStride[1] = {static_cast<int>(image.rowBytes())};
  sws_scale(m.scaler, source, sourceStride, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.frames;
  check(avcodec_send_frame(m.codec, m.frame), "avcodec_send_frame");
  ++m.frames;
  m.drain();
}

void Mp4Encoder::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.finished = true;
  try {
    // A null frame flushes the look-ahead and B-frames still held by x264.
    check(avcodec_send_frame(m.codec, nullptr), "flushing the encoder");
    m.drain();
    check(av_write_trailer(m.format), "av_write_trailer");
    check(avio_closep(&m.format->pb), "closing the output file");
  } catch (...) {
    m.discard();  // a full disk at the trailer: no temporary file stays behind either
    throw;
  }
  commitTemporaryFile(m.partial, target_);  // removes the temporary file itself on failure
  m.committed = true;
}

}  // namespace buoysim
