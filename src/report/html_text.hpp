// Text made safe for an HTML document: every piece of text the report writes (titles,
// paragraphs, table cells, captions, file names) goes through escapeHtml, so that a name such
// as "chain <22 mm> & shackle" reads as written and can never open a tag or an attribute.
#pragma once

#include <string>
#include <string_view>

namespace buoysim {

// & < > " ' replaced by their character references; valid in text and in quoted attributes.
// Bytes that are not valid UTF-8 become U+FFFD, so the document stays well-formed UTF-8.
std::string escapeHtml(std::string_view text);

}  // namespace buoysim
