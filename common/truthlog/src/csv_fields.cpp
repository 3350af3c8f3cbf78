#include "csv_fields.hpp"

#include <array>
#include <charconv>

namespace swarm::truthlog::csv {
namespace {

// Longest output of std::to_chars for a double in shortest form is 24 chars.
constexpr std::size_t kNumberBufferSize = 32;

}  // namespace

void append_double(std::string& line, double value) {
  std::array<char, kNumberBufferSize> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  line.append(buffer.data(), result.ptr);
}

void append_int(std::string& line, long long value) {
  std::array<char, kNumberBufferSize> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  line.append(buffer.data(), result.ptr);
}

void append_text(std::string& line, std::string_view text) {
  // A row is one line: line breaks inside text become spaces.
  const bool needs_quotes = text.find_first_of(",\"") != std::string_view::npos;
  if (needs_quotes) line.push_back('"');
  for (char c : text) {
    if (c == '"') line.push_back('"');
    line.push_back(c == '\n' || c == '\r' ? ' ' : c);
  }
  if (!needs_quotes) return;
  line.push_back('"');
}

std::optional<std::vector<std::string>> split(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back().push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back().push_back(c);
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back().push_back(c);
    }
  }
  if (quoted) return std::nullopt;
  return fields;
}

std::optional<double> parse_double(const std::string& field) {
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

std::optional<long long> parse_int(const std::string& field) {
  long long value = 0;
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

}  // namespace swarm::truthlog::csv
