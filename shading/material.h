// The material and light types the shaders read are the public scene's (include/specula/scene.h):
// one definition for the embedder, the importer and the shading code.
#pragma once

#include "specula/scene.h"
