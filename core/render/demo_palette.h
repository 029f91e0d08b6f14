// The colours that tell demonstrations apart, shared by the 3D view's paths and the channel
// plot, so the i-th selected demo looks the same in both.
#pragma once

#include <array>
#include <cstddef>

#include "core/render/scene_description.h"

namespace sb {

// The "tableau" colours without its grey, which the 3D view keeps for demos shown as context
// beside a decoded mean. Cycles after the ninth.
inline Rgba demoColour(std::size_t i) {
    static constexpr std::array<Rgba, 9> kColours{{{0.12F, 0.47F, 0.71F, 1.0F},
                                                   {1.0F, 0.5F, 0.05F, 1.0F},
                                                   {0.17F, 0.63F, 0.17F, 1.0F},
                                                   {0.84F, 0.15F, 0.16F, 1.0F},
                                                   {0.58F, 0.4F, 0.74F, 1.0F},
                                                   {0.55F, 0.34F, 0.29F, 1.0F},
                                                   {0.89F, 0.47F, 0.76F, 1.0F},
                                                   {0.74F, 0.74F, 0.13F, 1.0F},
                                                   {0.09F, 0.75F, 0.81F, 1.0F}}};
    return kColours[i % kColours.size()];
}

}  // namespace sb
