#include "scenario/list_value.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace rg {
namespace {

using Names = std::vector<std::string>;

std::string error_of(const std::string& text, const Names& allowed = {}) {
  try {
    parse_list(text, allowed);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ListValue, TrimsSpacesAroundEntries) {
  EXPECT_EQ(parse_list("baseline, partial ,full"), (Names{"baseline", "partial", "full"}));
  EXPECT_EQ(parse_list(" bowl "), Names{"bowl"});
}

TEST(ListValue, NothingIsTheEmptyList) {
  EXPECT_TRUE(parse_list("").empty());
  EXPECT_TRUE(parse_list("  ").empty());
}

TEST(ListValue, EmptyEntriesAreErrors) {
  EXPECT_EQ(error_of("a,,b"), "entry 2 is empty; fix: remove the extra comma (e.g. a,b)");
  EXPECT_NE(error_of("a,"), "");
  EXPECT_NE(error_of(", a"), "");
  EXPECT_NE(error_of("a, ,b"), "");
}

TEST(ListValue, EntriesOutsideTheAllowedOnesAreErrors) {
  EXPECT_EQ(error_of("bowl,plate", {"cup", "bowl"}), "unknown entry 'plate' (expected cup|bowl)");
  EXPECT_EQ(parse_list("bowl", {"cup", "bowl"}), Names{"bowl"});
  EXPECT_EQ(parse_list("plate"), Names{"plate"});  // no allowed values: any name
}

TEST(ListValue, RepeatedEntriesAreErrors) {
  EXPECT_EQ(error_of("cup, cup"), "entry 'cup' is listed twice; fix: list it once");
}

TEST(ListValue, JoinIsTheInverseOfParse) {
  const Names names = {"apple", "coffee", "cup"};
  EXPECT_EQ(join_list(names), "apple,coffee,cup");
  EXPECT_EQ(parse_list(join_list(names)), names);
  EXPECT_EQ(join_list({}), "");
}

}  // namespace
}  // namespace rg
