// The design storm's video for the report (issue 23, item 6): the storm seed whose top segment
// carries the largest tension, simulated again (the same run, bit for bit) and drawn as
// `buoysim render` draws a scene, its video window (the scene's video: size, length, frame
// rate) centred on that peak, its colour bar (unless the scene sets one) from 0 to the peak:
//
//   <directory>/<run id>.mp4    the video
//   <directory>/<run id>.json   its key (the scene and window drawn, the software's version) and
//                               duration: a video of the same key is not drawn again
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "study/assessment/assessment_file.hpp"
#include "study/assessment/assessment_runs.hpp"
#include "study/run_control.hpp"

namespace buoysim::study {

struct AssessmentVideo {
  std::filesystem::path mp4;
  double duration_s = 0.0;  // frames / fps
  std::string caption;
};

// Nothing when the assessment has no design storm or the scene writes no MP4 (video.mp4:
// false). Throws std::runtime_error when the run fails or is stopped before its video is whole.
std::optional<AssessmentVideo> renderDesignStormVideo(const Assessment& assessment, const AssessmentRuns& runs,
                                                      const std::filesystem::path& directory, const RunControl& control);

}  // namespace buoysim::study
