#include "socnav/drivers/base/sim/simulated_drive_set.hpp"

#include <linux/can/error.h>

namespace socnav::drivers::base::sim {

void SimulatedDriveSet::Line::put(const CanFrame& frame) {
  if (silent || never_boots) {
    ++lost;
    return;
  }
  // A full line loses its oldest frame, as a transmit queue that overflowed would.
  if (queue.full()) ++lost;
  (void)queue.push({frame, now_ns + delay_ns});
}

void SimulatedDriveSet::power_on(CanPort& port, const std::array<std::uint8_t, kDrives>& nodes) {
  port_ = &port;
  bus_off_ = false;
  frames_in_ = frames_out_ = frames_lost_ = 0;
  for (std::size_t k = 0; k < kDrives; ++k) {
    lines_[k] = Line{};  // and no fault: a fresh set
    drives_[k] = SimulatedDrive{};
    drives_[k].power_on(nodes[k], lines_[k]);
  }
}

void SimulatedDriveSet::service(hal::TimeNs now_ns) {
  if (port_ == nullptr) return;
  for (Line& line : lines_) line.now_ns = now_ns;
  CanFrame frame;
  while (port_->receive(frame)) {
    ++frames_in_;
    if (bus_off_) {
      ++frames_lost_;
      continue;
    }
    for (std::size_t k = 0; k < kDrives; ++k) {
      if (!lines_[k].never_boots) drives_[k].receive(frame, now_ns, lines_[k]);
    }
  }
  for (std::size_t k = 0; k < kDrives; ++k) {
    if (!lines_[k].never_boots) drives_[k].tick(now_ns, lines_[k]);
  }
  send_due(now_ns);
}

void SimulatedDriveSet::send_due(hal::TimeNs now_ns) {
  for (Line& line : lines_) {
    while (!line.queue.empty() && line.queue[0].due_ns <= now_ns) {
      Pending p;
      (void)line.queue.pop(p);
      if (bus_off_) {
        ++frames_lost_;
      } else if (port_->send(p.frame)) {
        ++frames_out_;
      } else {
        ++frames_lost_;
      }
    }
  }
}

void SimulatedDriveSet::advance(hal::TimeNs dt_ns) {
  for (SimulatedDrive& d : drives_) d.advance(dt_ns);
}

void SimulatedDriveSet::reboot(std::size_t k) {
  drives_[k].power_on(drives_[k].node(), lines_[k]);
  send_due(lines_[k].now_ns);  // its boot-up goes out at once
}

void SimulatedDriveSet::raise_fault(std::size_t k, std::uint16_t code) {
  drives_[k].raise_fault(code, lines_[k]);
  send_due(lines_[k].now_ns);  // its EMCY goes out at once
}

void SimulatedDriveSet::set_bus_off(bool off) {
  if (off == bus_off_ || port_ == nullptr) return;
  bus_off_ = off;
  // The master's controller reports its own state in an error frame.
  CanFrame error;
  error.id = kCanErrorFlag | (off ? CAN_ERR_BUSOFF : CAN_ERR_RESTARTED);
  error.dlc = CAN_ERR_DLC;
  (void)port_->send(error);
}

CanopenBase::BringUp bring_up_against(CanopenBase& master, SimulatedDriveSet& drives,
                                      hal::TimeNs start_ns, hal::TimeNs turn_ns,
                                      hal::TimeNs& end_ns) {
  for (end_ns = start_ns;; end_ns += turn_ns) {
    const CanopenBase::BringUp step = master.bring_up_step(end_ns);
    if (step != CanopenBase::BringUp::kRunning) return step;
    drives.service(end_ns);
  }
}

}  // namespace socnav::drivers::base::sim
