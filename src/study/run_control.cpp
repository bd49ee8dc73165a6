#include "study/run_control.hpp"

namespace buoysim::study {

ProgressReport::ProgressReport(ProgressSink* sink, const std::string& label, double total,
                               const std::string& rateUnit)
    : sink_(sink) {
  if (sink_) sink_->begin(label, total, rateUnit);
}

ProgressReport::~ProgressReport() {
  if (sink_) sink_->end(false);
}

void ProgressReport::finish() {
  if (sink_) sink_->end(true);
  sink_ = nullptr;
}

}  // namespace buoysim::study
