#include <gtest/gtest.h>

#include <rapteam/core/xml_escape.hpp>

namespace rapteam {
namespace {

TEST(XmlEscape, EscapesTheFiveMarkupCharacters) {
  EXPECT_EQ(xml_escape(R"(a<b>&"c"'d')"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
}

TEST(XmlEscape, LeavesPlainTextAndUtf8Alone) {
  EXPECT_EQ(xml_escape("Fight Fire — Zone 3"), "Fight Fire — Zone 3");
  EXPECT_EQ(xml_escape(""), "");
}

TEST(XmlEscape, KeepsTabLineFeedAndCarriageReturn) {
  EXPECT_EQ(xml_escape("a\tb\nc\rd"), "a\tb\nc\rd");
}

TEST(XmlEscape, DropsControlCharactersXmlDoesNotAllow) {
  EXPECT_EQ(xml_escape(std::string("a\x01"
                                   "b\x1f"
                                   "c\0d",
                                   7)),
            "abcd");
}

TEST(XmlEscape, DoesNotEscapeTwice) {
  EXPECT_EQ(xml_escape(xml_escape("&")), "&amp;amp;");  // an escaper, not a normaliser
}

}  // namespace
}  // namespace rapteam
