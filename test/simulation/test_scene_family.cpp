#include <gtest/gtest.h>

#include <polarscan/simulation/scene_family.h>

using namespace polarscan::simulation;

TEST(SceneFamily, NamesRoundTrip) {
  const std::vector<std::string> names{"corridor", "office", "hall", "junction", "static"};
  const std::vector<SceneFamily> all = allSceneFamilies();
  ASSERT_EQ(all.size(), names.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(toString(all[i]), names[i]);
    EXPECT_EQ(parseSceneFamily(names[i]), all[i]);
  }
}

TEST(SceneFamily, ListsAndErrors) {
  EXPECT_EQ(parseSceneFamilies("office,static"), (std::vector<SceneFamily>{SceneFamily::kOffice, SceneFamily::kStatic}));
  EXPECT_EQ(parseSceneFamilies("all"), allSceneFamilies());
  EXPECT_THROW(parseSceneFamily("kitchen"), std::invalid_argument);
  EXPECT_THROW(parseSceneFamily("Office"), std::invalid_argument);
  EXPECT_THROW(parseSceneFamilies(""), std::invalid_argument);
  EXPECT_THROW(parseSceneFamilies("office,,hall"), std::invalid_argument);
  try {
    parseSceneFamily("kitchen");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kitchen"), std::string::npos);
  }
}
