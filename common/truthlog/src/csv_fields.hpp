// CSV encoding helpers private to the truth log (RFC 4180 quoting, exact
// shortest round-trip doubles).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::truthlog::csv {

void append_double(std::string& line, double value);
void append_int(std::string& line, long long value);
// Quotes the text when it contains a comma or a quote; line breaks become
// spaces so that every row stays one line.
void append_text(std::string& line, std::string_view text);

// Splits one line into fields, undoing the quoting; nullopt on an unbalanced
// quote.
std::optional<std::vector<std::string>> split(std::string_view line);
// Whole-field parses; nullopt when the field is not exactly one number.
std::optional<double> parse_double(const std::string& field);
std::optional<long long> parse_int(const std::string& field);

}  // namespace swarm::truthlog::csv
