// An SVG file made fit to sit inside an HTML document (an inline <svg> element), as the
// report embeds the figures that plot/figure_writer draws with PLplot's svgcairo driver.
//
// Cairo's SVG is a standalone file, and three things in it go wrong once several figures
// share one HTML document:
//   - its ids (glyph0-1, clip1, linear0, surface5, ...) are the same in every figure, and ids
//     are document-wide: the second figure's text would be drawn with the first one's glyphs.
//     Every id becomes <prefix><n>, n its order in the figure, and every reference to it
//     (href="#id", xlink:href="#id", url(#id) in any attribute) follows. Numbering them also
//     makes the text independent of cairo's surface counter (surface128 in one process,
//     surface5 in another), so that the same figure gives the same bytes. A reference to an
//     id the figure does not have is refused;
//   - its size is fixed in points (width="1600pt"): the width and height become unitless
//     (user units, the viewBox's), which the stylesheet scales to the column's width;
//   - the XML declaration before the root means nothing inside HTML: only the <svg> element
//     is written.
// The SVG is parsed with libxml2 (no network, no entity expansion). It must be an <svg> in
// the SVG namespace; scripts, foreignObject and on* handlers are refused, as a report must be
// a static document. Throws std::invalid_argument saying what is wrong.
#pragma once

#include <string>
#include <string_view>

namespace buoysim {

struct InlineSvgOptions {
  std::string idPrefix;   // e.g. "fig3-": unique in the document, [A-Za-z][A-Za-z0-9_-]*
  std::string label;      // aria-label of the figure (its caption), for screen readers
};

std::string inlineSvg(std::string_view svgText, const InlineSvgOptions& options);

}  // namespace buoysim
