#include "tests/support/paths.h"

namespace specula::test {

std::filesystem::path models_dir() { return std::filesystem::path(SPECULA_MODELS_DIR); }

std::filesystem::path model_path(const std::string& relative) { return models_dir() / relative; }

std::string cli_path() {
#ifdef SPECULA_CLI_PATH
  return SPECULA_CLI_PATH;
#else
  return {};
#endif
}

}  // namespace specula::test
