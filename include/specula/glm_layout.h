// The GLM types that cross specula's API, and the GLM settings the library was built with. GLM is
// header-only, so an embedder's GLM_FORCE_* definitions would otherwise change, in the
// embedder's files only, the layout of a type or the clip conventions of an inline function the
// library also uses: a silent mismatch. These checks turn it into a compile error.
#pragma once

#if defined(GLM_FORCE_DEFAULT_ALIGNED_GENTYPES) || defined(GLM_FORCE_ALIGNED_GENTYPES)
#error "specula: GLM_FORCE_(DEFAULT_)ALIGNED_GENTYPES changes the layout of glm::vec3/vec4, which specula's API passes; build without it"
#endif
#if defined(GLM_FORCE_DEPTH_ZERO_TO_ONE)
#error "specula: GLM_FORCE_DEPTH_ZERO_TO_ONE changes glm::perspective's clip depth range; specula is built for OpenGL's [-1, 1]"
#endif
#if defined(GLM_FORCE_LEFT_HANDED)
#error "specula: GLM_FORCE_LEFT_HANDED changes glm's projection handedness; specula is built right-handed (glTF)"
#endif
#if defined(GLM_FORCE_QUAT_DATA_WXYZ)
#error "specula: GLM_FORCE_QUAT_DATA_WXYZ changes glm::quat's layout; build without it"
#endif

#include <glm/glm.hpp>

#include <type_traits>

static_assert(sizeof(glm::vec2) == 8 && alignof(glm::vec2) == 4, "specula: glm::vec2 is 2 floats");
static_assert(sizeof(glm::vec3) == 12 && alignof(glm::vec3) == 4, "specula: glm::vec3 is 3 floats");
static_assert(sizeof(glm::vec4) == 16 && alignof(glm::vec4) == 4, "specula: glm::vec4 is 4 floats");
static_assert(sizeof(glm::mat4) == 64 && alignof(glm::mat4) == 4,
              "specula: glm::mat4 is 16 floats, column-major");
static_assert(std::is_trivially_copyable_v<glm::vec4> && std::is_trivially_copyable_v<glm::mat4>,
              "specula: glm value types are trivially copyable");
