#include "socnav/firmware/base_report.hpp"

namespace socnav::firmware {

void begin_base_block(JsonWriter& json, std::string_view link,
                      const drivers::base::CanopenBase* master) {
  json.begin_object("base");
  json.value("link", link);
  json.begin_array("nodes");
  std::uint32_t bus_errors = 0;
  if (master != nullptr) {
    for (std::size_t j = 0; j < drivers::base::kJointCount; ++j) {
      const drivers::base::DriveNodeStatus& n = master->node(static_cast<drivers::base::Joint>(j));
      const drivers::base::NodeHeartbeat* beat = master->heartbeats().node(n.id);
      json.begin_object();
      json.value("id", std::uint32_t{n.id});
      json.value("state", drivers::base::to_string(n.state));
      json.value("heartbeat_misses", beat != nullptr ? beat->misses : 0u);
      json.value("emcy", std::uint32_t{n.emcy_code});
      json.end_object();
    }
    bus_errors = master->bus_errors();
  }
  json.end_array();
  json.value("bus_errors", bus_errors);
  if (master != nullptr) json.value("stop_cause", drivers::base::to_string(master->stop_cause()));
}

}  // namespace socnav::firmware
