#include "report/svg_inline.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cctype>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace buoysim {
namespace {

constexpr std::string_view kSvgNamespace = "http://www.w3.org/2000/svg";

struct ParserContextDeleter {
  void operator()(xmlParserCtxt* context) const { xmlFreeParserCtxt(context); }
};
struct DocumentDeleter {
  void operator()(xmlDoc* document) const { xmlFreeDoc(document); }
};
struct XmlStringDeleter {
  void operator()(xmlChar* text) const { xmlFree(text); }
};
struct BufferDeleter {
  void operator()(xmlBuffer* buffer) const { xmlBufferFree(buffer); }
};

std::string_view view(const xmlChar* text) {
  return text == nullptr ? std::string_view{} : std::string_view(reinterpret_cast<const char*>(text));
}
const xmlChar* xml(const std::string& text) { return reinterpret_cast<const xmlChar*>(text.c_str()); }

std::string attributeValue(xmlAttr* attribute) {
  std::unique_ptr<xmlChar, XmlStringDeleter> value(xmlNodeGetContent(reinterpret_cast<xmlNode*>(attribute)));
  return std::string(view(value.get()));
}

bool startsWithOn(std::string_view name) {
  return name.size() > 2 && std::tolower(static_cast<unsigned char>(name[0])) == 'o' &&
         std::tolower(static_cast<unsigned char>(name[1])) == 'n';
}

// The figure's ids in document order, each renamed <prefix><n>: unique in the document, and
// the same whatever cairo numbered its surfaces (its ids count the surfaces the process has
// made: "surface128" in one run is "surface5" in another).
using IdMap = std::map<std::string, std::string, std::less<>>;

void collectIds(xmlNode* element, const std::string& prefix, IdMap& ids) {
  for (xmlAttr* attribute = element->properties; attribute != nullptr; attribute = attribute->next) {
    if (view(attribute->name) != "id") continue;
    const std::string id = attributeValue(attribute);
    if (!ids.emplace(id, prefix + std::to_string(ids.size() + 1)).second) {
      throw std::invalid_argument(fmt::format("figure SVG: the id '{}' appears twice (line {})", id, element->line));
    }
  }
  for (xmlNode* child = element->children; child != nullptr; child = child->next) {
    if (child->type == XML_ELEMENT_NODE) collectIds(child, prefix, ids);
  }
}

const std::string& renamed(const IdMap& ids, std::string_view id, const xmlNode* element) {
  const auto found = ids.find(id);
  if (found == ids.end()) {
    throw std::invalid_argument(
        fmt::format("figure SVG: a reference to '#{}' (line {}) that no element of the figure has", id, element->line));
  }
  return found->second;
}

// url(#id) -> url(#<new id>) wherever it appears in the value (fill, clip-path, mask, style).
std::string renameUrlReferences(const std::string& value, const IdMap& ids, const xmlNode* element) {
  static constexpr std::string_view kOpen = "url(#";
  std::string result;
  std::size_t from = 0;
  for (std::size_t at = value.find(kOpen); at != std::string::npos; at = value.find(kOpen, from)) {
    const std::size_t idStart = at + kOpen.size();
    const std::size_t idEnd = value.find(')', idStart);
    if (idEnd == std::string::npos) break;
    result.append(value, from, idStart - from);
    result += renamed(ids, std::string_view(value).substr(idStart, idEnd - idStart), element);
    from = idEnd;
  }
  result.append(value, from, std::string::npos);
  return result;
}

void rewriteElement(xmlNode* element, const IdMap& ids) {
  const std::string_view name = view(element->name);
  if (name == "script" || name == "foreignObject") {
    throw std::invalid_argument(fmt::format("figure SVG: a <{}> element (line {}) has no place in a static report",
                                            name, element->line));
  }
  for (xmlAttr* attribute = element->properties; attribute != nullptr; attribute = attribute->next) {
    const std::string_view attributeName = view(attribute->name);
    if (startsWithOn(attributeName)) {
      throw std::invalid_argument(fmt::format("figure SVG: an event handler '{}' (line {}) has no place in a static "
                                              "report",
                                              attributeName, element->line));
    }
    const std::string value = attributeValue(attribute);
    std::string rewritten;
    if (attributeName == "id") {
      rewritten = renamed(ids, value, element);
    } else if (attributeName == "href" && !value.empty() && value[0] == '#') {
      rewritten = "#" + renamed(ids, std::string_view(value).substr(1), element);  // href and xlink:href
    } else {
      rewritten = renameUrlReferences(value, ids, element);
    }
    if (rewritten != value) xmlSetNsProp(element, attribute->ns, attribute->name, xml(rewritten));
  }
  for (xmlNode* child = element->children; child != nullptr; child = child->next) {
    if (child->type == XML_ELEMENT_NODE) rewriteElement(child, ids);
  }
}

// A length such as "1600pt", "1000px" or "480" as its number (the unit is dropped: the
// viewBox made from it only needs the aspect ratio and a scale).
double lengthNumber(std::string_view text, std::string_view what) {
  const std::string copy(text);
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (end == copy.c_str() || !(value > 0.0)) {
    throw std::invalid_argument(fmt::format("figure SVG: the root's {} '{}' is not a positive length", what, text));
  }
  return value;
}

std::string rootAttribute(xmlNode* root, const char* name) {
  std::unique_ptr<xmlChar, XmlStringDeleter> value(xmlGetNoNsProp(root, reinterpret_cast<const xmlChar*>(name)));
  return std::string(view(value.get()));
}

// Sets the root's size in user units from its viewBox (made from width and height when it
// has none), and labels it as an image.
void resizeRoot(xmlNode* root, const std::string& label) {
  std::string viewBox = rootAttribute(root, "viewBox");
  double width = 0.0, height = 0.0;
  if (viewBox.empty()) {
    width = lengthNumber(rootAttribute(root, "width"), "width");
    height = lengthNumber(rootAttribute(root, "height"), "height");
    viewBox = fmt::format("0 0 {} {}", width, height);
    xmlSetProp(root, reinterpret_cast<const xmlChar*>("viewBox"), xml(viewBox));
  } else {
    double minX = 0.0, minY = 0.0;
    if (std::sscanf(viewBox.c_str(), "%lf%*[ ,]%lf%*[ ,]%lf%*[ ,]%lf", &minX, &minY, &width, &height) != 4 ||
        !(width > 0.0) || !(height > 0.0)) {
      throw std::invalid_argument(fmt::format("figure SVG: the root's viewBox '{}' is not four numbers with a "
                                              "positive width and height",
                                              viewBox));
    }
  }
  xmlSetProp(root, reinterpret_cast<const xmlChar*>("width"), xml(fmt::format("{}", width)));
  xmlSetProp(root, reinterpret_cast<const xmlChar*>("height"), xml(fmt::format("{}", height)));
  xmlSetProp(root, reinterpret_cast<const xmlChar*>("role"), reinterpret_cast<const xmlChar*>("img"));
  if (!label.empty()) xmlSetProp(root, reinterpret_cast<const xmlChar*>("aria-label"), xml(label));
}

void requireIdPrefix(const std::string& prefix) {
  bool valid = !prefix.empty() && std::isalpha(static_cast<unsigned char>(prefix[0]));
  for (char c : prefix) {
    valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_');
  }
  if (!valid) throw std::invalid_argument(fmt::format("inlineSvg: '{}' is not an id prefix ([A-Za-z][A-Za-z0-9_-]*)", prefix));
}

}  // namespace

