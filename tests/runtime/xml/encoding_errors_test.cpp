// What is wrong with a document's bytes, said where it is: the encoding it declares, the first
// byte that is not UTF-8, and an attribute value whose closing quote is missing.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/xml/parser.hpp>

namespace rapteam::xml {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string first_error(std::string_view text) {
  const auto loaded = parse_text(text, "t.xml");
  return loaded.errors.empty() ? std::string("(no error)") : loaded.errors.front().str();
}

TEST(XmlEncoding, ADeclaredEncodingOtherThanUtf8IsRefusedWhereItIsNamed) {
  const std::string e = first_error("<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n<Root/>\n");
  EXPECT_THAT(e, StartsWith("t.xml:1:31: error: the document declares encoding \"UTF-16\""));
  EXPECT_THAT(e, HasSubstr("UTF-8 only"));
  EXPECT_THAT(first_error("<?xml version='1.0' encoding='ISO-8859-1'?><Root/>"),
              StartsWith("t.xml:1:31: error: the document declares encoding \"ISO-8859-1\""));
}

TEST(XmlEncoding, Utf8AndAsciiDeclarationsLoad) {
  EXPECT_EQ(first_error("<?xml version=\"1.0\" encoding=\"utf-8\"?><Root/>"), "(no error)");
  EXPECT_EQ(first_error("<?xml version=\"1.0\" encoding=\"US-ASCII\"?><Root/>"), "(no error)");
  EXPECT_EQ(first_error("\xEF\xBB\xBF<?xml version=\"1.0\"?><Root A=\"\xC3\xA9\"/>"), "(no error)");
}

TEST(XmlEncoding, InvalidUtf8IsReportedAtTheBadByte) {
  EXPECT_THAT(first_error("<Root>\n  <Child A=\"x\xFFy\"/>\n</Root>"),
              StartsWith("t.xml:2:14: error: byte 0xFF is not UTF-8"));
  EXPECT_THAT(first_error("<Root>\n  <Child A=\"\xC3\x28\"/>\n</Root>"),
              StartsWith("t.xml:2:13: error: invalid UTF-8: byte 0xC3 starts a character of 2 "
                         "bytes, but byte 2 of it is 0x28"));
  // An overlong form and a UTF-16 surrogate written in UTF-8 are not UTF-8 either.
  EXPECT_THAT(first_error("<Root A=\"\xC0\xAF\"/>"), StartsWith("t.xml:1:10: error: byte 0xC0"));
  EXPECT_THAT(first_error("<Root A=\"\xED\xA0\x80\"/>"),
              StartsWith("t.xml:1:10: error: invalid UTF-8: byte 0xED"));
  EXPECT_THAT(first_error("<Root/>\n\xE2\x82"), HasSubstr("ends inside a UTF-8 character"));
}

TEST(XmlEncoding, AnUnterminatedAttributeValueIsReportedWhereItOpens) {
  const std::string e =
      first_error("<Roster>\n  <Team Name=\"T/>\n  <Rap Id=\"a\" Kind=\"agent\"/>\n</Roster>\n");
  EXPECT_THAT(e, StartsWith("t.xml:2:14: error: the value of attribute 'Name' opened here is not "
                            "closed"));
  EXPECT_THAT(e, HasSubstr("runs on to the '\"' at line 3, column 11"));
}

TEST(XmlEncoding, AValueThatSwallowsTheNextAttributeIsReportedWhereItOpens) {
  EXPECT_THAT(first_error("<Roster>\n  <Team Name=\"T MaxAsked=\"3\"/>\n</Roster>\n"),
              StartsWith("t.xml:2:14: error: the value of attribute 'Name' opened here is not "
                         "closed"));
}

}  // namespace
}  // namespace rapteam::xml
