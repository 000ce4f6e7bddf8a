// The JSON Command topic and its CommandAck (core/command_message.hpp).
#include "core/command_message.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

namespace fg {
namespace {

using namespace std::string_literals;

CommandMessage accepted(std::string_view payload) {
    auto r = parse_command(payload);
    if (auto* bad = std::get_if<CommandRejection>(&r)) {
        ADD_FAILURE() << "refused: " << bad->error << "\npayload: " << payload;
        return {};
    }
    return std::get<CommandMessage>(r);
}

CommandRejection refused(std::string_view payload) {
    auto r = parse_command(payload);
    if (auto* ok = std::get_if<CommandMessage>(&r)) {
        ADD_FAILURE() << "accepted " << command_name(ok->command) << "\npayload: " << payload;
        return {};
    }
    return std::get<CommandRejection>(r);
}

// The error for `payload`, which must be refused; and it must contain `part`.
void expect_refused(std::string_view payload, const std::string& part) {
    const auto r = refused(payload);
    EXPECT_NE(r.error.find(part), std::string::npos) << "error: " << r.error;
    EXPECT_TRUE(r.error.starts_with("Command: ")) << r.error;
}

TEST(CommandMessage, AcceptsEveryCommand) {
    const auto p = accepted(R"({"cmd":"point","heading":123.4})");
    ASSERT_TRUE(std::holds_alternative<op::Point>(p.command));
    EXPECT_DOUBLE_EQ(std::get<op::Point>(p.command).heading_deg, 123.4);
    EXPECT_TRUE(std::holds_alternative<std::monostate>(p.id));
    EXPECT_TRUE(std::holds_alternative<op::Sweep>(accepted(R"({"cmd":"sweep"})").command));
    EXPECT_TRUE(std::holds_alternative<op::Pause>(accepted(R"({"cmd":"pause"})").command));
    EXPECT_TRUE(std::holds_alternative<op::Capture>(accepted(R"({"cmd":"capture"})").command));
    EXPECT_TRUE(std::holds_alternative<op::Init>(accepted(R"({"cmd":"init"})").command));
}

TEST(CommandMessage, AcceptsIntegerHeadingWhitespaceAndAnyFieldOrder) {
    const auto p = accepted(" {\n\"heading\": 90, \"id\": 7, \"cmd\": \"point\"}\r\n");
    EXPECT_DOUBLE_EQ(std::get<op::Point>(p.command).heading_deg, 90.0);
    EXPECT_EQ(std::get<std::int64_t>(p.id), 7);
}

TEST(CommandMessage, IdIsAStringOrAnInteger) {
    EXPECT_EQ(std::get<std::string>(accepted(R"({"cmd":"sweep","id":"a1"})").id), "a1");
    EXPECT_EQ(std::get<std::int64_t>(accepted(R"({"cmd":"sweep","id":-3})").id), -3);
    EXPECT_TRUE(
        std::holds_alternative<std::monostate>(accepted(R"({"cmd":"sweep","id":null})").id));
    const std::string longest(kMaxCommandIdBytes, 'x');
    EXPECT_EQ(std::get<std::string>(accepted(R"({"cmd":"sweep","id":")" + longest + "\"}").id),
              longest);
}

TEST(CommandMessage, RefusesABadIdWithANullId) {
    for (const char* p : {R"({"cmd":"sweep","id":1.5})", R"({"cmd":"sweep","id":true})",
                          R"({"cmd":"sweep","id":{"a":1}})", R"({"cmd":"sweep","id":""})",
                          R"({"cmd":"sweep","id":18446744073709551615})"}) {
        const auto r = refused(p);
        EXPECT_NE(r.error.find("\"id\" must be a string of 1 to 128 bytes or an integer"),
                  std::string::npos)
            << r.error;
        EXPECT_TRUE(std::holds_alternative<std::monostate>(r.id)) << p;
    }
    expect_refused(R"({"cmd":"sweep","id":")" + std::string(129, 'x') + "\"}",
                   "got a string of 129 bytes");
}

