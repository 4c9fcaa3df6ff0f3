#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "test_support.h"
#include "util/input_error.h"
#include "util/temporary_folder.h"

namespace fleetplay {
namespace {

namespace fs = std::filesystem;

TEST(TemporaryFolder, IsMadeUnderTmpdirAndGoesWithEverythingInIt) {
  const std::string tmp = testing::temp_dir("temporary_folder");
  ASSERT_EQ(setenv("TMPDIR", tmp.c_str(), 1), 0);
  std::string path;
  {
    const TemporaryFolder a("fleetplay-x"), b("fleetplay-x");
    path = a.path();
    EXPECT_NE(a.path(), b.path());
    EXPECT_EQ(fs::path(path).parent_path(), fs::path(tmp));
    EXPECT_EQ(fs::path(path).filename().string().rfind("fleetplay-x-", 0), 0u) << path;
    ASSERT_TRUE(fs::is_directory(path));
    fs::create_directories(path + "/sub/deeper");
    std::ofstream(path + "/sub/deeper/out.xml") << "<x/>";
  }
  unsetenv("TMPDIR");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(tmp));
}

TEST(TemporaryFolder, ATmpdirThatIsNoFolderIsAnInputErrorNamingIt) {
  ASSERT_EQ(setenv("TMPDIR", "/nonexistent/tmp", 1), 0);
  try {
    const TemporaryFolder f("fleetplay-x");
    unsetenv("TMPDIR");
    FAIL() << "made " << f.path();
  } catch (const InputError& e) {
    unsetenv("TMPDIR");
    EXPECT_NE(std::string(e.what()).find("TMPDIR=/nonexistent/tmp is not a folder"), std::string::npos) << e.what();
  }
}

TEST(TemporaryFolder, GoesWhenTheScopeThrows) {
  std::string path;
  try {
    const TemporaryFolder f("fleetplay-throws");
    path = f.path();
    std::ofstream(path + "/partial.xml") << "<x";
    throw std::runtime_error("SUMO died");
  } catch (const std::runtime_error&) {
  }
  ASSERT_FALSE(path.empty());
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace fleetplay
