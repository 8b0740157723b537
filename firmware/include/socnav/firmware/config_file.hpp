#pragma once
// Reading and printing the YAML configuration file.
#include <cstdio>

#include "socnav/firmware/config.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::firmware {

// Reads `path`. Fields it does not name keep their defaults. An unknown key, a value of the wrong
// type or out of range, or a YAML syntax error is an Error naming the file, line, key and the
// allowed values.
hal::Result<Config> load_config_file(const char* path);
// The same from text in memory; `origin` names it in messages.
hal::Result<Config> load_config_text(const char* text, const char* origin);

// Writes `config` as a YAML file with every field's documentation and range as comments.
void print_config(const Config& config, std::FILE* out);

}  // namespace socnav::firmware
