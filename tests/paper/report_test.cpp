#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "ballast/paper/markdown.h"
#include "ballast/paper/report.h"

namespace fs = std::filesystem;

namespace {

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("report-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "tables");
    fs::create_directories(dir_ / "figures");
    std::ofstream(dir_ / "tables/table2.md") << "### Table 2\n\n| model | B |\n|---|---:|\n| Calcite | 350 |\n";
    for (const char* fig : {"fig10", "fig4"}) {
      std::ofstream(dir_ / "figures" / (std::string(fig) + ".png")) << "not really a png";
      std::ofstream(dir_ / "figures" / (std::string(fig) + ".json"))
          << nlohmann::json{{"title", std::string("Figure ") + fig}, {"surrogate", std::string(fig) == "fig4"}}.dump();
    }
    in_.tables = dir_ / "tables";
    in_.figures = dir_ / "figures";
    in_.out = dir_;
    in_.configuration = {{"repeats", 3}};
    in_.profile = "quick";
    in_.code_version = "v-test";
  }
  fs::path dir_;
  ballast::paper::ReportInputs in_;
};

TEST_F(ReportTest, BannerFiguresInOrderAndOnlyExistingFiles) {
  ballast::paper::write_report(in_);
  std::ifstream f(dir_ / "report.md");
  const std::string md((std::istreambuf_iterator<char>(f)), {});
  EXPECT_NE(md.find("SURROGATE RECORDINGS"), std::string::npos);
  EXPECT_NE(md.find("`v-test`"), std::string::npos);
  EXPECT_LT(md.find("Figure fig4"), md.find("Figure fig10"));  // numeric, not lexical, order
  // Every referenced image exists relative to the report.
  std::regex img(R"(!\[[^\]]*\]\(([^)]+)\))");
  int images = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), img); it != std::sregex_iterator(); ++it, ++images)
    EXPECT_TRUE(fs::exists(dir_ / (*it)[1].str())) << (*it)[1].str();
  EXPECT_EQ(images, 2);
  std::ifstream h(dir_ / "index.html");
  const std::string html((std::istreambuf_iterator<char>(h)), {});
  EXPECT_NE(html.find("<td>Calcite</td><td>350</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("class=\"banner\""), std::string::npos);
}

TEST_F(ReportTest, MissingFigureImageIsAnError) {
  fs::remove(dir_ / "figures/fig10.png");
  EXPECT_THROW(ballast::paper::build_report_markdown(in_), std::runtime_error);
}

TEST(StageTimes, SummedPerRuleInFirstSeenOrder) {
  const auto s = ballast::paper::stage_times({{{"rule", "simulate"}, {"wall_s", 10.0}},
                                              {{"rule", "specimen"}, {"wall_s", 3.0}},
                                              {{"rule", "simulate"}, {"wall_s", 2.5}}});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].rule, "simulate");
  EXPECT_EQ(s[0].jobs, 2);
  EXPECT_DOUBLE_EQ(s[0].wall_seconds, 12.5);
}

TEST(Markdown, EscapesHtmlAndRendersInline) {
  const std::string h = ballast::paper::markdown_to_html("a <b> & **bold** `x`\n", "t");
  EXPECT_NE(h.find("<p>a &lt;b&gt; &amp; <strong>bold</strong> <code>x</code></p>"), std::string::npos) << h;
}

}  // namespace
