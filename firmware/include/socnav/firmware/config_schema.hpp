#pragma once
// The configuration's schema as code: one function walks every field with its path, range and
// documentation, so that loading, validation and the printed defaults all read the same list.
#include <cstdint>
#include <span>
#include <string_view>

#include "socnav/firmware/config.hpp"

namespace socnav::firmware {

class ConfigVisitor {
 public:
  virtual ~ConfigVisitor() = default;
  virtual void u32(std::string_view path, std::uint32_t& value, std::uint32_t min,
                   std::uint32_t max, const char* doc) = 0;
  virtual void f64(std::string_view path, double& value, double min, double max,
                   const char* doc) = 0;
  virtual void boolean(std::string_view path, bool& value, const char* doc) = 0;
  virtual void text(std::string_view path, ConfigText& value, const char* doc) = 0;
  // One of `names`; `index` is the chosen one's position.
  virtual void choice(std::string_view path, std::uint32_t& index,
                      std::span<const std::string_view> names, const char* doc) = 0;
};

// Visits every field of `config` in file order.
void visit_config(Config& config, ConfigVisitor& visitor);

// Checks that hold between fields (the budgets fit in the period, ...). Empty when consistent.
hal::FixedString<256> cross_check(const Config& config);

// The flight recorder's ring for a configuration: recorder.seconds at the loop's rate, 32 kB a
// cycle; at most kMaxRecorderRingMb (a 32-bit robot PC has 2 GB in all).
std::uint64_t recorder_ring_bytes(const Config& config);
inline constexpr std::uint64_t kMaxRecorderRingMb = 512;

}  // namespace socnav::firmware
