// The policy JSON the planner writes (planner/policy.h, policy_json) against its JSON Schema,
// docs/policy.schema.json (draft 7), with valijson: every policy of the shipped examples and their
// variants conforms (optimal, threshold and budget-stopped searches), and the schema is strict
// enough to reject documents that differ from what policy_json emits.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "planner/explain.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/problems.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using nlohmann::json;

class PolicySchemaTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::ifstream in(std::string(COHABIT_SOURCE_DIR) + "/docs/policy.schema.json");
    ASSERT_TRUE(in) << "cannot read docs/policy.schema.json";
    schema_doc_ = new json(json::parse(in));
    schema_ = new valijson::Schema;
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(*schema_doc_);
    parser.populateSchema(adapter, *schema_);
  }
  static void TearDownTestSuite() {
    delete schema_;
    delete schema_doc_;
  }

  /// The validation errors of `doc`, one per line; empty when it conforms.
  static std::string errors(const json& doc) {
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(doc);
    if (validator.validate(*schema_, target, &results)) return "";
    std::string out;
    valijson::ValidationResults::Error e;
    while (results.popError(e)) {
      std::string where;
      for (const auto& c : e.context) where += c;
      out += where + ": " + e.description + "\n";
    }
    return out.empty() ? "invalid\n" : out;
  }

  static json plan(const Problem& p, SearchOptions o, const Termination& budget = {}) {
    Search s(p, o);
    s.solve(budget);
    return json::parse(policy_json(extract_policy(s), s));
  }

  /// The optimal policy of a shipped problem file (null when it does not load).
  static json plan_shipped(const std::string& path) {
    std::ifstream in(std::string(COHABIT_SOURCE_DIR) + "/" + path);
    std::stringstream text;
    text << in.rdbuf();
    const auto p = testing::problem_from_yaml(text.str());
    EXPECT_TRUE(p) << path;
    return p ? plan(*p, SearchOptions{}) : json();
  }

  static json* schema_doc_;
  static valijson::Schema* schema_;
};

json* PolicySchemaTest::schema_doc_ = nullptr;
valijson::Schema* PolicySchemaTest::schema_ = nullptr;

TEST_F(PolicySchemaTest, EveryPlannedPolicyConforms) {
  int checked = 0;
  for (auto build : {fixtures::vacuum_example, fixtures::vacuum_slippery, fixtures::vacuum_uncertain,
                     fixtures::moving_table_example, fixtures::moving_table_sticky}) {
    const auto p = fixtures::ground_or_throw(build().spec);
    SCOPED_TRACE(p->name);
    for (const bool control : {false, true}) {
      SearchOptions o;
      o.use_control = control;
      const json optimal = plan(*p, o);
      EXPECT_EQ(errors(optimal), "");
      EXPECT_EQ(optimal["status"], "optimal");
      o.success_threshold = 0.5;
      EXPECT_EQ(errors(plan(*p, o)), "");
      o.success_threshold.reset();
      const json stopped = plan(*p, o, Termination::nodes(5));
      EXPECT_EQ(errors(stopped), "");
      EXPECT_EQ(stopped["status"], "budget");
      checked += 3;
    }
  }
  EXPECT_EQ(checked, 30);
}

TEST_F(PolicySchemaTest, PoliciesWithUncertainDurationsConform) {
  json doc = plan_shipped("scenarios/three-rooms/uncertain.yaml");
  ASSERT_FALSE(doc.empty());
  EXPECT_EQ(errors(doc), "");
  ASSERT_TRUE(doc["nodes"][0]["belief"][0].contains("d"));
  doc["nodes"][0]["belief"][0]["d"] = -1;
  EXPECT_NE(errors(doc), "") << "a negative drawn duration is not what the planner writes";
}

TEST_F(PolicySchemaTest, PoliciesWithSeveralHumansConform) {
  json doc = plan_shipped("scenarios/three-rooms/two-residents.yaml");
  ASSERT_FALSE(doc.empty());
  EXPECT_EQ(errors(doc), "");
  json& s = doc["nodes"][0]["belief"][0];
  ASSERT_TRUE(s.contains("humans"));
  json both = doc;
  both["nodes"][0]["belief"][0]["ht"] = 0;
  EXPECT_NE(errors(both), "") << "a situation is in one form or the other, never both";
  json nameless = doc;
  nameless["nodes"][0]["belief"][0]["humans"][0].erase("name");
  EXPECT_NE(errors(nameless), "") << "every human's entry names the human";
}

