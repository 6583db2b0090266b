#include <gtest/gtest.h>

#include "wallslam/strings.hpp"

using namespace wallslam::core;

TEST(Strings, EditDistanceCountsTranspositionAsOne) {
  EXPECT_EQ(edit_distance("gate", "gate"), 0);
  EXPECT_EQ(edit_distance("gtae", "gate"), 1);
  EXPECT_EQ(edit_distance("visible_map_max_wals", "visible_map_max_walls"), 1);
  EXPECT_EQ(edit_distance("", "abc"), 3);
}

TEST(Strings, SuggestsOnlyCloseMatches) {
  const std::vector<std::string> names = {"visible_map_max_walls", "gate_chi2", "max_chain_depth"};
  EXPECT_EQ(did_you_mean("visible_map_max_wals", names), " (did you mean 'visible_map_max_walls'?)");
  EXPECT_EQ(did_you_mean("completely_else", names), "");
}

TEST(Strings, SplitJoinTrim) {
  EXPECT_EQ(split("a,b,,c", ','), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(join({"a", "b"}, ", "), "a, b");
  EXPECT_EQ(trim("  x y \t"), "x y");
}

TEST(Strings, PrintableKeepsTextAndEscapesBinary) {
  using wallslam::core::printable;
  EXPECT_EQ(printable("plain text, line 2\nnext"), "plain text, line 2\nnext");
  EXPECT_EQ(printable("caf\xc3\xa9 \xe2\x82\xac"), "caf\xc3\xa9 \xe2\x82\xac");  // UTF-8 kept
  EXPECT_EQ(printable(std::string("C\x01\xff\xc3(", 5)), "C\\x01\\xff\\xc3(");
  EXPECT_EQ(printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(printable("\x1b[31mred"), "\\x1b[31mred");
}

TEST(Strings, Base64AsRfc4648Says) {
  // The test vectors of RFC 4648, section 10.
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(Strings, XmlEscapedLeavesNoMarkup) {
  EXPECT_EQ(xml_escaped("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
}
