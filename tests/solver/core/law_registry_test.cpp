#include "ballast/dem/law_registry.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace ballast::dem {
namespace {

TEST(SolverLawRegistry, FindsHertzMindlinByName) {
  const auto names = registered_laws();
  EXPECT_NE(std::find(names.begin(), names.end(), "hertz_mindlin"), names.end());
  const auto loop = make_force_loop("hertz_mindlin", nlohmann::json::object(), "scenario.law");
  EXPECT_STREQ(loop->law(), "hertz_mindlin");
}

TEST(SolverLawRegistry, UnknownNameListsTheKnownOnes) {
  try {
    make_force_loop("hooke", nlohmann::json::object(), "scenario.json: law");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scenario.json: law"), std::string::npos) << what;
    EXPECT_NE(what.find("'hooke'"), std::string::npos) << what;
    EXPECT_NE(what.find("hertz_mindlin"), std::string::npos) << what;
  }
}

TEST(SolverLawRegistry, RefusesASecondLawOfTheSameName) {
  EXPECT_THROW(register_law("hertz_mindlin", nullptr), std::logic_error);
}

}  // namespace
}  // namespace ballast::dem
