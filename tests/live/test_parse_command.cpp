// The page's messages: what parseCommand takes, and what it refuses with which message.
#include <stride/live/parse_command.hpp>

#include <gtest/gtest.h>

#include <string>

namespace stride::live {
namespace {

Command accepted(const std::string& text) {
  auto r = parseCommand(text, 7);
  if (const auto* e = std::get_if<ParseError>(&r)) ADD_FAILURE() << text << ": " << e->message;
  return std::holds_alternative<Command>(r) ? std::get<Command>(r) : Command{};
}

std::string refused(const std::string& text) {
  auto r = parseCommand(text, 7);
  if (std::holds_alternative<Command>(r)) {
    ADD_FAILURE() << text << " was accepted";
    return {};
  }
  return std::get<ParseError>(r).message;
}

TEST(ParseCommand, SetTakesEveryValueType) {
  Command c = accepted(R"({"type":"set","id":12,"object":"hand","parameter":"target","value":[1.5,-0.25,0.9]})");
  EXPECT_EQ(c.kind, CommandKind::Set);
  EXPECT_EQ(c.client, 7u);
  EXPECT_EQ(c.id, 12);
  EXPECT_STREQ(c.object.data(), "hand");
  EXPECT_STREQ(c.parameter.data(), "target");
  EXPECT_EQ(c.value_kind, ValueKind::Array);
  ASSERT_EQ(c.count, 3);
  EXPECT_EQ(c.values[1], -0.25);
  EXPECT_EQ(accepted(R"({"type":"set","object":"a","parameter":"kp","value":2.5})").value_kind, ValueKind::Real);
  EXPECT_EQ(accepted(R"({"type":"set","object":"a","parameter":"n","value":3})").value_kind, ValueKind::Integer);
  EXPECT_EQ(accepted(R"({"type":"set","object":"a","parameter":"on","value":true})").value_kind, ValueKind::Boolean);
  Command text = accepted(R"({"type":"set","object":"a","parameter":"mode","value":"walk"})");
  EXPECT_EQ(text.value_kind, ValueKind::Text);
  EXPECT_STREQ(text.text.data(), "walk");
}

TEST(ParseCommand, PushActiveStepReload) {
  Command p = accepted(R"({"type":"push","body":"torso","impulse":[0,15,0],"duration":0.1})");
  EXPECT_EQ(p.kind, CommandKind::Push);
  EXPECT_STREQ(p.text.data(), "torso");
  EXPECT_EQ(p.values[1], 15.0);
  EXPECT_EQ(p.duration, 0.1);
  Command a = accepted(R"({"type":"active","term":"hand","on":false})");
  EXPECT_EQ(a.kind, CommandKind::Active);
  EXPECT_FALSE(a.flag);
  EXPECT_EQ(accepted(R"({"type":"step","cycles":20})").cycles, 20);
  EXPECT_EQ(accepted(R"({"type":"step"})").cycles, 1);
  EXPECT_EQ(accepted(R"({"type":"pause"})").kind, CommandKind::Pause);
  EXPECT_EQ(accepted(R"({"type":"resume"})").kind, CommandKind::Resume);
  Command r = accepted(R"({"type":"reload","hierarchy":"walk.xml"})");
  EXPECT_EQ(r.kind, CommandKind::Reload);
  EXPECT_STREQ(r.text.data(), "walk.xml");
}

TEST(ParseCommand, RefusesWithTheFieldAndWhatWasExpected) {
  EXPECT_EQ(refused("{not json"), "message: not JSON (expected a JSON object with a field 'type')");
  EXPECT_EQ(refused("[1,2]"), "message: a JSON array (expected an object with a field 'type')");
  EXPECT_EQ(refused(R"({"id":1})"), "message: field 'type' missing (expected one of set, active, push, pause, resume, step, reload)");
  EXPECT_EQ(refused(R"({"type":"jump"})"),
            "message: unknown command 'jump' (expected one of set, active, push, pause, resume, step, reload)");
  EXPECT_EQ(refused(R"({"type":"set","object":"hand","value":1})"),
            "set: field 'parameter' missing (expected the name of one of its declared parameters)");
  EXPECT_EQ(refused(R"({"type":"set","object":3,"parameter":"kp","value":1})"),
            "set: field 'object' is number (expected the name of a term or component)");
  EXPECT_EQ(refused(R"({"type":"set","object":"hand","parameter":"kp","value":null})"),
            "set: field 'value' is null (expected a number, true/false, a text or an array of numbers)");
  EXPECT_EQ(refused(R"({"type":"set","object":"hand","parameter":"target","value":[1,"x",2]})"),
            "set: field 'value' element 1 is string (expected a number)");
  EXPECT_EQ(refused(R"({"type":"push","body":"torso","impulse":[0,15],"duration":0.1})"),
            "push: field 'impulse' is not an array of 3 numbers (expected [jx, jy, jz] in N·s)");
  EXPECT_NE(refused(R"({"type":"push","body":"torso","impulse":[0,1e6,0],"duration":0.1})").find("expected at most"), std::string::npos);
  EXPECT_NE(refused(R"({"type":"push","body":"torso","impulse":[0,1,0],"duration":0})").find("field 'duration'"), std::string::npos);
  EXPECT_NE(refused(R"({"type":"push","body":"","impulse":[0,1,0],"duration":0.1})").find("field 'body' is empty"), std::string::npos);
  EXPECT_NE(refused(R"({"type":"step","cycles":0})").find("expected a whole number from 1 to 10000"), std::string::npos);
  EXPECT_NE(refused(R"({"type":"active","term":"hand","on":"yes"})").find("field 'on' is string"), std::string::npos);
  EXPECT_NE(refused(R"({"type":"pause","id":"one"})").find("field 'id' is string"), std::string::npos);
}

TEST(ParseCommand, RefusesWhatDoesNotFitItsRecord) {
  const std::string long_name(kNameCapacity + 1, 'a');
  EXPECT_NE(refused(R"({"type":"set","object":")" + long_name + R"(","parameter":"kp","value":1})").find("bytes long (at most 63)"),
            std::string::npos);
  std::string many = "[";
  for (std::size_t i = 0; i <= kValueCapacity; ++i) many += (i ? ",1" : "1");
  EXPECT_NE(refused(R"({"type":"set","object":"a","parameter":"v","value":)" + many + "]}").find("at most 32"), std::string::npos);
}

TEST(ParseCommand, KeepsTheIdOfARefusedMessage) {
  auto r = parseCommand(R"({"type":"set","id":41,"object":"hand"})", 1);
  ASSERT_TRUE(std::holds_alternative<ParseError>(r));
  EXPECT_EQ(std::get<ParseError>(r).id, 41);
}

}  // namespace
}  // namespace stride::live
