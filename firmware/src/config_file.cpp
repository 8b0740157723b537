// Configuration file reading (yaml-cpp) and printing. yaml-cpp reports errors by throwing, so this
// translation unit is built with exceptions and catches them all at its boundary; it runs at init
// only, where the heap may be used.
#include "socnav/firmware/config_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "socnav/firmware/config_schema.hpp"

namespace socnav::firmware {
namespace {

using hal::Error;
using hal::ErrorCode;

constexpr int kMaxDepth = 8;  // deeper nesting than the schema has is an error, not a recursion

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// Follows a dotted path through nested maps without creating entries.
YAML::Node find(const YAML::Node& root, std::string_view path) {
  YAML::Node node = root;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t dot = path.find('.', begin);
    const std::string key(
        path.substr(begin, dot == std::string_view::npos ? path.npos : dot - begin));
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& const_node = node;
    YAML::Node next = const_node[key];
    if (!next.IsDefined()) return next;
    node.reset(next);
    if (dot == std::string_view::npos) break;
    begin = dot + 1;
  }
  return node;
}

class LoadVisitor final : public ConfigVisitor {
 public:
  LoadVisitor(const YAML::Node& root, const char* origin) : root_(root), origin_(origin) {}

  void u32(std::string_view path, std::uint32_t& value, std::uint32_t min, std::uint32_t max,
           const char* doc) override {
    const YAML::Node node = scalar(path);
    if (!node) return;
    const std::string& s = node.Scalar();
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (s.empty() || s[0] == '-' || s[0] == '+' || *end != '\0' || errno == ERANGE) {
      fail(node, path, "'%s' is not a whole number; expected %u to %u (%s)", s.c_str(), min, max,
           doc);
    } else if (v < min || v > max) {
      fail(node, path, "%s is out of range %u to %u (%s)", s.c_str(), min, max, doc);
    } else {
      value = static_cast<std::uint32_t>(v);
    }
  }

  void f64(std::string_view path, double& value, double min, double max, const char* doc) override {
    const YAML::Node node = scalar(path);
    if (!node) return;
    const std::string& s = node.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v)) {
      fail(node, path, "'%s' is not a number; expected %g to %g (%s)", s.c_str(), min, max, doc);
    } else if (v < min || v > max) {
      fail(node, path, "%s is out of range %g to %g (%s)", s.c_str(), min, max, doc);
    } else {
      value = v;
    }
  }

  void boolean(std::string_view path, bool& value, const char* doc) override {
    const YAML::Node node = scalar(path);
    if (!node) return;
    const std::string& s = node.Scalar();
    if (s == "true") {
      value = true;
    } else if (s == "false") {
      value = false;
    } else {
      fail(node, path, "'%s' is not true or false (%s)", s.c_str(), doc);
    }
  }

  void text(std::string_view path, ConfigText& value, const char* doc) override {
    const YAML::Node node = scalar(path);
    if (!node) return;
    if (!value.assign(node.Scalar())) {
      fail(node, path, "'%s' is longer than %zu characters (%s)", node.Scalar().c_str(),
           value.capacity() - 1, doc);
    }
  }

  void choice(std::string_view path, std::uint32_t& index,
              std::span<const std::string_view> allowed, const char* doc) override {
    const YAML::Node node = scalar(path);
    if (!node) return;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < allowed.size(); ++i) {
      if (allowed[i] == node.Scalar()) {
        index = static_cast<std::uint32_t>(i);
        return;
      }
      names.emplace_back(allowed[i]);
    }
    fail(node, path, "'%s' is not one of: %s (%s)", node.Scalar().c_str(), join(names).c_str(),
         doc);
  }

  const std::vector<std::string>& known_paths() const { return known_; }
  bool failed() const { return failed_; }
  const Error& error() const { return error_; }

  __attribute__((format(printf, 4, 5))) void fail(const YAML::Node& node, std::string_view path,
                                                  const char* fmt, ...) {
    if (failed_) return;  // the first problem is the one to fix first
    char detail[200];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(detail, sizeof detail, fmt, args);
    va_end(args);
    error_ = Error::make(ErrorCode::kInvalidArgument, "%s:%d: %.*s: %s", origin_,
                         node.Mark().line + 1, static_cast<int>(path.size()), path.data(), detail);
    failed_ = true;
  }

 private:
  // The scalar at `path`, or an undefined node when the file does not set it.
  YAML::Node scalar(std::string_view path) {
    known_.emplace_back(path);
    YAML::Node node = find(root_, path);
    if (!node.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    if (!node.IsScalar()) {
      fail(node, path, "expected a single value, found a %s",
           node.IsMap()        ? "mapping"
           : node.IsSequence() ? "list"
                               : "null");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    return node;
  }

  const YAML::Node& root_;
  const char* origin_;
  std::vector<std::string> known_;
  Error error_;
  bool failed_ = false;
};

bool has_child_paths(const std::vector<std::string>& known, const std::string& prefix) {
  for (const std::string& k : known) {
    if (k.size() > prefix.size() && k.compare(0, prefix.size(), prefix) == 0 &&
        k[prefix.size()] == '.') {
      return true;
    }
  }
  return false;
}

// The keys the schema allows directly under `prefix` ("" for the top level).
std::string keys_under(const std::vector<std::string>& known, const std::string& prefix) {
  std::vector<std::string> keys;
  const std::size_t skip = prefix.empty() ? 0 : prefix.size() + 1;
  for (const std::string& k : known) {
    if (!prefix.empty() &&
        (k.compare(0, prefix.size(), prefix) != 0 || k.size() <= skip || k[prefix.size()] != '.')) {
      continue;
    }
    const std::string child = k.substr(skip, k.find('.', skip) - skip);
    bool seen = false;
    for (const std::string& existing : keys) seen = seen || existing == child;
    if (!seen) keys.push_back(child);
  }
  return join(keys);
}

// Walks the file's keys and reports the first one the schema does not know.
void check_keys(const YAML::Node& map, const std::string& prefix, int depth, LoadVisitor& v) {
  if (depth > kMaxDepth) {
    v.fail(map, prefix, "nested deeper than the schema");
    return;
  }
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    bool exact = false;
    for (const std::string& k : v.known_paths()) exact = exact || k == path;
    const bool parent = has_child_paths(v.known_paths(), path);
    if (!exact && !parent) {
      v.fail(entry.first, path, "unknown key (known %s%s: %s)",
             prefix.empty() ? "at the top level" : "under ", prefix.c_str(),
             keys_under(v.known_paths(), prefix).c_str());
      return;
    }
    if (parent) {
      if (!entry.second.IsMap()) {
        v.fail(entry.second, path, "expected a mapping with keys: %s",
               keys_under(v.known_paths(), path).c_str());
        return;
      }
      check_keys(entry.second, path, depth + 1, v);
    }
  }
}

