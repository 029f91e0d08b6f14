// The label schema of a scene.
#include "core/project/label_schema.h"

#include <algorithm>

#include "core/sim/demonstrator.h"

namespace sb {

std::vector<std::string> labelSchema(const KitchenScene& scene) {
    std::vector<std::string> out;
    for (const char* action : {"pick", "place", "pour"}) {
        for (const Region& region : scene.regions) {
            const std::string label = std::string(action) + "(" + region.name + ")";
            if (parseSkillLabel(scene, label)) out.push_back(label);
        }
    }
    return out;
}

const std::vector<std::string>& defaultLabelSchema() {
    static const std::vector<std::string> schema = labelSchema(loadDefaultScene());
    return schema;
}

SkillLabel makeHumanLabel(const std::string& text, const std::vector<std::string>& schema) {
    SkillLabel label;
    label.text = text;
    const size_t open = text.find('(');
    if (std::find(schema.begin(), schema.end(), text) != schema.end() &&
        open != std::string::npos) {
        label.action = text.substr(0, open);
        label.location = text.substr(open + 1, text.size() - open - 2);
    }
    return label;
}

}  // namespace sb
