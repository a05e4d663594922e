#include "tests/common/broken_rule.h"

namespace wb {

TEST_P(RuleTest, BrokenItNamesTheFieldAndWhatIsExpected) { EXPECT_EQ(GetParam().why_invalid(), GetParam().why); }

}  // namespace wb
