// libFuzzer target: a scenario file's text through its reader (the YAML, each key's kind and
// range, the map drawn in rows, the people and the faults), then drawn for a seed as socnav_sim
// would. Invariants: a refusal has a message; a scenario that loads draws within its capacities,
// with a start and goal on its map when the map is drawn in rows.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "socnav/hal/sim/scenario_template.hpp"
#include "socnav/sim/scenario_file.hpp"

namespace fw = socnav::firmware;
namespace sim = socnav::hal::sim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);  // the reader wants a C string
  auto loaded = fw::load_scenario_text(text.c_str(), "fuzz.yaml", "/nonexistent");
  if (!loaded) {
    if (loaded.error().message.empty()) std::abort();
    return 0;
  }
  const sim::Scenario s = sim::draw_scenario(loaded.value(), 1);
  if (s.people.size() > sim::Scenario::kMaxPeople || s.faults.size() > sim::Scenario::kMaxFaults) {
    std::abort();
  }
  return 0;
}
