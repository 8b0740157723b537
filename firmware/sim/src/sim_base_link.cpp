#include "socnav/sim/sim_base_link.hpp"

namespace socnav::firmware {
namespace {

// One bring-up turn of the master's own clock; its timeouts bound the turns.
constexpr hal::TimeNs kBringUpTurnNs = hal::kNsPerMs;

}  // namespace

void SimBaseLink::init(bool through_canopen, const drivers::base::CanopenBaseConfig& config) {
  through_canopen_ = through_canopen;
  config_ = config;
}

hal::Status SimBaseLink::begin_run() {
  world_.set_actuator(nullptr);
  faults_ = {};
  world_.base().set_dead(false);
  if (!through_canopen_) return hal::Status::success();
  master_end_.close();
  drive_end_.close();
  hal::Status pair = drivers::base::CanPort::open_pair(master_end_, drive_end_);
  if (!pair) return pair;
  drives_.power_on(drive_end_, config_.nodes);
  hal::Status opened = master_.open(master_end_, config_);
  if (!opened) return opened;
  hal::TimeNs reached_ns = 0;
  if (drivers::base::sim::bring_up_against(master_, drives_, world_.now_ns(), kBringUpTurnNs,
                                           reached_ns) !=
      drivers::base::CanopenBase::BringUp::kDone) {
    return hal::Error::make(hal::ErrorCode::kUnavailable, "base through CANopen: %s",
                            master_.bring_up_error().c_str());
  }
  master_.begin_operation();
  world_.set_actuator(this);
  return hal::Status::success();
}

void SimBaseLink::set_faults(const BaseFaults& f) {
  if (!through_canopen_) {
    world_.base().set_dead(f.any());
    faults_ = f;
    return;
  }
  constexpr std::size_t kLeftWheel = 1, kRoll = 2;
  constexpr std::uint16_t kOverCurrent = 0x2310;
  if (f.drive_fault && !faults_.drive_fault) drives_.raise_fault(kLeftWheel, kOverCurrent);
  if (!f.drive_fault && faults_.drive_fault) drives_.clear_fault(kLeftWheel);
  if (f.heartbeat_loss != faults_.heartbeat_loss) drives_.set_silent(kRoll, f.heartbeat_loss);
  if (f.bus_off != faults_.bus_off) drives_.set_bus_off(f.bus_off);
  faults_ = f;
}

void SimBaseLink::actuate(hal::TimeNs now_ns, hal::TimeNs dt_ns, hal::sim::SimRobot& robot) {
  drives_.service(now_ns);
  drives_.advance(dt_ns);
  const double per = config_.counts_per_rad;
  // The encoders count what each wheel turned; the ground it covered is that over the wheel's
  // reading (odometry_drift.hpp), so the master's odometry strays as the drift says.
  const hal::sim::OdometryDrift& drift = world_.settings().odometry_drift;
  hal::Random& slip = world_.slip_random();
  const double right = drift.any() ? 1.0 / drift.right_reading(slip) : 1.0;
  const double left = drift.any() ? 1.0 / drift.left_reading(slip) : 1.0;
  const drivers::base::JointRates rates{drives_.drive(0).velocity() / per * right,
                                        drives_.drive(1).velocity() / per * left,
                                        drives_.drive(2).velocity() / per};
  const double phi = drives_.drive(2).position() / per;
  const drivers::base::BodyTwist twist = drivers::base::body_twist(config_.geometry, rates, phi);
  robot.set_velocity(twist.vx_mps, twist.vy_mps, twist.omega_radps);
}

hal::CommandResult SimBaseLink::command(const hal::VelocityCommand& cmd) {
  return through_canopen_ ? master_.command(cmd) : world_.base().command(cmd);
}

hal::CommandResult SimBaseLink::stop(hal::TimeNs now_ns) {
  return through_canopen_ ? master_.stop(now_ns) : world_.base().stop(now_ns);
}

hal::ReadResult SimBaseLink::read_odometry(hal::Odometry& out) {
  return through_canopen_ ? master_.read_odometry(out) : world_.base().read_odometry(out);
}

hal::DeviceHealth SimBaseLink::health() const {
  return through_canopen_ ? master_.health() : world_.base().health();
}

}  // namespace socnav::firmware
