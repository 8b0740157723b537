#pragma once
// The base's three simulated drives on one end of a CAN port pair (the master holds the other),
// with the faults a real bus shows: a drive fault, a node whose frames stop (lost heartbeat), an
// SDO write refused, bus-off, a slow node (its replies late), a node that never boots.
#include <array>
#include <cstddef>
#include <cstdint>

#include "socnav/drivers/base/can_port.hpp"
#include "socnav/drivers/base/canopen_base.hpp"
#include "socnav/drivers/base/sim/simulated_drive.hpp"
#include "socnav/hal/ring_buffer.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::drivers::base::sim {

class SimulatedDriveSet {
 public:
  static constexpr std::size_t kDrives = 3;

  // Power on every drive on `port` (the far end from the master), at rest and without faults.
  void power_on(CanPort& port, const std::array<std::uint8_t, kDrives>& nodes);
  // Delivers what the master sent by `now_ns`, and sends what is due (replies, heartbeats).
  void service(hal::TimeNs now_ns);
  void advance(hal::TimeNs dt_ns);

  const SimulatedDrive& drive(std::size_t k) const { return drives_[k]; }
  // Faults, by drive (0 right wheel, 1 left wheel, 2 roll).
  void raise_fault(std::size_t k, std::uint16_t code);
  void clear_fault(std::size_t k) { drives_[k].clear_fault(); }
  void set_silent(std::size_t k, bool silent) { lines_[k].silent = silent; }
  // A brown-out: the drive boots again and has lost its set-up (its encoder keeps counting).
  void reboot(std::size_t k);
  // A node that never boots: silent from now, including a boot-up it had not yet sent.
  void set_never_boots(std::size_t k, bool never) {
    lines_[k].never_boots = never;
    if (never) lines_[k].queue.clear();
  }
  void set_reply_delay(std::size_t k, hal::TimeNs delay_ns) { lines_[k].delay_ns = delay_ns; }
  void refuse_writes(std::size_t k, std::uint16_t index, std::uint32_t code) {
    drives_[k].refuse_writes(index, code);
  }
  void ignore_writes(std::size_t k, std::uint16_t index) { drives_[k].ignore_writes(index); }
  // The bus goes off (nothing passes, and the master's controller says so), or comes back.
  void set_bus_off(bool off);

  std::uint32_t frames_in() const { return frames_in_; }
  std::uint32_t frames_out() const { return frames_out_; }
  std::uint32_t frames_lost() const { return frames_lost_; }

 private:
  struct Pending {
    CanFrame frame;
    hal::TimeNs due_ns = 0;
  };
  // A drive's transmit line: what it sends waits here until due (a slow node's delay).
  class Line final : public FrameSink {
   public:
    void put(const CanFrame& frame) override;
    hal::TimeNs now_ns = 0;
    hal::TimeNs delay_ns = 0;
    bool silent = false;
    bool never_boots = false;
    hal::RingBuffer<Pending, 64> queue;
    std::uint32_t lost = 0;
  };

  void send_due(hal::TimeNs now_ns);

  CanPort* port_ = nullptr;
  std::array<SimulatedDrive, kDrives> drives_{};
  std::array<Line, kDrives> lines_{};
  bool bus_off_ = false;
  std::uint32_t frames_in_ = 0, frames_out_ = 0, frames_lost_ = 0;
};

// The master's bring-up against `drives`: both serviced in turn, `turn_ns` of the master's own
// time a turn from `start_ns`, until it is done or fails (its timeouts bound the turns). A
// simulated bus needs no simulated time to pass. `end_ns` is the time the bring-up reached; the
// caller starts the master's operation on its own clock.
CanopenBase::BringUp bring_up_against(CanopenBase& master, SimulatedDriveSet& drives,
                                      hal::TimeNs start_ns, hal::TimeNs turn_ns,
                                      hal::TimeNs& end_ns);

}  // namespace socnav::drivers::base::sim
