// Helpers shared by the fuzz targets (tests/fuzz/README.md): the input as
// a file for the loaders that read files, and a reader that turns the
// input's bytes into the fields of a DDS sample.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <string>
#include <system_error>

#include "swarm/common/config.hpp"

namespace swarm::fuzz {

// A property the target checks: a violation aborts, so libFuzzer reports
// the input that broke it.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "violated: %s\n", what);
    std::abort();
  }
}

// The next sizeof(T) bytes of the input as a T (zero-filled past its end),
// consumed.
template <class T>
T take(const uint8_t*& data, std::size_t& size) {
  T v{};
  const std::size_t n = size < sizeof v ? size : sizeof v;
  std::memcpy(&v, data, n);
  data += n;
  size -= n;
  return v;
}

// A private temporary directory, removed with everything in it when the
// object goes; `write` puts the input into a file there.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "swarm-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();  // the harness cannot run without it
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  std::string write(const std::string& relative, const uint8_t* data, std::size_t size) const {
    const std::filesystem::path file = path_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

// Reads the input front to back; past its end every value is zero, so
// every input decodes to some sample.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }

  template <class T>
  T integral() {
    T v{};
    std::size_t n = std::min(sizeof(T), size_ - std::min(pos_, size_));
    std::memcpy(&v, data_ + pos_, n);
    pos_ += n;
    return v;
  }

  bool boolean() { return integral<uint8_t>() & 1u; }

  // An unsigned value in [0, bound].
  uint32_t up_to(uint32_t bound) {
    const uint32_t v = integral<uint32_t>();
    return bound == std::numeric_limits<uint32_t>::max() ? v : v % (bound + 1);
  }

  // A double: one byte picks a value a hostile sender would try (NaN,
  // infinities, huge, tiny, negative zero, the edges of the usual ranges),
  // a small integer, or the next eight bytes as raw bits.
  double number() {
    const uint8_t pick = integral<uint8_t>();
    constexpr double kSpecial[] = {std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::max(),
                                   std::numeric_limits<double>::lowest(),
                                   std::numeric_limits<double>::denorm_min(),
                                   -0.0,
                                   0.0,
                                   1.0e4,
                                   1.0e6,
                                   1.0e300,
                                   -1.0};
    constexpr std::size_t kSpecials = sizeof(kSpecial) / sizeof(kSpecial[0]);
    if (pick < kSpecials) return kSpecial[pick];
    if (pick < 128) return static_cast<double>(static_cast<int>(pick) - 70) * 0.5;
    return integral_bits();
  }

 private:
  double integral_bits() {
    const uint64_t bits = integral<uint64_t>();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

  const uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// Runs `load` and accepts what the loaders promise: success, or a
// ConfigError whose message names the file (one of `places`). Any other
// exception escapes (libFuzzer reports it as a crash); an error that names
// no place aborts with the message.
template <class Load>
void expect_loads_or_names_the_file(Load&& load, std::initializer_list<std::string> places) {
  try {
    load();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const std::string& p : places)
      if (what.find(p) != std::string::npos) return;
    std::fprintf(stderr, "error names no file: %s\n", what.c_str());
    std::abort();
  }
}

}  // namespace swarm::fuzz
