// Fleet CSV (groundstation/core, parse_fleet_csv), parsed from memory.
#include "fuzz_support.hpp"
#include "swarm/groundstation/fleet.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string origin = "fuzz-fleet.csv";
  swarm::fuzz::expect_loads_or_names_the_file(
      [&] { (void)swarm::groundstation::parse_fleet_csv(text, origin); }, {origin});
  return 0;
}
