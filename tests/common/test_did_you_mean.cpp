#include "common/did_you_mean.hpp"

#include <gtest/gtest.h>

TEST(DidYouMean, FindsCloseTyposOnly) {
  std::vector<std::string> keys{"cell.w", "contact.kn", "contact.mu", "wall.mu"};
  EXPECT_EQ(hscell::closest_match("contact.kh", keys), "contact.kn");
  EXPECT_EQ(hscell::closest_match("wall.muu", keys), "wall.mu");
  EXPECT_EQ(hscell::closest_match("completely.different", keys), "");
}
