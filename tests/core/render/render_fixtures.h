// Shared helpers for the core/render tests: the default kitchen and drawables looked up by id.
#pragma once

#include <algorithm>
#include <string>

#include "core/render/scene_description.h"

namespace sb::test {

inline const KitchenScene& kitchen() {
    static const KitchenScene scene = loadDefaultScene();
    return scene;
}

// The drawable with this id, or null.
inline const Drawable* find(const SceneDescription& d, const std::string& id) {
    const auto it = std::find_if(d.drawables.begin(), d.drawables.end(),
                                 [&](const Drawable& x) { return x.id == id; });
    return it == d.drawables.end() ? nullptr : &*it;
}

}  // namespace sb::test
