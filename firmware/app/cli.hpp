#pragma once
// Command-line parsing shared by the programs: `--name value` options and `--name` switches from
// a table, with a clear message for anything unknown, missing or malformed.
#include <cstdint>
#include <cstdio>
#include <span>
#include <string_view>

namespace socnav::app {

struct CliOption {
  std::string_view name;   // without the leading dashes
  const char* value_name;  // nullptr for a switch
  const char* help;
};

class Cli {
 public:
  static constexpr std::size_t kMaxOptions = 32;

  Cli(const char* program, const char* summary, std::span<const CliOption> options)
      : program_(program), summary_(summary), options_(options) {}

  // False after printing the problem (or the help, with `help_shown`).
  bool parse(int argc, char** argv);
  bool help_shown() const { return help_shown_; }

  bool has(std::string_view name) const;
  const char* text(std::string_view name, const char* fallback) const;
  // Parses an unsigned number option; prints the problem and returns false when malformed.
  bool number(std::string_view name, std::uint64_t fallback, std::uint64_t min, std::uint64_t max,
              std::uint64_t& out) const;
  // The same for a decimal number from min to max.
  bool real(std::string_view name, double fallback, double min, double max, double& out) const;
  void print_help(std::FILE* out) const;

 private:
  std::size_t find(std::string_view name) const;

  const char* program_;
  const char* summary_;
  std::span<const CliOption> options_;
  const char* values_[kMaxOptions] = {};
  bool seen_[kMaxOptions] = {};
  bool help_shown_ = false;
};

}  // namespace socnav::app
