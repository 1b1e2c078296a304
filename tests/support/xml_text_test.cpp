#include "support/xml_text.h"

#include <gtest/gtest.h>

namespace csl {
namespace {

TEST(XmlText, EscapesTheFiveMarkupCharacters) {
  EXPECT_EQ(escape_xml_text(R"(a<b>&"c"'d')"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
}

TEST(XmlText, BlankIsOnlyXmlWhiteSpace) {
  EXPECT_TRUE(is_xml_blank(""));
  EXPECT_TRUE(is_xml_blank(" \t\r\n "));
  EXPECT_FALSE(is_xml_blank(" x "));
  EXPECT_FALSE(is_xml_blank("\v"));  // not XML white space
}

}  // namespace
}  // namespace csl
