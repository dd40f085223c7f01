// editDistance, closestName and didYouMean (stride/core/suggest.hpp): the hints of unknown-name errors.
#include <stride/core/suggest.hpp>

#include <gtest/gtest.h>

namespace {

using stride::core::closestName;
using stride::core::didYouMean;
using stride::core::editDistance;

TEST(Suggest, EditDistanceCountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("kp", "kp"), 0u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  EXPECT_EQ(editDistance("kpp", "kp"), 1u);       // insertion
  EXPECT_EQ(editDistance("k", "kp"), 1u);         // deletion
  EXPECT_EQ(editDistance("r_hond", "r_hand"), 1u);  // substitution
  EXPECT_EQ(editDistance("r_hnad", "r_hand"), 1u);  // adjacent swap
  EXPECT_EQ(editDistance("tagret", "target"), 1u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("sitting", "kitten"), 3u);  // symmetric
}

TEST(Suggest, ClosestNameIsTheNearestCloseEnoughCandidate) {
  const std::vector<std::string> params{"frame", "target", "kp", "kd"};
  EXPECT_EQ(closestName("kpp", params), "kp");
  EXPECT_EQ(closestName("tagret", params), "target");
  EXPECT_EQ(closestName("Frame", params), "frame");   // letter case only
  EXPECT_EQ(closestName("weight", params), "");        // nothing close
  EXPECT_EQ(closestName("x", params), "");             // one letter that matches no name
  EXPECT_EQ(closestName("kp", {"kp"}), "");            // the word itself is not a suggestion
  EXPECT_EQ(closestName("kq", params), "kp");          // equally close to kp and kd: the first wins
  EXPECT_EQ(closestName("anything", {}), "");
}

TEST(Suggest, LongerWordsAllowMoreEdits) {
  const std::vector<std::string> levels{"whole_body", "objectives"};
  EXPECT_EQ(closestName("objectvies", levels), "objectives");  // 1 swap
  EXPECT_EQ(closestName("wholebdy", levels), "whole_body");    // 2 deletions, 8 letters
  EXPECT_EQ(closestName("wbody", levels), "");                // 5 deletions is another name
}

TEST(Suggest, DidYouMeanIsASuffixOrNothing) {
  EXPECT_EQ(didYouMean("kpp", {"kp", "kd"}), "; did you mean 'kp'?");
  EXPECT_EQ(didYouMean("zzz", {"kp", "kd"}), "");
}

}  // namespace
