// `specula render` from the outside: bad input exits 2 with a message naming the problem and
// leaves no output file (and an existing file untouched); a good command writes the file. Also
// the library's promise that the bytes do not depend on the thread count.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "renderer/rgba8_image.h"
#include "scene/builtin_scenes.h"
#include "tests/support/cli_fixture.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

class RenderCli : public test::CliTest {
 protected:
  test::CommandResult render(const std::string& args) const { return specula("render " + args); }
};

TEST_F(RenderCli, SmallRenderWritesThePngAndReportsTheTimeSplit) {
  const auto r = render("sphere:1000:2 --width 64 --height 36 -o " + out("a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "a.png"));
  EXPECT_NE(r.output.find("wrote"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("shading"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("raster"), std::string::npos) << r.output;
  // PNG signature.
  EXPECT_EQ(test::read_file(dir / "a.png").substr(1, 3), "PNG");
}

TEST_F(RenderCli, BadSizesExitTwoAndWriteNothing) {
  // {arguments, a word the message must contain}
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--width 0", "width 0"},        {"--width -5", "width -5"},
      {"--height 16385", "height 16385"}, {"--width abc", "abc"},
      {"--ssaa 3", "ssaa 3"},          {"--threads 0", "threads 0"},
      {"--ssaa 4 --width 8192", "ssaa 4"}};
  for (const auto& [args, word] : cases) {
    const auto r = render("sphere:100 " + args + " -o " + out("b.png"));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "b.png")) << args;
    EXPECT_NE(r.output.find(word), std::string::npos) << args << ": " << r.output;
  }
}

TEST_F(RenderCli, UnknownOptionsAndValuesExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"sphere:100 --no-such-option", "no-such-option"},
      {"sphere:100 --model lambert", "lambert"},
      {"sphere:100 --cosn no-such-method", "no-such-method"},
      {"sphere:100 --shininess -1", "shininess"},
      {"sphere:100 --shininess 20000", "shininess"},
      {"sphere:100 --camera 3", "camera 3"},
      {"sphere:100 --tolerance 0", "tolerance"},
      {"sphere:100 --exposure -1", "exposure"},
      {"sphere:0", "sphere:0"},
      {"sphere:100:9", "light count"},
      {"no-such-scene.gltf", "no-such-scene.gltf"},
      {"sphere:100 --scene 1", "--scene"}};
  for (const auto& [args, word] : cases) {
    const auto r = render(args + " --width 32 --height 18 -o " + out("c.png"));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "c.png")) << args;
    EXPECT_NE(r.output.find(word), std::string::npos) << args << ": " << r.output;
  }
}

TEST_F(RenderCli, UnwritableOutputExitsTwoNamingTheFile) {
  for (const std::string& target : {(dir / "missing-folder" / "x.png").string(), dir.path.string(),
                                   (dir / "x.jpg").string()}) {
    const auto r = render("sphere:100 --width 32 --height 18 -o " + test::shell_quote(target));
    EXPECT_EQ(r.exit_code, 2) << target << ": " << r.output;
    EXPECT_NE(r.output.find(target), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "x.jpg"));
  EXPECT_FALSE(fs::exists(dir / "missing-folder"));
}

TEST_F(RenderCli, ExistingFileIsUntouchedOnError) {
  const fs::path existing = dir / "keep.png";
  { std::ofstream(existing) << "precious"; }
  const auto r = render("sphere:100 --width 0 -o " + out("keep.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::read_file(existing), "precious");
  const auto r2 = render("sphere:0 -o " + out("keep.png"));
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_EQ(test::read_file(existing), "precious");
  // No temporary files left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(RenderThreads, BytesDoNotDependOnTheThreadCount) {
  const Scene scene = make_builtin_scene("default");
  FrameOptions o;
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
