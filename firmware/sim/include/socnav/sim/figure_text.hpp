#pragma once
// A figure as printed for people: "-" where there was nothing to measure (no one aware, no run
// that reached the goal), never "nan".
#include <cmath>
#include <cstdio>

namespace socnav::firmware {

struct FigureText {
  char text[32];
  FigureText(const char* fmt, double v) {
    if (std::isnan(v)) {
      std::snprintf(text, sizeof text, "-");
    } else {
      std::snprintf(text, sizeof text, fmt, v);
    }
  }
};

}  // namespace socnav::firmware
