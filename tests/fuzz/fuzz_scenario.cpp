// Scenario YAML (common, Scenario::load). The input is written as
// scenarios/fuzz.yaml next to links to the shipped worlds and vehicles, so
// the usual relative references (../worlds/..., ../vehicles/...) resolve
// and the world and vehicle files it names are loaded too.
#include "fuzz_support.hpp"
#include "swarm/common/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const swarm::fuzz::TempDir dir;
  const std::filesystem::path config = std::filesystem::path(SWARM_SOURCE_DIR) / "config";
  std::filesystem::create_directory_symlink(config / "worlds", dir.path() / "worlds");
  std::filesystem::create_directory_symlink(config / "vehicles", dir.path() / "vehicles");
  const std::string path = dir.write("scenarios/fuzz.yaml", data, size);
  swarm::fuzz::expect_loads_or_names_the_file(
      [&] {
        const swarm::Scenario s = swarm::Scenario::load(path);
        for (const char* section : {"simworld", "agent", "groundstation", "mission"})
          (void)s.section(section).keys();
      },
      {dir.path().string(), config.string()});
  return 0;
}
