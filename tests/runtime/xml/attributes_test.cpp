// Typed attribute access: values converted, ranges enforced, and a diagnostic at the attribute
// for each mistake.
#include <limits>

#include <gtest/gtest.h>

#include <rapteam/xml/attributes.hpp>
#include <rapteam/xml/parser.hpp>

namespace rapteam::xml {
namespace {

enum class Kind { Robot, Agent };

class AttributeReaderTest : public ::testing::Test {
 protected:
  const Element& element(std::string_view text) {
    auto doc = parse_text(text, "a.xml");
    EXPECT_TRUE(doc.ok());
    document_ = std::move(*doc.value);
    return document_.root;
  }
  std::string error(std::size_t i = 0) const {
    return i < errors_.size() ? errors_[i].str() : std::string("(none)");
  }

  Document document_;
  std::vector<Diagnostic> errors_;
};

TEST_F(AttributeReaderTest, ReadsEveryTypeWhenWellFormed) {
  const Element& e =
      element(R"(<E S="text" R="0.25" I="-3" B="True" D="1.5" K="agent" Neg="-1e2"/>)");
  AttributeReader a(e, errors_);
  EXPECT_EQ(a.string("S"), "text");
  EXPECT_EQ(a.real("R", {.min = 0, .max = 1}), 0.25);
  EXPECT_EQ(a.integer("I"), -3);
  EXPECT_EQ(a.boolean("B"), true);
  EXPECT_EQ(a.seconds("D"), std::chrono::milliseconds(1500));
  EXPECT_EQ(a.one_of<Kind>("K", {{"robot", Kind::Robot}, {"agent", Kind::Agent}}), Kind::Agent);
  EXPECT_EQ(a.real("Neg"), -100.0);
  a.reject_unread();
  EXPECT_TRUE(a.ok());
  EXPECT_TRUE(errors_.empty()) << error();
}

TEST_F(AttributeReaderTest, AbsentOptionalAttributesAreNotErrors) {
  AttributeReader a(element("<E/>"), errors_);
  EXPECT_FALSE(a.string("S"));
  EXPECT_FALSE(a.real("R"));
  EXPECT_FALSE(a.boolean("B"));
  EXPECT_TRUE(a.ok());
}

TEST_F(AttributeReaderTest, MissingOrBlankRequiredAttributesAreErrors) {
  AttributeReader a(element("<E Blank=\"  \"/>"), errors_);
  EXPECT_FALSE(a.string("Name", Need::Required));
  EXPECT_FALSE(a.string("Blank", Need::Required));
  EXPECT_FALSE(a.ok());
  EXPECT_EQ(error(0), "a.xml:1:1: error: <E> is missing the required attribute 'Name'");
  EXPECT_EQ(error(1), "a.xml:1:11: error: attribute 'Blank' of <E> must not be empty");
}

TEST_F(AttributeReaderTest, MalformedValuesNameTheAttributeAndWhatWasExpected) {
  const Element& e =
      element(R"(<E P="high" Q="1.5" N="inf" I="2.5" B="yes" D="-1" K="robt" G="5" L="2e9"/>)");
  AttributeReader a(e, errors_);
  EXPECT_FALSE(a.real("P", {.min = 0, .max = 1}));
  EXPECT_FALSE(a.real("Q", {.min = 0, .max = 1}));
  EXPECT_FALSE(a.real("N"));
  EXPECT_FALSE(a.integer("I", {.min = 0}));
  EXPECT_FALSE(a.boolean("B"));
  EXPECT_FALSE(a.seconds("D"));
  EXPECT_FALSE(a.one_of<Kind>("K", {{"robot", Kind::Robot}, {"agent", Kind::Agent}}));
  EXPECT_FALSE(a.real("G", {.min = 0, .max = 1, .min_exclusive = true}));
  EXPECT_FALSE(a.seconds("L"));  // more than a billion seconds
  ASSERT_EQ(errors_.size(), 9u);
  EXPECT_EQ(error(0),
            "a.xml:1:7: error: attribute 'P' of <E> must be a number from 0 to 1; "
            "found 'high'");
  EXPECT_EQ(errors_[1].message, "attribute 'Q' of <E> must be a number from 0 to 1; found '1.5'");
  EXPECT_EQ(errors_[2].message, "attribute 'N' of <E> must be a number; found 'inf'");
  EXPECT_EQ(errors_[3].message,
            "attribute 'I' of <E> must be a whole number of at least 0; found '2.5'");
  EXPECT_EQ(errors_[4].message, "attribute 'B' of <E> must be true or false; found 'yes'");
  EXPECT_EQ(errors_[5].message,
            "attribute 'D' of <E> must be a number from 0 to 1000000000; found '-1'");
  EXPECT_EQ(errors_[6].message,
            "attribute 'K' of <E> must be robot or agent; found 'robt'; did you mean 'robot'?");
  EXPECT_EQ(errors_[7].message,
            "attribute 'G' of <E> must be a number greater than 0 and at most 1; found '5'");
  EXPECT_EQ(errors_[8].message,
            "attribute 'L' of <E> must be a number from 0 to 1000000000; found '2e9'");
}

TEST_F(AttributeReaderTest, RejectsAttributesNobodyRead) {
  AttributeReader a(element(R"(<E Name="x" Lable="y" xmlns:q="urn:q" q:Other="z"/>)"), errors_);
  a.string("Name");
  a.string("Label");
  a.reject_unread();
  ASSERT_EQ(errors_.size(), 1u);
  EXPECT_EQ(error(), "a.xml:1:13: error: unknown attribute 'Lable' on <E>; did you mean 'Label'?");
}

TEST(Ranges, DescribeThemselves) {
  EXPECT_EQ((RealRange{.min = 0, .max = 1}).describe(), "a number from 0 to 1");
  EXPECT_EQ((RealRange{.min = 0}).describe(), "a number of at least 0");
  EXPECT_EQ((RealRange{.max = 5}).describe(), "a number of at most 5");
  EXPECT_EQ((RealRange{.min = 0, .min_exclusive = true}).describe(), "a number greater than 0");
  EXPECT_EQ(RealRange{}.describe(), "a number");
  EXPECT_EQ((IntegerRange{.min = 1, .max = 3}).describe(), "a whole number from 1 to 3");
  EXPECT_TRUE((RealRange{.min = 0, .max = 1}).contains(1.0));
  EXPECT_FALSE((RealRange{.min = 0, .max = 1, .max_exclusive = true}).contains(1.0));
}

}  // namespace
}  // namespace rapteam::xml

TEST(CheckedSeconds, RefusesNonFiniteAndOutOfRangeSecondsInsteadOfMeaningAtOnce) {
  EXPECT_EQ(rapteam::checked_seconds(1.5), std::chrono::milliseconds(1500));
  EXPECT_EQ(rapteam::checked_seconds(-2.0), std::chrono::seconds(-2));
  EXPECT_EQ(rapteam::checked_seconds(1e9), std::chrono::seconds(1'000'000'000));
  EXPECT_FALSE(rapteam::checked_seconds(1e13));
  EXPECT_FALSE(rapteam::checked_seconds(-1e13));
  EXPECT_FALSE(rapteam::checked_seconds(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(rapteam::checked_seconds(std::numeric_limits<double>::quiet_NaN()));
  // The unchecked conversion, for the program's own values, is never undefined: it saturates.
  EXPECT_EQ(rapteam::seconds(std::numeric_limits<double>::infinity()),
            std::chrono::seconds(1'000'000'000));
  EXPECT_EQ(rapteam::seconds(std::numeric_limits<double>::quiet_NaN()), rapteam::Duration::zero());
}
