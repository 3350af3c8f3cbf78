// Local planner YAML (agent/planner, load_planner_params: load + validate).
#include "fuzz_support.hpp"
#include "swarm/planner/planner_params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const swarm::fuzz::TempDir dir;
  const std::string path = dir.write("planner.yaml", data, size);
  swarm::fuzz::expect_loads_or_names_the_file(
      [&] { (void)swarm::planner::load_planner_params(path); }, {path});
  return 0;
}
