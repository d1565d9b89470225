// `specula render` from the outside: bad input exits 2 with a message naming the problem and
// leaves no output file (and an existing file untouched); a good command writes the file. Also
// the library's promise that the bytes do not depend on the thread count.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "raster/pipeline.h"
#include "scene/builtin_scenes.h"
#include "tests/support/paths.h"
#include "tests/support/run_command.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (test::cli_path().empty()) GTEST_SKIP() << "the specula CLI is not built";
    dir_ = fs::temp_directory_path() /
           ("specula-render-cli-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  test::CommandResult render(const std::string& args) {
    return test::run_command(test::shell_quote(test::cli_path()) + " render " + args);
  }
  std::string out(const std::string& name) const { return test::shell_quote((dir_ / name).string()); }
  fs::path dir_;
};

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST_F(RenderCli, SmallRenderWritesThePngAndReportsTheTimeSplit) {
  const auto r = render("sphere:1000:2 --width 64 --height 36 -o " + out("a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "a.png"));
  EXPECT_NE(r.output.find("wrote"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("shading"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("raster"), std::string::npos) << r.output;
  // PNG signature.
  EXPECT_EQ(read_file(dir_ / "a.png").substr(1, 3), "PNG");
}

TEST_F(RenderCli, BadSizesExitTwoAndWriteNothing) {
  for (const std::string size : {"--width 0", "--width -5", "--height 16385", "--width 16385",
                                 "--height 0", "--width abc", "--ssaa 3", "--threads 0",
                                 "--ssaa 4 --width 8192"}) {
    const auto r = render("default " + size + " -o " + out("b.png"));
    EXPECT_EQ(r.exit_code, 2) << size << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "b.png")) << size;
    EXPECT_NE(r.output.find("specula"), std::string::npos) << size << ": " << r.output;
  }
}

TEST_F(RenderCli, UnknownOptionsAndValuesExitTwo) {
  for (const std::string args :
       {"--no-such-option", "--model lambert", "--cosn no-such-method", "--shininess -1",
        "--shininess 20000", "--camera 3", "--tolerance 0", "--exposure -1", "sphere:0",
        "sphere:100:9", "no-such-scene.gltf", "--scene 1"}) {
    const auto r = render(args + " --width 32 --height 18 -o " + out("c.png"));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "c.png")) << args;
  }
}

TEST_F(RenderCli, UnwritableOutputExitsTwoNamingTheFile) {
  for (const std::string& target : {(dir_ / "missing-folder" / "x.png").string(), dir_.string(),
                                   (dir_ / "x.jpg").string()}) {
    const auto r = render("--width 32 --height 18 -o " + test::shell_quote(target));
    EXPECT_EQ(r.exit_code, 2) << target << ": " << r.output;
    EXPECT_NE(r.output.find(target), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.jpg"));
  EXPECT_FALSE(fs::exists(dir_ / "missing-folder"));
}

TEST_F(RenderCli, ExistingFileIsUntouchedOnError) {
  const fs::path existing = dir_ / "keep.png";
  { std::ofstream(existing) << "precious"; }
  const auto r = render("--width 0 -o " + out("keep.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_file(existing), "precious");
  const auto r2 = render("sphere:0 -o " + out("keep.png"));
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_EQ(read_file(existing), "precious");
  // No temporary files left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(RenderThreads, BytesDoNotDependOnTheThreadCount) {
  const Scene scene = builtin_scene("default");
  RenderOptions o;
  o.width = 320;
  o.height = 180;
  o.ssaa = 2;
  const Rgba8Image one = render_rgba8(scene, o);
  for (int threads : {2, 3}) {
    o.threads = threads;
    const Rgba8Image many = render_rgba8(scene, o);
    EXPECT_TRUE(one.pixels == many.pixels) << threads << " threads";
    EXPECT_EQ(one.result.stats.samples_shaded, many.result.stats.samples_shaded);
  }
}

}  // namespace
}  // namespace specula
