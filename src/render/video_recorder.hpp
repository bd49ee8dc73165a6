// The frame loop of `render` and `run`: each Frame is painted once and handed to the
// MP4 encoder, which converts and compresses it on a thread of its own while the next frame
// is drawn (video/mp4_encoder_thread), and/or to the PNG sequence. A stop request (Ctrl-C)
// is honoured after the current frame has been handed over, and finish() then still
// encodes every frame handed over and closes a valid, shorter MP4.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "core/frame.hpp"
#include "render/frame_painter.hpp"
#include "video/mp4_encoder_thread.hpp"
#include "video/png_sequence_writer.hpp"

namespace buoysim {

struct RecorderOutputs {
  std::filesystem::path mp4;           // empty: no MP4
  std::filesystem::path pngDirectory;  // empty: no PNG sequence
  Mp4Settings mp4Settings;             // size is taken from the painter
  int pngThreads = 2;
};

struct RecordingSummary {
  int frames = 0;
  bool interrupted = false;
  // Spent in addFrame (drawing, reading back, handing over to the encoder, waiting for it when
  // it is behind) and in finish (encoding what is still queued): the wall time of drawing
  // and encoding, without the simulation between frames.
  double renderTime_s = 0.0;
  double framesPerSecond() const { return renderTime_s > 0.0 ? frames / renderTime_s : 0.0; }
};

class VideoRecorder {
 public:
  // stopRequested is polled after each frame (e.g. the app's SIGINT flag); onFrame reports
  // the number of frames written so far (a progress bar).
  VideoRecorder(FramePainter& painter, const RecorderOutputs& outputs, std::function<bool()> stopRequested = {},
                std::function<void(int)> onFrame = {});

  // Renders and writes one frame; false when the loop should stop (a stop was requested).
  bool addFrame(const Frame& frame);
  // Drains the encoders and closes the files; idempotent.
  RecordingSummary finish();

 private:
  FramePainter& painter_;
  std::unique_ptr<Mp4EncoderThread> mp4_;
  std::unique_ptr<PngSequenceWriter> png_;
  std::function<bool()> stopRequested_;
  std::function<void(int)> onFrame_;
  RecordingSummary summary_;
  bool finished_ = false;
};

}  // namespace buoysim
