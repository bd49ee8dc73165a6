#include "scene/yaml_documents.hpp"

#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace buoysim {

namespace {

// Counts a document's events; a document of a single null is empty, as a trailing '---' leaves.
class EventCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {
    ++events_;
    ++nulls_;
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { ++events_; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override { ++events_; }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    ++events_;
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    ++events_;
  }
  void OnMapEnd() override {}

  void startDocument() { events_ = nulls_ = 0; }
  bool lastDocumentEmpty() const { return events_ == 0 || (events_ == 1 && nulls_ == 1); }

 private:
  int events_ = 0;
  int nulls_ = 0;
};

}  // namespace

YamlDocuments readYamlDocuments(const std::string& text) {
  YamlDocuments documents;
  documents.first = YAML::Load(text);  // one document only: Load never loops
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  EventCounter counter;
  for (;;) {
    counter.startDocument();
    if (!parser.HandleNextDocument(counter) || counter.lastDocumentEmpty()) break;
    ++documents.count;
  }
  return documents;
}

}  // namespace buoysim
