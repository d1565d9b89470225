// Mip levels of a Texture (the rule at specula::Texture::mip_levels): each level is the exact
// area average of the stored unorm16 level above it, rounded to nearest with ties up. With the
// two adjustments glTF materials need (normals in float, the alpha scale in double; both rounded
// to nearest unorm16):
//  - normal maps: each level's xyz (decoded as 2c - 1) is renormalised, and the length of the
//    averaged (unnormalised) normal is kept in the alpha channel: Toksvig's measure of the
//    variance the level lost (M. Toksvig, "Mipmapping Normal Maps", JGT 10(3), 2005);
//  - alpha-tested base colours: each level's alpha is scaled so that the fraction of texels at
//    or above the cutoff is that of level 0 (I. Castaño, "Computing Alpha Mipmaps", 2010), so
//    masked foliage does not thin out with distance.
#pragma once

#include "scene/scene.h"

namespace specula {

enum class MipContent : uint8_t { color, normal_map, alpha_coverage };

// Replaces texture.mip_levels. `alpha_cutoff` is used for MipContent::alpha_coverage only.
// normal_map also sets level 0's alpha to 1 (a unit normal); both adjustments need 4 channels.
void build_texture_mipmaps(Texture& texture, MipContent content, float alpha_cutoff = 0.5f);

}  // namespace specula
