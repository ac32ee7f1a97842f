#include <dlfcn.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "skate/plugin/motion_planner.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/plugin/skate_model.h"
#include "skate/plugin/state_estimator.h"
#include "skate/version.h"

namespace skate {
namespace {

using ::testing::HasSubstr;

const std::string kTestDir = SKATE_TEST_PLUGIN_DIR;
const std::string kGood = kTestDir + "/libskate_test_good.so";
const std::string kNoEntry = kTestDir + "/libskate_test_no_entry.so";
const std::string kAbi = kTestDir + "/libskate_test_abi_mismatch.so";
const std::string kAbiPrevious = kTestDir + "/libskate_test_abi_previous.so";

// The error message of `f`, which must throw PluginError.
template <class F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a PluginError";
  return "";
}

int LiveObjects() {
  void* h = dlopen(kGood.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (h == nullptr) return -1;  // not loaded
  const int n = *static_cast<int*>(dlsym(h, "skate_test_live_objects"));
  dlclose(h);
  return n;
}

TEST(PluginLoader, CreatesAGoodPluginAndDestroysItBeforeUnloading) {
  {
    PluginLoader loader({kTestDir});
    auto estimator = loader.Create<StateEstimator>("test::EchoEstimator", "", "", "<estimator>");
    ASSERT_TRUE(estimator);
    EXPECT_EQ(LiveObjects(), 1);
    SensorFrame sensors;
    sensors.step = 17;
    RobotState state;
    EXPECT_TRUE(estimator->Update(sensors, MotionPlan{}, &state).ok());
    EXPECT_EQ(state.step, 17);
    estimator.Reset();
    EXPECT_EQ(LiveObjects(), 0);
  }
  EXPECT_EQ(LiveObjects(), -1) << "library still loaded after loader and objects are gone";
}

TEST(PluginLoader, ObjectOutlivingTheLoaderKeepsItsLibrary) {
  PluginHandle<StateEstimator> estimator;
  {
    PluginLoader loader({kTestDir});
    estimator = loader.Create<StateEstimator>("test::EchoEstimator", "", "", "<estimator>");
  }
  // The loader is gone; the object's code must still be mapped.
  EXPECT_EQ(LiveObjects(), 1);
  RobotState state;
  EXPECT_TRUE(estimator->Update(SensorFrame{}, MotionPlan{}, &state).ok());
  estimator.Reset();
  EXPECT_EQ(LiveObjects(), -1);
}

TEST(PluginLoader, MissingLibraryFileIsNamed) {
  PluginLoader loader({kTestDir});
  const std::string msg = ErrorOf([&] {
    loader.Create<StateEstimator>("test::EchoEstimator", "no/such/libplugin.so", "/base",
                                  "<estimator> at robot.xml:12");
  });
  EXPECT_THAT(msg, HasSubstr("<estimator> at robot.xml:12"));
  EXPECT_THAT(msg, HasSubstr("/base/no/such/libplugin.so"));
  EXPECT_THAT(msg, HasSubstr("does not exist"));
}

TEST(PluginLoader, MissingClassListsSearchPathAndFoundClasses) {
  PluginLoader loader({kTestDir, "/nonexistent/dir"});
  const std::string msg = ErrorOf([&] {
    loader.Create<StateEstimator>("test::NoSuchEstimator", "", "", "<estimator> at a.xml:3");
  });
  EXPECT_THAT(msg, HasSubstr("no plugin class 'test::NoSuchEstimator'"));
  EXPECT_THAT(msg, HasSubstr(kTestDir + "/*.so"));
  EXPECT_THAT(msg, HasSubstr("/nonexistent/dir/*.so"));
  EXPECT_THAT(msg, HasSubstr("test::EchoEstimator (skate::StateEstimator v" +
                             std::to_string(StateEstimator::kInterfaceVersion) + ")"));
  EXPECT_THAT(msg, HasSubstr("test::IdlePlanner (skate::MotionPlanner v2)"));
  // Unusable libraries in the directory are reported, not silently skipped.
  EXPECT_THAT(msg, HasSubstr("skipped:"));
}

TEST(PluginLoader, LibraryWithoutEntryPointIsRefused) {
  PluginLoader loader(std::vector<std::string>{});
  const std::string msg = ErrorOf(
      [&] { loader.Create<StateEstimator>("test::EchoEstimator", kNoEntry, "", "<estimator>"); });
  EXPECT_THAT(msg, HasSubstr("is not a Skate plugin library"));
  EXPECT_THAT(msg, HasSubstr("skate_plugin_manifest"));
}

TEST(PluginLoader, AbiMismatchNamesBothVersions) {
  PluginLoader loader(std::vector<std::string>{});
  const std::string msg = ErrorOf(
      [&] { loader.Create<StateEstimator>("test::EchoEstimator", kAbi, "", "<estimator>"); });
  EXPECT_THAT(msg, HasSubstr("built against Skate SDK ABI version 99"));
  EXPECT_THAT(
      msg, HasSubstr("this program uses SDK ABI version " + std::to_string(SKATE_SDK_ABI_VERSION)));
}

// A plugin built against the previous SDK (the first wave's ABI 1, before ground truth left
// SensorFrame) is refused with both versions named.
TEST(PluginLoader, APluginOfThePreviousAbiIsRefused) {
  static_assert(SKATE_SDK_ABI_VERSION == 2, "update this test's previous ABI with the SDK's");
  PluginLoader loader(std::vector<std::string>{});
  const std::string msg = ErrorOf([&] {
    loader.Create<StateEstimator>("test::EchoEstimator", kAbiPrevious, "", "<estimator>");
  });
  EXPECT_THAT(msg, HasSubstr("built against Skate SDK ABI version 1"));
  EXPECT_THAT(msg, HasSubstr("this program uses SDK ABI version 2"));
}

TEST(PluginLoader, WrongInterfaceIsRefused) {
  PluginLoader loader({kTestDir});
  const std::string msg = ErrorOf([&] {
    loader.Create<StateEstimator>("test::IdlePlanner", "", "", "<estimator> at b.xml:4");
  });
  EXPECT_THAT(msg, HasSubstr("implements skate::MotionPlanner, but skate::StateEstimator"));
  EXPECT_THAT(msg, HasSubstr("<estimator> at b.xml:4"));
}

TEST(PluginLoader, InterfaceVersionMismatchNamesBothVersions) {
  PluginLoader loader({kTestDir});
  const std::string msg = ErrorOf(
      [&] { loader.Create<StateEstimator>("test::FutureEstimator", "", "", "<estimator>"); });
  EXPECT_THAT(msg, HasSubstr("skate::StateEstimator version 7"));
  EXPECT_THAT(msg, HasSubstr("this program uses skate::StateEstimator version " +
                             std::to_string(StateEstimator::kInterfaceVersion)));
}

TEST(PluginLoader, DiscoverReportsUsableAndUnusableLibraries) {
  PluginLoader loader({kTestDir});
  const auto libs = loader.Discover();
  bool good = false, abi = false, no_entry = false;
  for (const auto& lib : libs) {
    if (lib.path == kGood) {
      good = lib.error.empty() && lib.classes.size() == 3 && lib.library_name == "skate_test_good";
    }
    if (lib.path == kAbi) abi = lib.error.find("ABI version 99") != std::string::npos;
    if (lib.path == kNoEntry) no_entry = lib.error.find("entry point") != std::string::npos;
  }
  EXPECT_TRUE(good);
  EXPECT_TRUE(abi);
  EXPECT_TRUE(no_entry);
}

TEST(PluginLoader, SkatePluginPathComesFirstThenTheInstallDirectory) {
  setenv("SKATE_PLUGIN_PATH", "/first:/second", 1);
  const auto dirs = PluginLoader::DefaultSearchDirectories();
  unsetenv("SKATE_PLUGIN_PATH");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], "/first");
  EXPECT_EQ(dirs[1], "/second");
  EXPECT_THAT(dirs[2], HasSubstr("lib/skate/plugins"));
}

TEST(PluginLoader, FindsTheBuiltInSkatesNextToTheBuildTree) {
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  auto wheel = loader.Create<SkateModel>("skate::WheelSkate", "", "", "<skate>");
  EXPECT_TRUE(wheel);
  EXPECT_EQ(wheel.class_name(), "skate::WheelSkate");
}

}  // namespace
}  // namespace skate
