// report.html in a real browser: headless Chromium opens the report of the smallest
// `cosn report` run; every image on the page has loaded (naturalWidth > 0), the page raises no
// error and logs nothing to the console, and a screenshot of it (1280 x 2000) is written to
// SPECULA_REPORT_SCREENSHOT for a person to look at. One browser run opens a copy of the page
// with a small test-only script that writes the image check and every error it catches into the
// DOM (at the end of the body, below the screenshot's window), and prints the DOM (--dump-dom)
// and takes the screenshot. Skips, saying so, when chromium is not installed
// ($SPECULA_CHROMIUM names another browser binary).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/png_file.h"
#include "tests/support/cli_fixture.h"

namespace specula::test {
namespace {

namespace fs = std::filesystem;

// The browser: $SPECULA_CHROMIUM when set, else chromium (Debian) or chromium-browser on PATH;
// "" when none is installed.
std::string find_chromium() {
  if (const char* env = std::getenv("SPECULA_CHROMIUM")) return ::access(env, X_OK) == 0 ? env : "";
  const CommandResult r = run_command("command -v chromium || command -v chromium-browser");
  std::string path = r.output.substr(0, r.output.find('\n'));
  return r.exit_code == 0 ? path : "";
}

// Written into the copy of the page before everything else: records errors (script errors,
// resources that fail to load, console.error/warn calls) and, once the page has loaded, writes
// one line per image ("loaded WIDTH SRC" or "broken SRC") and one per error into
// <pre id="specula-check">.
constexpr const char* kCheckScript = R"(<script>
var speculaErrors = [];
window.addEventListener('error', function (e) {
  speculaErrors.push('error ' + (e.message || (e.target && (e.target.src || e.target.href)) || '?'));
}, true);
['error', 'warn'].forEach(function (level) {
  var original = console[level];
  console[level] = function () {
    speculaErrors.push('console.' + level + ' ' + Array.prototype.join.call(arguments, ' '));
    original.apply(console, arguments);
  };
});
window.addEventListener('load', function () {
  var lines = [];
  for (var i = 0; i < document.images.length; ++i) {
    var img = document.images[i];
    var src = img.getAttribute('src');
    lines.push(img.complete && img.naturalWidth > 0 ? 'loaded ' + img.naturalWidth + ' ' + src : 'broken ' + src);
  }
  var pre = document.createElement('pre');
  pre.id = 'specula-check';
  pre.textContent = lines.concat(speculaErrors).join('\n');
  document.body.appendChild(pre);
});
</script>)";

class ReportBrowser : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    if (IsSkipped()) return;
    chromium_ = find_chromium();
    if (chromium_.empty())
      GTEST_SKIP() << "no chromium found (neither $SPECULA_CHROMIUM nor chromium or chromium-browser on "
                      "PATH), so report.html was NOT checked in a browser; install it with "
                      "scripts/install-deps.sh (Debian: apt-get install chromium)";
  }
  // Runs headless chromium with its own profile folder (tests may run side by side) on `page`;
  // `extra` adds flags. stdout into `out`, stderr (the browser's log) into `log`.
  CommandResult browse(const fs::path& page, const std::string& extra, const fs::path& out,
                       const fs::path& log) const {
    return run_command("timeout 120 " + q(chromium_) +
                       " --headless --disable-gpu --no-sandbox --no-first-run --disable-dev-shm-usage"
                       " --user-data-dir=" + q(dir / "chromium-profile") +
                       " --enable-logging=stderr --v=0 " + extra + " " + q("file://" + page.string()) +
                       " >" + q(out) + " 2>" + q(log));
  }
  std::string chromium_;
};

TEST_F(ReportBrowser, EveryImageLoadsWithoutConsoleErrorsAndAScreenshotIsWritten) {
  const fs::path report = dir / "report";
  const CommandResult run =
      specula("cosn report --quiet --methods schlick --n 8 --min-time 0.001 --out " + q(report));
  if (run.exit_code == 2 && run.output.find("matplotlib") != std::string::npos)
    GTEST_SKIP() << "Python 3 with matplotlib is missing: " << run.output;
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string page = read_file(report / "report.html");
  std::vector<std::string> images;
  const std::regex img(R"(<img src="([^"]+)\")");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), img); it != std::sregex_iterator(); ++it)
    images.push_back((*it)[1].str());
  ASSERT_GE(images.size(), 4u) << "a Pareto chart, cost and error against n, a heatmap";

  // The copy with the check script sits beside the page, so that relative image paths resolve.
  const fs::path checked = report / "browser-check.html";
  const size_t head = page.find("<head>");
  ASSERT_NE(head, std::string::npos);
  std::ofstream(checked) << page.substr(0, head + 6) << kCheckScript << page.substr(head + 6);
  const fs::path dom = dir / "dom.html", log = dir / "chromium.log";
  const fs::path shot = SPECULA_REPORT_SCREENSHOT;
  std::error_code ec;
  fs::remove(shot, ec);
  const CommandResult dump = browse(checked,
                                    "--virtual-time-budget=5000 --dump-dom --hide-scrollbars "
                                    "--window-size=1280,2000 --screenshot=" + q(shot),
                                    dom, log);
  ASSERT_EQ(dump.exit_code, 0) << read_file(log);
  const std::string state = read_file(dom);
  const size_t at = state.find("<pre id=\"specula-check\">");
  ASSERT_NE(at, std::string::npos) << "the page's load event did not run\n" << state.substr(0, 2000);
  std::istringstream lines(state.substr(at + 24, state.find("</pre>", at) - at - 24));
  std::vector<std::string> loaded;
  for (std::string line; std::getline(lines, line);) {
    const std::regex ok(R"(loaded ([1-9]\d*) (\S+))");
    std::smatch m;
    if (std::regex_match(line, m, ok))
      loaded.push_back(m[2].str());
    else
      ADD_FAILURE() << "in the browser: " << line;
  }
  EXPECT_EQ(loaded, images);
  // The report itself has no script: any console line in the browser's log is an error.
  std::istringstream browser_log(read_file(log));
  for (std::string line; std::getline(browser_log, line);)
    EXPECT_TRUE(line.find(":CONSOLE") == std::string::npos && line.find("Uncaught") == std::string::npos)
        << line;

  // The screenshot, for a person to look at.
  const auto size = read_png_size(shot);
  ASSERT_TRUE(size) << shot << " is not a complete PNG\n" << read_file(log);
  EXPECT_EQ(size->width, 1280u);
  EXPECT_EQ(size->height, 2000u);
  std::printf("screenshot of report.html: %s\n", shot.c_str());
}

}  // namespace
}  // namespace specula::test
