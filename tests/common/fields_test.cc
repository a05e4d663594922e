#include "common/fields.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace wb {
namespace {

struct PartOptions {
  int count = 3;
  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(count, "how many"));
  }
};

struct ExampleOptions {
  double length_m = 0.25;
  bool enabled = true;
  std::string label = "a";
  PartOptions part;
  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(length_m, "a length"));
    v(WB_FIELD(enabled, "a switch"));
    v(WB_FIELD(label, "a name"));
    v.Nest("part_", part);
  }
};

TEST(Fields, JsonOutNamesEveryFieldOnceWithTheNestedPrefix) {
  const nlohmann::json j = FieldsToJson(ExampleOptions{});
  EXPECT_EQ(j, nlohmann::json::parse(R"({"length_m": 0.25, "enabled": true, "label": "a", "part_count": 3})"));
}

TEST(Fields, JsonInSetsTheNamedFieldsAndLeavesTheOthers) {
  ExampleOptions o;
  ApplyJsonFields(nlohmann::json::parse(R"({"length_m": 1, "part_count": 7})"), "example", &o);
  EXPECT_EQ(o.length_m, 1.0);
  EXPECT_EQ(o.part.count, 7);
  EXPECT_TRUE(o.enabled);
}

TEST(Fields, JsonInRejectsAnUnknownKeyAWrongTypeAndANonObject) {
  ExampleOptions o;
  auto message = [&](const char* text) {
    try {
      ApplyJsonFields(nlohmann::json::parse(text), "estimator 'x'", &o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"count": 1})"), "estimator 'x' has no parameter 'count'");
  EXPECT_EQ(message(R"({"part_count": 1.5})"), "estimator 'x', parameter 'part_count': expected an integer, got 1.5");
  EXPECT_EQ(message(R"({"enabled": 1})"), "estimator 'x', parameter 'enabled': expected true or false, got 1");
  EXPECT_EQ(message(R"({"length_m": "1"})"), "estimator 'x', parameter 'length_m': expected a number, got \"1\"");
  EXPECT_EQ(message(R"({"label": 2})"), "estimator 'x', parameter 'label': expected a string, got 2");
  EXPECT_EQ(message("[]"), "estimator 'x': parameters must be a JSON object");
}

TEST(Fields, ListingGivesTypeValueAndDocOfEachField) {
  const std::vector<FieldDescription> fields = ListFields(ExampleOptions{});
  ASSERT_EQ(fields.size(), 4u);
  EXPECT_EQ(fields[0].name, "length_m");
  EXPECT_EQ(fields[0].type, "number");
  EXPECT_EQ(fields[1].type, "bool");
  EXPECT_EQ(fields[2].type, "string");
  EXPECT_EQ(fields[3].name, "part_count");
  EXPECT_EQ(fields[3].type, "integer");
  EXPECT_EQ(fields[3].value, 3);
  EXPECT_EQ(fields[3].doc, "how many");
}

TEST(Fields, FiniteCheckNamesTheFirstFieldThatIsNot) {
  ExampleOptions o;
  std::string why;
  EXPECT_TRUE(FieldsAreFinite(o, &why));
  o.length_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(FieldsAreFinite(o, &why));
  EXPECT_EQ(why, "length_m must be a finite number");
}

TEST(Fields, RequireWritesTheMessageOnlyWhenTheRuleFails) {
  std::string why = "untouched";
  EXPECT_TRUE(Require(true, "never", &why));
  EXPECT_EQ(why, "untouched");
  EXPECT_FALSE(Require(false, "x must be positive", &why));
  EXPECT_EQ(why, "x must be positive");
  EXPECT_FALSE(Require(false, "null is fine", nullptr));
}

}  // namespace
}  // namespace wb
