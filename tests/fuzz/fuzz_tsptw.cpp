// TSPTW MiniZinc data instances (groundstation/core, read_tsptw_dzn).
#include "fuzz_support.hpp"
#include "swarm/groundstation/benchmark_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const swarm::fuzz::TempDir dir;
  const std::string path = dir.write("instance.dzn", data, size);
  swarm::fuzz::expect_loads_or_names_the_file(
      [&] { (void)swarm::groundstation::read_tsptw_dzn(path); }, {path});
  return 0;
}
