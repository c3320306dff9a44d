#include "sim/event_log.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "sim/rng.h"

namespace cohabit::sim {
namespace {

TEST(EventLog, QuotesAndEscapesStrings) {
  EXPECT_EQ(json_quote("plain"), "\"plain\"");
  EXPECT_EQ(json_quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_quote("l1\nl2\tx\r\b\f"), "\"l1\\nl2\\tx\\r\\b\\f\"");
  EXPECT_EQ(json_quote(std::string("\x01\x1f\x7f", 3)), "\"\\u0001\\u001f\\u007f\"");
  EXPECT_EQ(json_quote(std::string("nul\0", 4)), "\"nul\\u0000\"");
  EXPECT_EQ(json_quote("k\xc3\xbc" "che"), "\"k\xc3\xbc" "che\"") << "UTF-8 kept";
}

TEST(EventLog, FormatsNumbersDeterministically) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(2.0), "2");
  EXPECT_EQ(format_number(-1.5), "-1.5");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_number(1e-7), "1e-07");
  EXPECT_EQ(format_number(0.1 + 0.2), "0.30000000000000004") << "round-trips exactly";
}

TEST(EventLog, WritesJsonLinesInOrder) {
  EventLog log;
  log.record(1500, "activity-start", "human")
      .with("name", "cook \"pasta\"")
      .with("duration", SimTime{600000})
      .with("observable", true)
      .with("dirt", 0.25)
      .with("count", 3);
  log.record(2000, "contact", "");
  const std::string expected =
      "{\"t\":1500,\"kind\":\"activity-start\",\"who\":\"human\",\"name\":\"cook \\\"pasta\\\"\","
      "\"duration\":\"600000\",\"observable\":\"true\",\"dirt\":\"0.25\",\"count\":\"3\"}\n"
      "{\"t\":2000,\"kind\":\"contact\",\"who\":\"\"}\n";
  EXPECT_EQ(log.to_jsonl(), expected);
  std::ostringstream out;
  log.write_jsonl(out);
  EXPECT_EQ(out.str(), expected);
  EXPECT_EQ(log.size(), 2u);
  EXPECT_EQ(log.of_kind("contact").size(), 1u);
  EXPECT_EQ(log.events()[0].detail("dirt"), "0.25");
  EXPECT_EQ(log.events()[0].detail("missing"), "");
}

TEST(EventLog, HashIsFnv1aOfTheBytes) {
  EventLog a, b;
  EXPECT_EQ(a.hash(), fnv1a64(""));
  a.record(1, "x", "robot").with("k", "v");
  b.record(1, "x", "robot").with("k", "v");
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(a.hash(), fnv1a64(a.to_jsonl()));
  b.record(2, "y", "robot");
  EXPECT_NE(a.hash(), b.hash());
  EventLog c;
  c.record(1, "x", "robot").with("k", "w");
  EXPECT_NE(a.hash(), c.hash()) << "a detail changes the hash";
}

}  // namespace
}  // namespace cohabit::sim