TEST_F(PolicySchemaTest, PoliciesWithSeveralRobotsConform) {
  // The PEIS-Home example: its vacuum cleans while the table acts, so some robot is busy at a node.
  json doc = plan_shipped("scenarios/peis-home/two-residents-two-robots.yaml");
  ASSERT_FALSE(doc.empty());
  EXPECT_EQ(errors(doc), "");
  ASSERT_TRUE(doc["nodes"][0].contains("choice"));
  ASSERT_TRUE(doc["nodes"][0]["belief"][0].contains("robots"));
  // Find a situation with a busy robot and an edge.
  json busy_doc = doc;
  bool found = false;
  for (json& node : busy_doc["nodes"])
    for (json& s : node["belief"])
      for (json& r : s["robots"])
        if (!found && r["state"] == "busy") {
          r.erase("end");
          found = true;
        }
  ASSERT_TRUE(found);
  EXPECT_NE(errors(busy_doc), "") << "a busy robot's entry gives its action, start and end";
  json idle_with_action = doc;
  idle_with_action["nodes"][0]["belief"][0]["robots"][0]["action"] = "robot-wait(vac)";
  EXPECT_NE(errors(idle_with_action), "") << "an idle robot has no action";
  json bad_state = doc;
  bad_state["nodes"][0]["belief"][0]["robots"][0]["state"] = "asleep";
  EXPECT_NE(errors(bad_state), "");
  json no_ended = doc;
  no_ended["nodes"][0]["edges"][0]["ended"] = json::array();
  EXPECT_NE(errors(no_ended), "") << "some robot's action ended at every edge's target";
}

TEST_F(PolicySchemaTest, NoPolicyConforms) {
  // What extract_policy gives where a robot under way leaves b0 a dead end (D6): no nodes.
  json doc = plan_shipped("scenarios/three-rooms/two-robots.yaml");
  ASSERT_FALSE(doc.empty());
  const auto p = [] {
    std::ifstream in(std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/two-robots.yaml");
    std::stringstream text;
    text << in.rdbuf();
    return testing::problem_from_yaml(text.str());
  }();
  ASSERT_TRUE(p);
  Search s(*p, {});
  s.solve();
  const json none = json::parse(policy_json(Policy{}, s));
  EXPECT_EQ(none["root"], -1);
  EXPECT_EQ(errors(none), "");
  json half = none;
  half["value"] = 0;
  EXPECT_NE(errors(half), "") << "no policy has no value";
  json nodes = none;
  nodes["nodes"] = doc["nodes"];
  EXPECT_NE(errors(nodes), "") << "no policy has no nodes";
  json null_value = doc;
  null_value["value"] = nullptr;
  EXPECT_NE(errors(null_value), "") << "a policy has a value";
}

TEST_F(PolicySchemaTest, RejectsWhatThePlannerNeverWrites) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  const json good = plan(*p, SearchOptions{});
  ASSERT_EQ(errors(good), "");
  auto broken = [&](auto&& change) {
    json doc = good;
    change(doc);
    return !errors(doc).empty();
  };
  EXPECT_TRUE(broken([](json& d) { d.erase("expanded"); }));
  EXPECT_TRUE(broken([](json& d) { d["extra"] = 1; }));
  EXPECT_TRUE(broken([](json& d) { d["status"] = "solved"; }));
  EXPECT_TRUE(broken([](json& d) { d["root"] = 3; }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"] = json::array(); }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["time"] = 1.5; }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["belief"] = json::array(); }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["belief"][0]["state"]["dirt(kitchen)"] = 0.5; }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["belief"][0]["agenda"].push_back(1); }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["belief"][0]["probability"] = 0; }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["edges"][0]["observations"] = json::array(); }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["edges"][0]["observations"][0].push_back({{"variable", "x"}}); }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["edges"][0]["observations"][0].push_back({{"variable", "x"}, {"value", 1}}); }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["edges"][0]["target"] = -1; }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["edges"][0].erase("observed"); }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["edges"][0]["observed"].push_back(""); }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0]["value"] = -0.5; }));
  EXPECT_TRUE(broken([](json& d) { d["nodes"][0].erase("cost"); }));
}

TEST_F(PolicySchemaTest, ExplanationsConform) {
  // Each kind of cause (planner/explain.h): the initial situation, a dead end, and none at the best value.
  for (const char* file : {"tests/data/explain/initial-violation.yaml", "tests/data/explain/dead-end.yaml"}) {
    SCOPED_TRACE(file);
    std::ifstream in(std::string(COHABIT_SOURCE_DIR) + "/" + file);
    std::stringstream text;
    text << in.rdbuf();
    const auto p = testing::problem_from_yaml(text.str());
    ASSERT_TRUE(p);
    Search s(*p, {});
    s.solve();
    const Explanation why = explain(s);
    const json doc = json::parse(policy_json(extract_policy(s), s, &why));
    EXPECT_EQ(errors(doc), "");
    ASSERT_TRUE(doc.contains("explanation"));
    EXPECT_FALSE(doc["explanation"]["summary"].empty());
    json broken = doc;
    broken["explanation"]["summary"] = json::array();
    EXPECT_NE(errors(broken), "");
  }
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  Search s(*p, {});
  s.solve();
  const Explanation why = explain(s);
  EXPECT_FALSE(json::parse(policy_json(extract_policy(s), s, &why)).contains("explanation"));
}

}  // namespace
}  // namespace cohabit::planner
