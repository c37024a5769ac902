// Wildcard patterns: matching (greedy .+, constraints, repeated names), formatting and errors.
// Expected values follow Snakemake's documented wildcard semantics (docs/snakefiles/rules.rst).
#include <gtest/gtest.h>

#include "flow/pattern.h"

namespace flow {
namespace {

const Location here{"test", 1, 1};

TEST(FlowPattern, MatchesNamedWildcards) {
  Pattern p = Pattern::parse("results/{ballast}/rep{rep}.h5", here);
  Wildcards wc;
  ASSERT_TRUE(p.match("results/Kieselkalk/rep2.h5", wc));
  ASSERT_EQ(wc.size(), 2u);
  EXPECT_EQ(*find_wildcard(wc, "ballast"), "Kieselkalk");
  EXPECT_EQ(*find_wildcard(wc, "rep"), "2");
  EXPECT_FALSE(p.match("results/Kieselkalk/rep2.csv", wc));
  EXPECT_FALSE(p.match("results//rep2.h5", wc)) << "a wildcard never matches the empty string";
}

TEST(FlowPattern, GreedyLikeSnakemake) {
  // Snakemake's default wildcard regex is ".+" (greedy), so the first wildcard takes the longest value.
  Pattern p = Pattern::parse("{a}_{b}.txt", here);
  Wildcards wc;
  ASSERT_TRUE(p.match("x_y_z.txt", wc));
  EXPECT_EQ(*find_wildcard(wc, "a"), "x_y");
  EXPECT_EQ(*find_wildcard(wc, "b"), "z");
}

TEST(FlowPattern, InlineAndExternalConstraints) {
  Pattern p = Pattern::parse("rep{rep,[0-9]+}/{name}.txt", here);
  Wildcards wc;
  EXPECT_TRUE(p.match("rep12/a.txt", wc));
  EXPECT_FALSE(p.match("repX/a.txt", wc));
  Pattern q = Pattern::parse("{name}.txt", here);
  q.constrain({{"name", "[a-z]+"}}, here);
  EXPECT_TRUE(q.match("abc.txt", wc));
  EXPECT_FALSE(q.match("dir/abc.txt", wc)) << "constraint excludes '/'";
}

TEST(FlowPattern, RepeatedWildcardMustAgree) {
  Pattern p = Pattern::parse("{s}/{s}.txt", here);
  Wildcards wc;
  EXPECT_TRUE(p.match("a/a.txt", wc));
  EXPECT_FALSE(p.match("a/b.txt", wc));
}

TEST(FlowPattern, FormatAndLiteralBraces) {
  Pattern p = Pattern::parse("out/{x}{{lit}}.txt", here);
  EXPECT_EQ(p.format({{"x", "7"}}, "output"), "out/7{lit}.txt");
  EXPECT_EQ(p.wildcard_names(), std::vector<std::string>{"x"});
  EXPECT_THROW(p.format({}, "output"), Error);
  // Partial formatting keeps unknown wildcards and turns {{ into {, as expand() does.
  Pattern q = Pattern::parse("r/{{ballast}}/rep{rep}.h5", here);
  EXPECT_EQ(q.format_partial({{"rep", "0"}}), "r/{ballast}/rep0.h5");
}

TEST(FlowPattern, ConstraintWithQuantifierBraces) {
  Pattern p = Pattern::parse("y{year,[0-9]{4}}.txt", here);
  Wildcards wc;
  EXPECT_TRUE(p.match("y2018.txt", wc));
  EXPECT_FALSE(p.match("y18.txt", wc));
}

TEST(FlowPattern, ErrorsNameThePattern) {
  try {
    Pattern::parse("a/{b", Location{"wf", 3, 9});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wf:3:9: unclosed '{'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Pattern::parse("a}", here), Error);
  EXPECT_THROW(Pattern::parse("{1x}", here), Error);
  EXPECT_THROW(Pattern::parse("{x,[}", here), Error);
}

}  // namespace
}  // namespace flow
