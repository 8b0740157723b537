#include "cli.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace socnav::app {

std::size_t Cli::find(std::string_view name) const {
  for (std::size_t i = 0; i < options_.size() && i < kMaxOptions; ++i) {
    if (options_[i].name == name) return i;
  }
  return kMaxOptions;
}

bool Cli::parse(int argc, char** argv) {
  for (int a = 1; a < argc; ++a) {
    std::string_view arg = argv[a];
    if (arg == "-h" || arg == "--help") {
      print_help(stdout);
      help_shown_ = true;
      return false;
    }
    if (arg.substr(0, 2) != "--") {
      std::fprintf(stderr, "%s: unexpected argument '%s' (try --help)\n", program_, argv[a]);
      return false;
    }
    std::string_view name = arg.substr(2);
    const char* inline_value = nullptr;
    if (const std::size_t eq = name.find('='); eq != name.npos) {
      inline_value = argv[a] + 2 + eq + 1;
      name = name.substr(0, eq);
    }
    const std::size_t i = find(name);
    if (i == kMaxOptions) {
      std::fprintf(stderr, "%s: unknown option '--%.*s' (try --help)\n", program_,
                   static_cast<int>(name.size()), name.data());
      return false;
    }
    seen_[i] = true;
    if (options_[i].value_name == nullptr) {
      if (inline_value != nullptr) {
        std::fprintf(stderr, "%s: --%.*s takes no value\n", program_, static_cast<int>(name.size()),
                     name.data());
        return false;
      }
      continue;
    }
    if (inline_value != nullptr) {
      values_[i] = inline_value;
    } else if (a + 1 < argc) {
      values_[i] = argv[++a];
    } else {
      std::fprintf(stderr, "%s: --%.*s needs a value (%s)\n", program_,
                   static_cast<int>(name.size()), name.data(), options_[i].value_name);
      return false;
    }
  }
  return true;
}

bool Cli::has(std::string_view name) const {
  const std::size_t i = find(name);
  return i < kMaxOptions && seen_[i];
}

const char* Cli::text(std::string_view name, const char* fallback) const {
  const std::size_t i = find(name);
  return i < kMaxOptions && values_[i] != nullptr ? values_[i] : fallback;
}

namespace {

// `s` read whole by `parse` (a strto* call), within [min, max]; false if not.
template <typename T, typename Parse>
bool read_whole(const char* s, T min, T max, Parse parse, T& out) {
  errno = 0;
  char* end = nullptr;
  const T v = parse(s, &end);
  if (*s == '\0' || *end != '\0' || errno == ERANGE || !(v >= min && v <= max)) return false;
  out = v;
  return true;
}

}  // namespace

bool Cli::number(std::string_view name, std::uint64_t fallback, std::uint64_t min,
                 std::uint64_t max, std::uint64_t& out) const {
  const char* s = text(name, nullptr);
  out = fallback;
  const auto parse = [](const char* p, char** end) -> std::uint64_t {
    return std::strtoull(p, end, 10);
  };
  if (s == nullptr || (*s != '-' && read_whole(s, min, max, parse, out))) return true;
  std::fprintf(stderr, "%s: --%.*s '%s': expected a whole number from %llu to %llu\n", program_,
               static_cast<int>(name.size()), name.data(), s, static_cast<unsigned long long>(min),
               static_cast<unsigned long long>(max));
  return false;
}

bool Cli::real(std::string_view name, double fallback, double min, double max, double& out) const {
  const char* s = text(name, nullptr);
  out = fallback;
  const auto parse = [](const char* p, char** end) { return std::strtod(p, end); };
  if (s == nullptr || read_whole(s, min, max, parse, out)) return true;
  std::fprintf(stderr, "%s: --%.*s '%s': expected a number from %g to %g\n", program_,
               static_cast<int>(name.size()), name.data(), s, min, max);
  return false;
}

void Cli::print_help(std::FILE* out) const {
  std::fprintf(out, "usage: %s [options]\n%s\n\noptions:\n", program_, summary_);
  for (const CliOption& o : options_) {
    char left[64];
    std::snprintf(left, sizeof left, "--%.*s%s%s", static_cast<int>(o.name.size()), o.name.data(),
                  o.value_name ? " " : "", o.value_name ? o.value_name : "");
    std::fprintf(out, "  %-24s %s\n", left, o.help);
  }
}

}  // namespace socnav::app
