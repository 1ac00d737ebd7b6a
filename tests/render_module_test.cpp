// The render module as the binary opens it: found from the binary's folder, opened once, of this build, and its
// errors reaching the caller with their types (InputError: exit 2, EnvironmentError: exit 74).

#include "render/render_module.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "config/input_error.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

TEST(RenderModule, IsLookedForInTheBuildThenTheInstalledLayout) {
  const std::vector<std::string> c = RenderModuleCandidates();
  ASSERT_EQ(c.size(), 2u);
  const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path();
  EXPECT_EQ(fs::path(c[0]).parent_path().parent_path().parent_path(), bin);
  EXPECT_EQ(fs::path(c[1]).parent_path().parent_path().parent_path(), bin.parent_path());
  for (const std::string& path : c) EXPECT_EQ(fs::path(path).filename(), "xquad_render.so");
}

TEST(RenderModule, OpensOnceAndIsOfThisBuild) {
  const RenderModule& m = LoadRenderModule();
  EXPECT_EQ(&m, &LoadRenderModule());
  EXPECT_EQ(m.abi_version, kRenderModuleAbiVersion);
  EXPECT_EQ(m.layout, kRenderModuleLayout);
}

TEST(RenderModule, AnInputErrorCrossesItAsInputError) {
  RenderOptions o;
  o.width = 63;
  try {
    LoadRenderModule().check_render_setup(o);
    FAIL() << "an odd width was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: --width: 63: must be even and in 16..8192 (H.264 yuv420p)");
  }
}

TEST(RenderModule, AnEnvironmentErrorCrossesItAsEnvironmentError) {
  RenderOptions o;
  o.hud = false;  // no font needed: ffmpeg is what is missing
  const std::string path = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1);
  EXPECT_THROW(LoadRenderModule().check_render_setup(o), EnvironmentError);
  ::setenv("PATH", path.c_str(), 1);
}

}  // namespace
}  // namespace xquad