hal::Result<Config> load_from_node(const YAML::Node& root, const char* origin) {
  if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
    return Error::make(ErrorCode::kParseError, "%s:%d: expected a mapping of settings at the top",
                       origin, root.Mark().line + 1);
  }
  Config config;
  LoadVisitor visitor(root, origin);
  visit_config(config, visitor);
  if (!visitor.failed() && root.IsMap()) check_keys(root, "", 0, visitor);
  if (visitor.failed()) return visitor.error();
  const hal::FixedString<256> problem = cross_check(config);
  if (!problem.empty()) {
    return Error::make(ErrorCode::kInvalidArgument, "%s: %s", origin, problem.c_str());
  }
  return config;
}

}  // namespace

hal::Result<Config> load_config_text(const char* text, const char* origin) {
  try {
    return load_from_node(YAML::Load(text), origin);
  } catch (const YAML::Exception& e) {
    return Error::make(ErrorCode::kParseError, "%s:%d:%d: %s", origin, e.mark.line + 1,
                       e.mark.column + 1, e.msg.c_str());
  } catch (const std::exception& e) {
    return Error::make(ErrorCode::kParseError, "%s: %s", origin, e.what());
  }
}

hal::Result<Config> load_config_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Error::make(ErrorCode::kNotFound, "%s: cannot open the configuration file: %s", path,
                       std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return load_config_text(text.str().c_str(), path);
}

namespace {

class PrintVisitor final : public ConfigVisitor {
 public:
  explicit PrintVisitor(std::FILE* out) : out_(out) {}

  void u32(std::string_view path, std::uint32_t& value, std::uint32_t min, std::uint32_t max,
           const char* doc) override {
    char line[64];
    std::snprintf(line, sizeof line, "%u", value);
    emit(path, line, doc, "range %u to %u", min, max);
  }
  void f64(std::string_view path, double& value, double min, double max, const char* doc) override {
    char line[64];
    std::snprintf(line, sizeof line, "%g", value);
    emit(path, line, doc, "range %g to %g", min, max);
  }
  void boolean(std::string_view path, bool& value, const char* doc) override {
    emit(path, value ? "true" : "false", doc, "true or false");
  }
  void text(std::string_view path, ConfigText& value, const char* doc) override {
    std::string quoted = "\"";
    for (char c : value.view())
      quoted += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    quoted += "\"";
    emit(path, quoted.c_str(), doc, "text");
  }
  void choice(std::string_view path, std::uint32_t& index,
              std::span<const std::string_view> allowed, const char* doc) override {
    std::vector<std::string> names(allowed.begin(), allowed.end());
    emit(path, std::string(allowed[index]).c_str(), doc, "one of %s", join(names).c_str());
  }

 private:
  __attribute__((format(printf, 5, 6))) void emit(std::string_view path, const char* value,
                                                  const char* doc, const char* range_fmt, ...) {
    std::vector<std::string> parts;
    std::size_t begin = 0;
    for (;;) {
      const std::size_t dot = path.find('.', begin);
      parts.emplace_back(path.substr(begin, dot == path.npos ? path.npos : dot - begin));
      if (dot == path.npos) break;
      begin = dot + 1;
    }
    // Open the sections this path enters that the previous one did not share.
    std::size_t shared = 0;
    while (shared + 1 < parts.size() && shared + 1 < previous_.size() &&
           parts[shared] == previous_[shared]) {
      ++shared;
    }
    for (std::size_t level = shared; level + 1 < parts.size(); ++level) {
      if (level == 0) std::fputc('\n', out_);
      std::fprintf(out_, "%*s%s:\n", static_cast<int>(2 * level), "", parts[level].c_str());
    }
    char range[160];
    va_list args;
    va_start(args, range_fmt);
    std::vsnprintf(range, sizeof range, range_fmt, args);
    va_end(args);
    std::fprintf(out_, "%*s%s: %s  # %s; %s\n", static_cast<int>(2 * (parts.size() - 1)), "",
                 parts.back().c_str(), value, doc, range);
    previous_ = parts;
  }

  std::FILE* out_;
  std::vector<std::string> previous_;
};

}  // namespace

void print_config(const Config& config, std::FILE* out) {
  std::fprintf(out,
               "# socnav firmware configuration. Every key is optional: a missing key keeps the\n"
               "# default shown here. Stage budgets are the %.*s table's.\n",
               static_cast<int>(kTargetName.size()), kTargetName.data());
  Config copy = config;  // the visitor interface takes fields by reference
  PrintVisitor printer(out);
  visit_config(copy, printer);
}

}  // namespace socnav::firmware