TEST(CommandMessage, RefusalsKeepTheIdOnceItIsValid) {
    const auto r = refused(R"({"cmd":"jump","id":"k9"})");
    EXPECT_EQ(std::get<std::string>(r.id), "k9");
    EXPECT_EQ(
        r.error,
        "Command: unknown cmd \"jump\"; allowed: point, sweep, pause, capture, init, fetch, files");
}

TEST(CommandMessage, RefusesEmptyAndBlank) {
    expect_refused("", "payload is empty; allowed: a JSON object such as");
    expect_refused(" \r\n\t", "payload is empty");
}

TEST(CommandMessage, RefusesOversizedPayloads) {
    std::string big = R"({"cmd":"sweep","id":"a")" + std::string(kMaxCommandPayload, ' ') + "}";
    expect_refused(big, "payload is too long (" + std::to_string(big.size()) +
                            " bytes); allowed: at most 4096 bytes");
    // Exactly at the limit is fine.
    std::string edge = R"({"cmd":"sweep"})";
    edge += std::string(kMaxCommandPayload - edge.size(), ' ');
    EXPECT_TRUE(std::holds_alternative<op::Sweep>(accepted(edge).command));
}

TEST(CommandMessage, RefusesInvalidUtf8AndSaysWhere) {
    expect_refused("{\"cmd\":\"sweep\xff\"}", "not valid UTF-8 (byte 13)");
    expect_refused("{\"cmd\":\"\xC0\xAF\"}", "not valid UTF-8 (byte 8)");  // overlong
    expect_refused("{\"cmd\":\"\xED\xA0\x80\"}", "not valid UTF-8");       // surrogate
    expect_refused("{\"cmd\":\"\xE2\x82\"}", "not valid UTF-8");           // truncated
    expect_refused("{\"cmd\":\"\xF4\x90\x80\x80\"}", "not valid UTF-8");   // > U+10FFFF
    // Well-formed multi-byte text is not an encoding error (just an unknown cmd),
    // repeated escaped like every payload byte outside printable ASCII.
    expect_refused("{\"cmd\":\"caf\xC3\xA9\"}", "unknown cmd \"caf\\xC3\\xA9\"");
}

TEST(CommandMessage, RefusesNaNInfinityAndOtherNonJson) {
    expect_refused(R"({"cmd":"point","heading":NaN})", "payload is not valid JSON (parse error");
    expect_refused(R"({"cmd":"point","heading":NaN})", "NaN and Infinity are not JSON numbers");
    expect_refused(R"({"cmd":"point","heading":Infinity})", "not valid JSON");
    expect_refused(R"({"cmd":"point","heading":1e999})", "not valid JSON (number overflow");
    expect_refused(R"({"cmd":"sweep")", "not valid JSON");
    expect_refused(R"({"cmd":"sweep"} trailing)", "not valid JSON");
    expect_refused("sweep", "not valid JSON");
    expect_refused(std::string("{\"cmd\":\"sweep\"}\0", 16), "contains a NUL byte (byte 15)");
}

TEST(CommandMessage, RefusesNonObjects) {
    expect_refused(R"(["sweep"])", "payload must be a JSON object such as");
    expect_refused(R"("sweep")", "(got string)");
    expect_refused("42", "(got number)");
    expect_refused("null", "(got null)");
}

TEST(CommandMessage, RefusesMissingOrMistypedCmd) {
    expect_refused(R"({"id":"a"})",
                   "missing field \"cmd\"; allowed: point, sweep, pause, capture, init");
    expect_refused(R"({"cmd":1})", "\"cmd\" must be a string, one of point, sweep");
    expect_refused(R"({"cmd":null})", "(got null)");
    expect_refused(R"({"cmd":"SWEEP"})", "unknown cmd \"SWEEP\"");
    expect_refused(R"({"cmd":""})", "unknown cmd \"\"");
}

