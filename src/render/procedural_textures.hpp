// Textures the renderer makes once, deterministically (an integer hash, no RNG state), and
// tiles over the world: the seabed's sand and the sea's wind ripples.
#pragma once

#include <cstdint>
#include <vector>

namespace buoysim {

// The sand: grey levels (255 = bright) of ripple marks over patches of coarser and finer
// sediment. Seen through the water, its pattern and its fading with distance tell the eye
// where the seabed is and how deep it lies; a uniform colour would read as more water.
// size x size texels, rows along the second texture axis; size a power of two >= 16.
std::vector<std::uint8_t> seabedTexture(int size);
// Its tile's side on the seabed, metres: ripple marks 1.6 m apart, patches of some metres.
inline constexpr float kSeabedTile_m = 32.0f;

// Wind ripples on the sea: per texel the two slopes (along x and y of the tile) of a sum of
// short waves spread around +x, with an r.m.s. slope of `rmsSlope`; size x size x 2 floats.
// WindRipples animates them.
std::vector<float> rippleSlopes(int size, float rmsSlope);
// Its tile's side on the sea, metres: ripples of 0.4 to 4 m.
inline constexpr float kRippleTile_m = 8.0f;

// Foam's texture: per texel a threshold in [0, 1] (255 = 1), blobs and streaks of some
// decimetres over patches of metres, spread evenly over its range (histogram-equalised), so
// that the foam shown where the threshold lies below a cover c takes a fraction c of the
// surface; size x size, a power of two >= 16.
std::vector<std::uint8_t> foamTexture(int size);
// Its tile's side on the sea, metres: large, so that the same marks do not repeat close by.
inline constexpr float kFoamTile_m = 24.0f;

}  // namespace buoysim
