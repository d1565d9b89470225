// Runs the chart scripts (matplotlib) that ship beside the `specula` program: they live in the
// source tree under bench/ and are copied to <bin>/../share/specula/ at build and install time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace specula::cli {

class PythonScript {
 public:
  // Runs the script with `args`; throws Failure naming the script when it fails, Interrupted
  // when Ctrl-C (SIGINT) or SIGTERM ended it.
  void run(const std::vector<std::string>& args) const;
  std::filesystem::path interpreter, script;
};

// Finds `name` (e.g. "plot_profile.py") beside the program and a Python 3 that has matplotlib:
// $SPECULA_PYTHON when set (and then only it), else /usr/bin/python3 (Debian's, where
// python3-matplotlib installs), else python3 on PATH. Throws Failure saying what is missing.
PythonScript find_python_script(const std::string& name);

}  // namespace specula::cli
