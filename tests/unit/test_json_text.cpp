#include <gtest/gtest.h>

#include "wallslam/io/json_text.hpp"

TEST(JsonText, BytesThatAreNotUtf8AreReplacedNotThrown) {
  // A rawlog's class name, say, carried into an error in metrics.json.
  nlohmann::ordered_json j;
  j["error"] = std::string("record 7: unknown class 'C\xff\xfeObs'");
  std::string text;
  ASSERT_NO_THROW(text = wallslam::core::io::json_text(j));
  EXPECT_NE(text.find("unknown class 'C\xef\xbf\xbd\xef\xbf\xbdObs'"), std::string::npos) << text;
  const auto parsed = nlohmann::json::parse(text);  // valid JSON again
  EXPECT_TRUE(parsed.contains("error"));
}