TEST(CommandMessage, RefusesUnknownAndDuplicateFields) {
    expect_refused(R"({"cmd":"point","heding":12})",
                   "unknown field \"heding\" for cmd \"point\"; allowed fields: cmd, heading, id");
    expect_refused(R"({"cmd":"sweep","heading":12})",
                   "unknown field \"heading\" for cmd \"sweep\"; allowed fields: cmd, id");
    expect_refused(R"({"cmd":"sweep","cmd":"capture"})", "field \"cmd\" appears more than once");
    // Duplicates inside nested values are not top-level fields: refused for their type instead.
    expect_refused(R"({"cmd":"point","heading":{"a":1,"a":2}})", "(got object)");
}

TEST(CommandMessage, PointNeedsANumericHeading) {
    expect_refused(R"({"cmd":"point"})",
                   "point needs \"heading\": a number of degrees in [0, 360), e.g. 123.4");
    expect_refused(R"({"cmd":"point","heading":"123.4"})",
                   "\"heading\" must be a number of degrees in [0, 360), e.g. 123.4 (got string)");
    expect_refused(R"({"cmd":"point","heading":true})", "(got boolean)");
    expect_refused(R"({"cmd":"point","heading":null})", "(got null)");
    // The range is Daemon::execute's check (the same for every command source).
    EXPECT_DOUBLE_EQ(
        std::get<op::Point>(accepted(R"({"cmd":"point","heading":400})").command).heading_deg,
        400.0);
}

TEST(CommandMessage, TsIsOptionalUnixMillisecondsOnEveryCommand) {
    EXPECT_EQ(accepted(R"({"cmd":"sweep"})").ts, std::nullopt);
    EXPECT_EQ(accepted(R"({"cmd":"sweep","ts":null})").ts, std::nullopt);
    EXPECT_EQ(accepted(R"({"cmd":"init","ts":1766000000000})").ts, 1766000000000);
    EXPECT_EQ(accepted(R"({"cmd":"point","heading":1,"ts":0,"id":"a"})").ts, 0);
}

TEST(CommandMessage, RefusesATsThatIsNotANonNegativeIntegerAndKeepsTheId) {
    for (const char* bad :
         {R"({"cmd":"sweep","id":"t","ts":"1766000000000"})",
          R"({"cmd":"sweep","id":"t","ts":1.5})", R"({"cmd":"sweep","id":"t","ts":-1})",
          R"({"cmd":"sweep","id":"t","ts":18446744073709551615})"}) {
        const auto r = refused(bad);
        EXPECT_NE(r.error.find("\"ts\" must be the time the Command was sent, an integer of "
                               "Unix milliseconds"),
                  std::string::npos)
            << r.error;
        EXPECT_EQ(r.id, CommandId{"t"s}) << bad;
    }
}

TEST(CommandMessage, UnknownKeysAndCmdsAreEscapedInTheErrorSoTheyCannotForgeALogLine) {
    const auto key = refused("{\"cmd\":\"sweep\",\"x\\n[warn] forged\\u001b[2J\":1}");
    EXPECT_EQ(key.error.find('\n'), std::string::npos) << key.error;
    EXPECT_EQ(key.error.find('\x1b'), std::string::npos) << key.error;
    EXPECT_NE(key.error.find("unknown field \"x\\x0A[warn] forged\\x1B[2J\""), std::string::npos)
        << key.error;
    const auto cmd = refused("{\"cmd\":\"re\\rboot\\\"\"}");
    EXPECT_NE(cmd.error.find("unknown cmd \"re\\x0Dboot\\\"\""), std::string::npos) << cmd.error;
    const auto dup = refused("{\"a\\n\":1,\"a\\n\":2}");
    EXPECT_NE(dup.error.find("field \"a\\x0A\" appears more than once"), std::string::npos)
        << dup.error;
}

