// Vehicle YAML (common/vehicle, VehicleParams::load_file).
#include "fuzz_support.hpp"
#include "swarm/vehicle/vehicle_params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const swarm::fuzz::TempDir dir;
  const std::string path = dir.write("vehicle.yaml", data, size);
  swarm::fuzz::expect_loads_or_names_the_file(
      [&] { (void)swarm::vehicle::VehicleParams::load_file(path); }, {path});
  return 0;
}
