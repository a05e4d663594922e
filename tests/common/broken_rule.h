#pragma once

// One test per rule of an options struct's IsValid (common/option_rules.h).
// A test file lists the rules of its structs; the test itself (RuleTest) is in
// broken_rule.cc, which its test program compiles:
//
//   INSTANTIATE_TEST_SUITE_P(WorldOptions, RuleTest, testing::Values(
//       Broken<WorldOptions>("TimeStepMustBePositive", [](WorldOptions* o) { o->dt_s = 0.0; },
//                            "dt_s must be positive, got 0")), RuleName);

#include <gtest/gtest.h>

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>

namespace wb {

// One rule: its name, IsValid's message for default options with the rule
// broken ("valid" if they pass), and the message expected.
struct BrokenRule {
  std::string name;
  std::function<std::string()> why_invalid;
  std::string why;
};

template <class Options>
BrokenRule Broken(std::string name, void (*spoil)(Options*), std::string why) {
  return {std::move(name),
          [spoil] {
            Options options;
            spoil(&options);
            std::string message = "valid";
            options.IsValid(&message);
            return message;
          },
          std::move(why)};
}

// Default options with the rule broken give IsValid's message for it.
class RuleTest : public testing::TestWithParam<BrokenRule> {};

inline std::string RuleName(const testing::TestParamInfo<BrokenRule>& info) { return info.param.name; }
inline void PrintTo(const BrokenRule& rule, std::ostream* os) { *os << rule.name; }

// The message `call` throws as std::invalid_argument, or "no throw".
inline std::string InvalidArgumentOf(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no throw";
}

}  // namespace wb
