// Label proposals on a worker thread.
#include "widgets/labeling/labeling_task.h"

#include <algorithm>
#include <chrono>
#include <exception>

#include "core/vlm/vlm_error.h"
#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

CameraPreset presetOfName(const QString& name) {
    if (name == QLatin1String("front")) return CameraPreset::Front;
    if (name == QLatin1String("top")) return CameraPreset::Top;
    if (name == QLatin1String("left")) return CameraPreset::Left;
    if (name == QLatin1String("right")) return CameraPreset::Right;
    return CameraPreset::Reset;
}

}  // namespace

LabelingOptions labelingOptions(const VlmSettings& settings, const QString& apiKey, bool useVlm) {
    LabelingOptions options;
    options.grid.rows = std::max(1, settings.gridRows);
    options.grid.cols = std::max(1, settings.gridCols);
    options.grid.view = presetOfName(settings.view);
    if (!useVlm || settings.provider == QLatin1String("offline")) return options;
    ProviderConfig config;
    config.kind = providerFromName(settings.provider.toStdString());
    config.baseUrl = settings.baseUrl.trimmed().toStdString();
    config.model = settings.model.trimmed().toStdString();
    config.timeoutSeconds = settings.timeoutSeconds;
    config.apiKey = resolveApiKey(config.kind, apiKey.toStdString());
    options.vlm = std::move(config);
    return options;
}

QString proposalSource(const LabelProposal& proposal) {
    const QString provider = toQString(proposal.provider);
    return proposal.model.empty() ? provider : provider + ':' + toQString(proposal.model);
}

LabelingTask::LabelingTask(QObject* parent) : QObject(parent) {}

LabelingTask::~LabelingTask() { stopAndWait(); }

void LabelingTask::start(KitchenScene scene, std::vector<LabelingJob> jobs,
                         LabelingOptions options) {
    work_.start([this, scene = std::move(scene), jobs = std::move(jobs),
                 options = std::move(options)](std::stop_token stop,
                                               const BackgroundWork::Post& post) {
        using Clock = std::chrono::steady_clock;
        const auto begin = Clock::now();
        LabelingOutcome outcome;
        outcome.requested = static_cast<int>(jobs.size());
        const int total = outcome.requested;
        for (int i = 0; i < total && !stop.stop_requested(); ++i) {
            // The time left from the mean time per finished skill.
            const double elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
            const double left = i == 0 ? -1.0 : elapsed / i * (total - i);
            const int id = jobs[size_t(i)].skillId;
            post([this, i, total, id, left] { emit progress(i, total, id, left); });
            try {
                LabelProposal p = proposeLabel(scene, id, jobs[size_t(i)].played, options, stop);
                ++outcome.proposed;
                post([this, p = std::move(p)] { emit proposed(p); });
            } catch (const VlmError& e) {
                if (e.kind() == VlmErrorKind::Cancelled) break;
                outcome.error = tr("skill %1: %2").arg(id).arg(toQString(std::string(e.what())));
                break;
            } catch (const std::exception& e) {
                outcome.error = tr("skill %1: %2").arg(id).arg(toQString(std::string(e.what())));
                break;
            }
        }
        outcome.stopped = outcome.error.isEmpty() && outcome.proposed < total;
        post.last([this, outcome] { emit finished(outcome); });
    });
}

void LabelingTask::requestStop() { work_.requestStop(); }

void LabelingTask::stopAndWait() { work_.stopAndWait(); }

}  // namespace sb