TEST(CommandMessage, QuotesOfThePayloadAreClipped) {
    const std::string key(1000, 'k');
    const auto r = refused(R"({"cmd":"sweep",")" + key + R"(":1})");
    EXPECT_LT(r.error.size(), 400u) << r.error;
    EXPECT_NE(r.error.find("...\" for cmd \"sweep\""), std::string::npos) << r.error;
}

TEST(CommandAck, OkAndErrorShapes) {
    EXPECT_EQ(ack_json(CommandId{"a1"s}, CommandResult::success()), R"({"id":"a1","ok":true})");
    EXPECT_EQ(ack_json(CommandId{std::int64_t{5}}, CommandResult::failure("no \"way\"")),
              R"({"id":5,"ok":false,"error":"no \"way\""})");
    EXPECT_EQ(ack_json(CommandId{}, CommandResult::failure("x")),
              R"({"id":null,"ok":false,"error":"x"})");
}

TEST(CommandAck, RefusalOfABadPayloadIsValidJsonWhateverThePayload) {
    const auto r = refused("{\"cmd\":\"\x01\x02\"}");
    const auto j = nlohmann::json::parse(ack_json(r.id, CommandResult::failure(r.error)));
    EXPECT_EQ(j.at("ok"), false);
    EXPECT_TRUE(j.at("id").is_null());
}

TEST(CommandAck, ParsesWhatAckJsonWrites) {
    auto ok = parse_ack(ack_json(CommandId{"z"s}, CommandResult::success()));
    ASSERT_TRUE(ok);
    EXPECT_TRUE(ok->ok);
    EXPECT_EQ(std::get<std::string>(ok->id), "z");
    auto bad = parse_ack(ack_json(CommandId{}, CommandResult::failure("why")));
    ASSERT_TRUE(bad);
    EXPECT_FALSE(bad->ok);
    EXPECT_EQ(bad->error, "why");
    EXPECT_FALSE(parse_ack("not json"));
    EXPECT_FALSE(parse_ack(R"({"id":"a"})"));
    EXPECT_FALSE(parse_ack(R"({"id":"a","ok":"yes"})"));
}

TEST(CommandJson, RoundTripsThroughTheParser) {
    const CommandId id{"ctl-1"s};
    EXPECT_EQ(command_json(op::Point{12.5}, id), R"({"cmd":"point","heading":12.5,"id":"ctl-1"})");
    EXPECT_EQ(command_json(op::Sweep{}, CommandId{}), R"({"cmd":"sweep"})");
    for (const OperatorCommand& c : {OperatorCommand{op::Point{359.9}},
                                     OperatorCommand{op::Sweep{}}, OperatorCommand{op::Pause{}},
                                     OperatorCommand{op::Capture{}}, OperatorCommand{op::Init{}}}) {
        const auto m = accepted(command_json(c, id));
        EXPECT_EQ(std::string(command_name(m.command)), command_name(c));
        EXPECT_EQ(std::get<std::string>(m.id), "ctl-1");
    }
    EXPECT_THROW(command_json(op::Raw{"p"}, id), std::invalid_argument);
}

TEST(CommandJson, CarriesTsWhenGiven) {
    EXPECT_EQ(command_json(op::Sweep{}, CommandId{"a"s}, 1766000000000),
              R"({"cmd":"sweep","id":"a","ts":1766000000000})");
    EXPECT_EQ(accepted(command_json(op::Init{}, CommandId{}, 42)).ts, 42);
}

TEST(CommandJson, DescribesIds) {
    EXPECT_EQ(describe_id(CommandId{}), "null");
    EXPECT_EQ(describe_id(CommandId{std::int64_t{42}}), "42");
    EXPECT_EQ(describe_id(CommandId{"a\"b"s}), R"("a\"b")");
}

}  // namespace
}  // namespace fg
