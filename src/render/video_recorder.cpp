#include "render/video_recorder.hpp"

#include <chrono>
#include <system_error>

namespace buoysim {

VideoRecorder::VideoRecorder(FramePainter& painter, const RecorderOutputs& outputs,
                             std::function<bool()> stopRequested, std::function<void(int)> onFrame)
    : painter_(painter),
      stopRequested_(std::move(stopRequested)),
      onFrame_(std::move(onFrame)) {
  if (!outputs.mp4.empty()) {
    std::filesystem::create_directories(outputs.mp4.parent_path().empty() ? "." : outputs.mp4.parent_path());
    Mp4Settings settings = outputs.mp4Settings;
    settings.width = painter.width();
    settings.height = painter.height();
    mp4_ = std::make_unique<Mp4EncoderThread>(outputs.mp4, settings);
  }
  if (!outputs.pngDirectory.empty()) {
    png_ = std::make_unique<PngSequenceWriter>(outputs.pngDirectory, outputs.pngThreads);
  }
}

bool VideoRecorder::addFrame(const Frame& frame) {
  const auto begin = std::chrono::steady_clock::now();
  const RgbaImage& image = painter_.render(frame);
  if (png_) png_->write(image);
  if (mp4_) mp4_->write(image);
  ++summary_.frames;
  summary_.renderTime_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (onFrame_) onFrame_(summary_.frames);
  if (stopRequested_ && stopRequested_()) {
    summary_.interrupted = true;
    return false;
  }
  return true;
}

RecordingSummary VideoRecorder::finish() {
  if (finished_) return summary_;
  finished_ = true;
  const auto begin = std::chrono::steady_clock::now();
  if (mp4_) mp4_->finish();
  if (png_) png_->finish();
  summary_.renderTime_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return summary_;
}

}  // namespace buoysim
