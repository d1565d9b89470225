#include "specula/version.h"

namespace specula {

const char* version() { return SPECULA_VERSION_STRING; }

}  // namespace specula
