// TOPTW benchmark instances (groundstation/core, read_toptw).
#include "fuzz_support.hpp"
#include "swarm/groundstation/benchmark_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const swarm::fuzz::TempDir dir;
  const std::string path = dir.write("instance.txt", data, size);
  swarm::fuzz::expect_loads_or_names_the_file([&] { (void)swarm::groundstation::read_toptw(path); },
                                              {path});
  return 0;
}
