#include "scene/yaml_documents.hpp"

#include <map>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "scene/key_path.hpp"

namespace buoysim {

namespace {

// Counts a document's events (a document of a single null is empty, as a trailing '---'
// leaves) and, while asked to, finds the scalar keys written twice in one of its mappings.
// Aliases are events of their own, never expanded: the pass stays linear in the text.
class DocumentScan : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    node(mark, nullptr);
    ++nulls_;
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnMapEnd() override { frames_.pop_back(); }

  // duplicates: where to put this document's duplicate keys; null to look for none.
  void startDocument(std::string_view rootPath, std::vector<DuplicateKey>* duplicates) {
    events_ = nulls_ = 0;
    rootPath_ = rootPath;
    duplicates_ = duplicates;
    frames_.clear();
  }
  bool lastDocumentEmpty() const { return events_ == 0 || (events_ == 1 && nulls_ == 1); }

 private:
  struct Frame {
    bool mapping = false;
    std::string path;
    std::size_t items = 0;                             // nodes directly inside; a mapping's alternate key, value
    std::map<std::string, YAML::Mark, std::less<>> keys;  // a mapping's scalar keys, where first written
    std::string valuePath;                             // of the value after the last key
  };

  // A node starts inside the innermost open collection; returns its key path. A key
  // (even a collection) stands at its mapping's path.
  std::string node(const YAML::Mark& mark, const std::string* scalar) {
    ++events_;
    if (frames_.empty()) return rootPath_;
    Frame& frame = frames_.back();
    const std::size_t item = frame.items++;
    if (!frame.mapping) return childIndex(frame.path, item);
    if (item % 2 == 1) return frame.valuePath;
    frame.valuePath = scalar != nullptr ? childKey(frame.path, *scalar) : frame.path;
    if (scalar != nullptr && duplicates_ != nullptr) {
      const auto [first, isNew] = frame.keys.emplace(*scalar, mark);
      if (!isNew) duplicates_->push_back({*scalar, frame.path, mark, first->second});
    }
    return frame.path;
  }

  void open(const YAML::Mark& mark, bool mapping) {
    Frame frame;
    frame.mapping = mapping;
    frame.path = node(mark, nullptr);
    frames_.push_back(std::move(frame));
  }

  int events_ = 0;
  int nulls_ = 0;
  std::string rootPath_;
  std::vector<DuplicateKey>* duplicates_ = nullptr;
  std::vector<Frame> frames_;
};

}  // namespace

YamlDocuments readYamlDocuments(const std::string& text, std::string_view rootPath) {
  YamlDocuments documents;
  documents.first = YAML::Load(text);  // one document only: Load never loops
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentScan scan;
  for (;;) {
    scan.startDocument(rootPath, documents.count == 0 ? &documents.duplicateKeys : nullptr);
    if (!parser.HandleNextDocument(scan) || scan.lastDocumentEmpty()) break;
    ++documents.count;
  }
  return documents;
}

}  // namespace buoysim
