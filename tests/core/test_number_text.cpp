// finiteNumber (stride/core/number_text.hpp): the whole text is the number, or there is none.
#include <stride/core/number_text.hpp>

#include <gtest/gtest.h>

namespace {

using stride::core::finiteNumber;

TEST(NumberText, AcceptsTheWholeTextAsAFiniteNumber) {
  EXPECT_EQ(finiteNumber("2.5"), 2.5);
  EXPECT_EQ(finiteNumber("-1e-3"), -1e-3);
  EXPECT_EQ(finiteNumber("0"), 0.0);
}

TEST(NumberText, RefusesPartsOfNumbersAndNonFiniteValues) {
  for (const char* bad : {"", " ", "1x", "2 ", "x2", "inf", "-inf", "nan", "1e999", "--1"})
    EXPECT_FALSE(finiteNumber(bad).has_value()) << "'" << bad << "'";
}

}  // namespace
