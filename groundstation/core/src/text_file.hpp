// Small helpers shared by the file readers (private to groundstation_core).
#pragma once

#include <string>
#include <vector>

namespace swarm::groundstation::detail {

// Whole file as text; throws ConfigError naming the file when unreadable.
std::string read_text_file(const std::string& path);
// Lines split on '\n' with a trailing '\r' removed.
std::vector<std::string> split_lines(const std::string& text);
// Whitespace-separated tokens.
std::vector<std::string> split_whitespace(const std::string& line);
// Parses a finite double; returns false on trailing garbage, NaN or inf.
bool parse_finite(const std::string& token, double* value);
std::string trim(const std::string& s);

}  // namespace swarm::groundstation::detail
