// libFuzzer target: CAN frames from the bus into the base's CANopen master while it drives three
// simulated CiA 402 drives (SDO replies, EMCYs, PDOs, heartbeats, NMT and error frames, well
// formed or not, among the drives' own). Each input is 16-byte frames in Linux's can_frame
// layout; after every four the loop runs a cycle. Invariant: whenever the master has a reason
// to stop, it commands zero. The bus is the port's memory link: through a socketpair, the
// bring-up's system calls took two thirds of every run.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#include "socnav/drivers/base/can_port.hpp"
#include "socnav/drivers/base/canopen_base.hpp"
#include "socnav/drivers/base/sim/simulated_drive_set.hpp"
#include "socnav/hal/sim/virtual_clock.hpp"

namespace base = socnav::drivers::base;
namespace hal = socnav::hal;

namespace {

constexpr hal::TimeNs kCycle = 100 * hal::kNsPerMs;
constexpr hal::TimeNs kStep = 5 * hal::kNsPerMs;

struct Bench {
  hal::sim::VirtualClock clock;
  base::CanMemoryLink bus;  // outlives its ends
  base::CanPort master_end, drive_end;
  base::sim::SimulatedDriveSet drives;
  base::CanopenBase master{clock};

  bool bring_up() {
    const base::CanopenBaseConfig config;
    base::CanPort::open_memory_pair(bus, master_end, drive_end);
    drives.power_on(drive_end, config.nodes);
    if (!master.open(master_end, config)) return false;
    hal::TimeNs reached_ns = 0;
    if (base::sim::bring_up_against(master, drives, clock.now_ns(), hal::kNsPerMs, reached_ns) !=
        base::CanopenBase::BringUp::kDone)
      return false;
    clock.reset(reached_ns);
    master.begin_operation();
    return true;
  }

  void cycle() {
    hal::Odometry odometry;
    (void)master.read_odometry(odometry);
    (void)master.command({0.2f, 0.0f, 0.3f, clock.now_ns()});
    const bool stopping = master.stop_cause() != base::BaseStopCause::kNone;
    const base::JointRates& q = master.commanded_rates();
    if (stopping && (q.right_radps != 0.0 || q.left_radps != 0.0 || q.roll_radps != 0.0))
      std::abort();
    for (hal::TimeNs t = 0; t < kCycle; t += kStep) {
      drives.service(clock.now_ns());
      drives.advance(kStep);
      clock.advance(kStep);
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Bench* bench = nullptr;  // a fresh bench each input, in the same storage
  alignas(Bench) static unsigned char storage[sizeof(Bench)];
  if (bench != nullptr) bench->~Bench();
  bench = new (storage) Bench;
  if (!bench->bring_up()) std::abort();  // the drives are the simulator's own: it must come up
  for (int k = 0; k < 3; ++k) bench->cycle();
  std::size_t frames = 0;
  for (std::size_t at = 0; at + sizeof(base::CanFrame) <= size; at += sizeof(base::CanFrame)) {
    base::CanFrame frame;
    std::memcpy(&frame, data + at, sizeof frame);
    (void)bench->drive_end.send(frame);  // the pair carries whatever was written, as a bus
    if (++frames % 4 == 0) bench->cycle();
  }
  for (int k = 0; k < 3; ++k) bench->cycle();
  return 0;
}
