// POI CSV (groundstation/core, read_poi_csv).
#include "fuzz_support.hpp"
#include "swarm/groundstation/poi_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const swarm::fuzz::TempDir dir;
  const std::string path = dir.write("pois.csv", data, size);
  swarm::fuzz::expect_loads_or_names_the_file(
      [&] { (void)swarm::groundstation::read_poi_csv(path); }, {path});
  return 0;
}
