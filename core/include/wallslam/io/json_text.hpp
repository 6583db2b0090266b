#pragma once
// JSON as written to files and stdout. Strings from the data (a rawlog's
// class names, a log's text) need not be UTF-8, and nlohmann's dump throws on
// a byte that is not: that would replace the real error being reported by an
// encoding one, and lose metrics.json. Bytes that are not UTF-8 become
// U+FFFD instead.

#include <nlohmann/json.hpp>
#include <string>

namespace wallslam::core::io {

template <class Json>
std::string json_text(const Json& j, int indent = 2) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace wallslam::core::io
