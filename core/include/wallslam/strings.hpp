#pragma once
// Small string helpers shared by config validation and the CLI.

#include <string>
#include <string_view>
#include <vector>

namespace wallslam::core {

// Edit distance (insertions, deletions, substitutions, transpositions).
int edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word` if it is close enough to be a likely typo,
// else an empty string.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when nothing is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

std::vector<std::string> split(std::string_view text, char separator);
std::string join(const std::vector<std::string>& parts, std::string_view separator);
std::string trim(std::string_view text);

// `text` safe to print on a terminal: valid UTF-8 and line breaks kept,
// control characters and bytes that are not UTF-8 (a corrupted class name
// quoted in an error) written as \xNN.
std::string printable(std::string_view text);

// Standard base64 (RFC 4648, padded): binary data inside a text file (an
// image in an SVG or an HTML page).
std::string base64(std::string_view bytes);
// `text` as a double-quoted YAML scalar (" and \ escaped).
std::string yaml_quoted(std::string_view text);
// Text made safe for HTML and XML: & < > " escaped.
std::string xml_escaped(std::string_view text);

}  // namespace wallslam::core
