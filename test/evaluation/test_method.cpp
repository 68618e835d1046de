#include <gtest/gtest.h>

#include <polarscan/evaluation/method.h>

namespace polarscan {
namespace evaluation {
namespace {

TEST(ParseMethod, MatcherAlone) {
  const Method m = parseMethod("icp2d");
  EXPECT_EQ(m.matcher, MatcherKind::kIcp2d);
  EXPECT_FALSE(m.restore.has_value());
}

TEST(ParseMethod, MatcherWithInterpolation) {
  const Method m = parseMethod("psm+polynomial");
  EXPECT_EQ(m.matcher, MatcherKind::kPsm);
  ASSERT_TRUE(m.restore.has_value());
  EXPECT_EQ(*m.restore, Interpolation::kPolynomial);
}

TEST(ParseMethod, RoundTripsEveryCombination) {
  for (const char* matcher : {"psm", "icp", "icp2d", "ndt2d"}) {
    for (const char* suffix : {"", "+linear", "+nearest", "+polynomial", "+cartesian"}) {
      const std::string text = std::string(matcher) + suffix;
      EXPECT_EQ(toString(parseMethod(text)), text);
    }
  }
}

TEST(ParseMethod, ErrorsNameTheBadPart) {
  try {
    parseMethod("sicp+linear");
    FAIL() << "expected MethodError";
  } catch (const MethodError& e) {
    EXPECT_NE(std::string(e.what()).find("sicp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("psm"), std::string::npos) << "should list valid matchers: " << e.what();
  }
  try {
    parseMethod("psm+cubic");
    FAIL() << "expected MethodError";
  } catch (const MethodError& e) {
    EXPECT_NE(std::string(e.what()).find("cubic"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseMethod(""), MethodError);
  EXPECT_THROW(parseMethod("+linear"), MethodError);
  EXPECT_THROW(parseMethod("psm+"), MethodError);
  EXPECT_THROW(parseMethod("psm+linear+linear"), MethodError);
  EXPECT_THROW(parseMethod("PSM"), MethodError);
  EXPECT_THROW(parseMethod("psm+wide+"), MethodError);
  EXPECT_THROW(parseMethod("psm+wide+wide"), MethodError);
  EXPECT_THROW(parseMethod("psm+refine+"), MethodError);
  EXPECT_THROW(parseMethod("psm+refine+wide"), MethodError);
}

TEST(ParseMethod, RefinementFollowsTheWideBasinAndPrecedesTheRestoration) {
  for (const char* text : {"psm+refine", "icp+refine", "psm+wide+refine", "psm+wide+refine+moved", "psm+refine+linear+moved"}) {
    const Method m = parseMethod(text);
    EXPECT_TRUE(m.refine) << text;
    EXPECT_EQ(toString(m), text);
  }
  EXPECT_FALSE(parseMethod("psm+wide").refine);
  EXPECT_NE(parseMethod("psm+wide"), parseMethod("psm+wide+refine"));
}

TEST(ParseMethod, WideBasinComposesWithEveryMatcherAndTheRestoration) {
  for (const char* text : {"psm+wide", "icp+wide", "psm+wide+moved", "psm+wide+linear", "psm+wide+linear+moved"}) {
    const Method m = parseMethod(text);
    EXPECT_TRUE(m.wide) << text;
    EXPECT_EQ(toString(m), text);
  }
  EXPECT_FALSE(parseMethod("psm+linear").wide);
  EXPECT_NE(parseMethod("psm"), parseMethod("psm+wide"));
}

TEST(ParseMethodList, KeepsOrderAndRejectsEmptyOrDuplicateItems) {
  const auto methods = parseMethodList("icp,psm+linear,ndt2d");
  ASSERT_EQ(methods.size(), 3u);
  EXPECT_EQ(toString(methods[0]), "icp");
  EXPECT_EQ(toString(methods[1]), "psm+linear");
  EXPECT_EQ(toString(methods[2]), "ndt2d");
  EXPECT_THROW(parseMethodList("icp,,psm"), MethodError);
  EXPECT_THROW(parseMethodList("icp,"), MethodError);
  EXPECT_THROW(parseMethodList("psm,icp,psm"), MethodError);
}

TEST(Method, MovedTargetsParseAndPrintBack) {
  const Method moved = parseMethod("psm+moved");
  EXPECT_EQ(moved.matcher, MatcherKind::kPsm);
  EXPECT_FALSE(moved.restore.has_value());
  EXPECT_EQ(moved.targets, TargetSource::kMoved);
  const Method restored = parseMethod("icp+cartesian+moved");
  EXPECT_EQ(restored.matcher, MatcherKind::kIcp);
  ASSERT_TRUE(restored.restore.has_value());
  EXPECT_EQ(*restored.restore, Interpolation::kCartesian);
  EXPECT_EQ(restored.targets, TargetSource::kMoved);
  for (const char* text : {"psm+moved", "psm+linear+moved", "icp2d+polynomial+moved", "ndt2d+moved"})
    EXPECT_EQ(toString(parseMethod(text)), text);
  EXPECT_NE(parseMethod("psm+linear"), parseMethod("psm+linear+moved"));
  for (const char* bad : {"psm+moved+moved", "psm+moved+linear", "+moved", "moved"}) {
    try {
      parseMethod(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const MethodError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(DefaultMethods, MovedTargetsThenThePapersPsmVariantsThenIcp) {
  std::vector<std::string> names;
  for (const auto& m : defaultMethods()) names.push_back(toString(m));
  const std::vector<std::string> expected{"psm", "psm+moved", "psm+linear+moved", "psm+linear", "psm+nearest",
                                          "psm+polynomial", "psm+cartesian", "icp", "icp+moved", "icp+linear"};
  EXPECT_EQ(names, expected);
}

}  // namespace
}  // namespace evaluation
}  // namespace polarscan
