// One skill's label proposal from the offline labeler or from a VLM shown its snapshot grid.
#include "core/vlm/skill_labeling.h"

#include <ctime>

#include "core/project/label_schema.h"
#include "core/render/image_codec.h"
#include "core/render/kitchen_replay.h"
#include "core/render/offscreen_renderer.h"
#include "core/sim/demonstrator.h"
#include "core/sim/offline_labeler.h"
#include "core/vlm/vlm_labeler.h"

namespace sb {
namespace {

LabelProposal offlineProposal(const KitchenScene& scene, const EeTrajectory& played) {
    const OfflineLabel offline = labelOffline(scene, played);
    LabelProposal p;
    p.action = offline.action;
    p.location = offline.location;
    p.text = offline.label;
    p.confidence = offline.confidence;
    p.provider = "offline";
    p.reason = offline.reason;
    return p;
}

LabelProposal vlmProposal(const KitchenScene& scene, const EeTrajectory& played,
                          const LabelingOptions& options, std::stop_token stop) {
    const KitchenReplay replay(scene, replayStart(scene, played), played, {}, options.robot);
    const SnapshotGrid grid = renderSnapshotGrid(replay, options.grid);
    const std::unique_ptr<VlmClient> client = makeVlmClient(*options.vlm);
    const VlmProposal answer =
        labelWithVlm(*client, pngBytes(grid.environment), pngBytes(grid.image), labelSchema(scene),
                     loadPrompts(), std::move(stop));
    LabelProposal p;
    p.action = answer.action;
    p.location = answer.location;
    p.text = answer.label.empty() ? answer.rawAnswer : answer.label;
    p.confidence = answer.confidence;
    p.provider = answer.provider;
    p.model = answer.model;
    p.analysis = answer.analysis;
    p.reason = answer.rawAnswer;
    return p;
}

}  // namespace

std::string utcTimestamp() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return buf;
}

LabelProposal proposeLabel(const KitchenScene& scene, int skillId, const EeTrajectory& played,
                           const LabelingOptions& options, std::stop_token stop) {
    LabelProposal p = options.vlm ? vlmProposal(scene, played, options, std::move(stop))
                                  : offlineProposal(scene, played);
    p.skillId = skillId;
    p.time = utcTimestamp();
    return p;
}

}  // namespace sb
