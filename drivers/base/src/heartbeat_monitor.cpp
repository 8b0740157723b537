#include "socnav/drivers/base/heartbeat_monitor.hpp"

namespace socnav::drivers::base {

hal::Status HeartbeatMonitor::watch(std::uint8_t node, hal::TimeNs timeout_ns, hal::TimeNs now_ns) {
  if (node == 0 || node > kMaxNodeId) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "heartbeat: node %u is not a CANopen node id (1 to 127)", node);
  }
  if (timeout_ns <= 0) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "heartbeat: node %u needs a timeout above zero", node);
  }
  NodeHeartbeat* n = find(node);
  if (n == nullptr) {
    if (count_ == kMaxNodes) {
      return hal::Error::make(hal::ErrorCode::kCapacity,
                              "heartbeat: node %u is one more than the %zu watched nodes", node,
                              kMaxNodes);
    }
    n = &nodes_[count_++];
  }
  *n = {};
  n->node = node;
  n->timeout_ns = timeout_ns;
  n->last_ns = now_ns;
  return hal::Status::success();
}

bool HeartbeatMonitor::note(const CanFrame& frame, hal::TimeNs now_ns) {
  const std::optional<Heartbeat> beat = decode_heartbeat(frame);
  if (!beat) return false;
  NodeHeartbeat* n = find(beat->node);
  if (n == nullptr) return false;
  if (n->seen && beat->state == NmtState::kBootUp) ++n->reboots;
  n->seen = true;
  n->state = beat->state;
  n->last_ns = now_ns;
  n->silent = false;
  return true;
}

void HeartbeatMonitor::check(hal::TimeNs now_ns) {
  for (std::size_t k = 0; k < count_; ++k) {
    NodeHeartbeat& n = nodes_[k];
    const bool overdue = now_ns - n.last_ns > n.timeout_ns;
    if (overdue && !n.silent) ++n.misses;
    n.silent = overdue;
  }
}

const NodeHeartbeat* HeartbeatMonitor::node(std::uint8_t id) const {
  for (std::size_t k = 0; k < count_; ++k) {
    if (nodes_[k].node == id) return &nodes_[k];
  }
  return nullptr;
}

NodeHeartbeat* HeartbeatMonitor::find(std::uint8_t id) {
  return const_cast<NodeHeartbeat*>(static_cast<const HeartbeatMonitor*>(this)->node(id));
}

bool HeartbeatMonitor::all_alive() const {
  for (std::size_t k = 0; k < count_; ++k) {
    if (!nodes_[k].seen || nodes_[k].silent) return false;
  }
  return true;
}

}  // namespace socnav::drivers::base
