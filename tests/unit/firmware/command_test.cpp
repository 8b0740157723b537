#include "socnav/firmware/command.hpp"

#include <gtest/gtest.h>

namespace socnav::firmware {
namespace {

TEST(Command, ParsesAGoalWithItsOptionalFields) {
  Command c;
  const CommandParse p = parse_command(R"({"cmd":"goal","x":3.5,"y":-1e-1,"yaw":1.57,"id":7})"
                                       "\n",
                                       c);
  ASSERT_TRUE(p.ok()) << p.message.c_str();
  EXPECT_EQ(c.kind, CommandKind::kGoal);
  EXPECT_DOUBLE_EQ(c.x_m, 3.5);
  EXPECT_DOUBLE_EQ(c.y_m, -0.1);
  EXPECT_TRUE(c.has_yaw);
  EXPECT_DOUBLE_EQ(c.yaw_rad, 1.57);
  EXPECT_TRUE(c.has_id);
  EXPECT_EQ(c.id, 7);
  EXPECT_FALSE(c.has_secret);
}

TEST(Command, ReadsEveryCommandByName) {
  const std::pair<const char*, CommandKind> cases[] = {
      {R"({"cmd":"cancel"})", CommandKind::kCancel},
      {R"({"cmd":"stop"})", CommandKind::kStop},
      {R"({"cmd":"resume"})", CommandKind::kResume},
      {R"({"cmd":"status"})", CommandKind::kStatus},
      {R"({"cmd":"watch"})", CommandKind::kWatch},
      {R"({"cmd":"record"})", CommandKind::kRecord},
      {R"({"cmd":"localise"})", CommandKind::kLocalise},
      {R"({ "cmd" : "set_pose", "x":0, "y":1, "secret":"a\"b" })", CommandKind::kSetPose}};
  for (const auto& [line, kind] : cases) {
    Command c;
    const CommandParse p = parse_command(line, c);
    ASSERT_TRUE(p.ok()) << line << ": " << p.message.c_str();
    EXPECT_EQ(c.kind, kind) << line;
  }
  Command c;
  ASSERT_TRUE(parse_command(R"({"secret":"a\"b","cmd":"stop"})", c).ok());
  EXPECT_EQ(c.secret, "a\"b");
}

TEST(Command, RefusesMalformedLinesWithTheReason) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "expected '{'"},
      {"goal 1 2", "expected '{'"},
      {R"({"cmd":"goal","x":1,)", "at byte"},
      {R"({"cmd":"goal","x":1,"y":2} trailing)", "text after the object"},
      {R"({"cmd":"goal","x":"1","y":2})", "expected a number"},
      {R"({"cmd":"goal","x":1e999,"y":2})", "expected a number"},
      {R"({"cmd":"goal","x":1})", "needs numbers"},
      {R"({"cmd":"stop","x":1})", "takes no position"},
      {R"({"cmd":"stop","speed":1})", "unknown field 'speed'"},
      {R"({"x":1})", "no \"cmd\""},
      {R"({"cmd":"stop","id":1.5})", "whole number"},
      {R"({"cmd":"goal","x":1,"y":2,"yaw":100})", "out of range"},
      {R"({"cmd":"stop","secret":"unterminated)", "unterminated"},
  };
  for (const auto& [line, reason] : cases) {
    Command c;
    const CommandParse p = parse_command(line, c);
    EXPECT_EQ(p.error, CommandError::kMalformed) << line;
    EXPECT_NE(p.message.view().find(reason), std::string_view::npos)
        << line << ": " << p.message.c_str();
  }
}

TEST(Command, TellsAnUnknownCommandFromAMalformedLine) {
  Command c;
  const CommandParse p = parse_command(R"({"id":4,"cmd":"dance"})", c);
  EXPECT_EQ(p.error, CommandError::kUnknownCommand);
  EXPECT_NE(p.message.view().find("dance"), std::string_view::npos);
  EXPECT_TRUE(c.has_id);  // the error reply can still name the request
  EXPECT_EQ(c.id, 4);
}

TEST(Command, RefusesAStringLongerThanItsField) {
  Command c;
  const std::string line = R"({"cmd":"stop","secret":")" + std::string(100, 's') + R"("})";
  const CommandParse p = parse_command(line, c);
  EXPECT_EQ(p.error, CommandError::kMalformed);
  EXPECT_NE(p.message.view().find("longer than"), std::string_view::npos);
}

}  // namespace
}  // namespace socnav::firmware
