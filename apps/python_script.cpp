#include "apps/python_script.h"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

#include "apps/command.h"
#include "apps/interruption.h"

namespace specula::cli {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool has_matplotlib(const std::string& python) {
  const std::string probe = quoted(python) + " -c 'import matplotlib' >/dev/null 2>&1";
  return std::system(probe.c_str()) == 0;
}

}  // namespace

PythonScript find_python_script(const std::string& name) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path script = exe.parent_path().parent_path() / "share" / "specula" / name;
  if (ec || !std::filesystem::is_regular_file(script))
    throw Failure("chart script '" + script.string() + "' not found (it is installed beside the program)");
  // An interpreter the user names is the only one tried: falling back would hide the mistake.
  if (const char* env = std::getenv("SPECULA_PYTHON")) {
    if (has_matplotlib(env)) return PythonScript{env, script};
    throw Failure(std::string("SPECULA_PYTHON='") + env +
                  "' is not a Python 3 that can import matplotlib (the charts need it)");
  }
  std::vector<std::string> candidates;
  if (::access("/usr/bin/python3", X_OK) == 0) candidates.emplace_back("/usr/bin/python3");
  candidates.emplace_back("python3");
  for (const std::string& python : candidates)
    if (has_matplotlib(python)) return PythonScript{python, script};
  throw Failure("charts need Python 3 with matplotlib (Debian: apt-get install python3-matplotlib; "
                "or set SPECULA_PYTHON)");
}

void PythonScript::run(const std::vector<std::string>& args) const {
  std::string command = quoted(interpreter.string()) + " " + quoted(script.string());
  for (const std::string& a : args) command += " " + quoted(a);
  const int status = std::system(command.c_str());
  // system() ignores SIGINT in this process while the script runs: a Ctrl-C shows only as the
  // script's death by that signal (or as /bin/sh's exit status 128 + signal, when the shell
  // does not exec the script).
  auto is_interrupt = [](int signal) { return signal == SIGINT || signal == SIGTERM; };
  if (status != -1 && ((WIFSIGNALED(status) && is_interrupt(WTERMSIG(status))) ||
                       (WIFEXITED(status) && WEXITSTATUS(status) > 128 &&
                        is_interrupt(WEXITSTATUS(status) - 128))))
    throw Interrupted();
  if (status != 0)
    throw Failure("chart script '" + script.filename().string() + "' failed");
}

}  // namespace specula::cli