std::string inlineSvg(std::string_view svgText, const InlineSvgOptions& options) {
  requireIdPrefix(options.idPrefix);
  if (svgText.size() > static_cast<std::size_t>(INT_MAX)) throw std::invalid_argument("figure SVG: too large");
  // libxml2's global state, set up once before the first parse (xmlInitParser is not reentrant).
  static std::once_flag initialised;
  std::call_once(initialised, xmlInitParser);
  std::unique_ptr<xmlParserCtxt, ParserContextDeleter> context(xmlNewParserCtxt());
  if (!context) throw std::runtime_error("figure SVG: libxml2 could not make a parser");
  // No network, no entities expanded from a DTD, no messages on stderr (the error is thrown),
  // and no limit on a text's length: a curve of a million points is one long path attribute.
  std::unique_ptr<xmlDoc, DocumentDeleter> document(
      xmlCtxtReadMemory(context.get(), svgText.data(), static_cast<int>(svgText.size()), "figure.svg", "UTF-8",
                        XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_HUGE));
  if (!document) {
    const xmlError* error = xmlCtxtGetLastError(context.get());
    std::string message = error != nullptr && error->message != nullptr ? error->message : "unreadable";
    while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
    throw std::invalid_argument(
        fmt::format("figure SVG: not well-formed XML (line {}): {}", error != nullptr ? error->line : 0, message));
  }
  xmlNode* root = xmlDocGetRootElement(document.get());
  if (root == nullptr || view(root->name) != "svg" || root->ns == nullptr || view(root->ns->href) != kSvgNamespace) {
    throw std::invalid_argument("figure SVG: the document's root is not an <svg> element in the SVG namespace");
  }
  IdMap ids;
  collectIds(root, options.idPrefix, ids);
  rewriteElement(root, ids);
  resizeRoot(root, options.label);

  std::unique_ptr<xmlBuffer, BufferDeleter> buffer(xmlBufferCreate());
  if (!buffer || xmlNodeDump(buffer.get(), document.get(), root, 0, 0) < 0) {
    throw std::runtime_error("figure SVG: libxml2 could not write the element");
  }
  return std::string(view(xmlBufferContent(buffer.get())));
}

}  // namespace buoysim
