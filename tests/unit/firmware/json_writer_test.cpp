#include "socnav/firmware/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace socnav::firmware {
namespace {

std::string write(void (*fill)(JsonWriter&)) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  JsonWriter json(out);
  fill(json);
  std::fclose(out);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

TEST(JsonWriter, NestsAndSeparates) {
  const std::string text = write([](JsonWriter& j) {
    j.begin_object();
    j.value("a", 1);
    j.begin_array("list");
    j.begin_object();
    j.value("name", "x");
    j.end_object();
    j.end_array();
    j.begin_object("empty");
    j.end_object();
    j.end_object();
  });
  EXPECT_EQ(text,
            "{\n  \"a\": 1,\n  \"list\": [\n    {\n      \"name\": \"x\"\n    }\n  ],\n"
            "  \"empty\": {}\n}");
}

TEST(JsonWriter, EscapesStringsAndWritesNonFiniteAsNull) {
  const std::string text = write([](JsonWriter& j) {
    j.begin_object();
    j.value("s", "say \"hi\"\\\n");
    j.value("nan", std::nan(""));
    j.value("flag", true);
    j.end_object();
  });
  EXPECT_NE(text.find("\"say \\\"hi\\\"\\\\\\n\""), std::string::npos);
  EXPECT_NE(text.find("\"nan\": null"), std::string::npos);
  EXPECT_NE(text.find("\"flag\": true"), std::string::npos);
}

}  // namespace
}  // namespace socnav::firmware
