#pragma once
// Text for XML-like outputs written by hand (SVG, KML, Graphviz HTML labels): the five
// special characters escaped. The canonical MCL/RPL writer has its own emitter, which
// also repairs invalid UTF-8 (frontend/xml/xml_emitter.h).
#include <string>
#include <string_view>

namespace csl {

// & < > " ' as &amp; &lt; &gt; &quot; &#39; (numeric, so Graphviz accepts it too).
std::string escape_xml_text(std::string_view text);
// Whether `text` is only XML white space (spaces, tabs, line ends), or empty.
bool is_xml_blank(std::string_view text);

}  // namespace csl
