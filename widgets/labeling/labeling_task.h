// Runs sb::proposeLabel for a list of skills on a worker thread (offline labeler or VLM), and
// hands each proposal and the progress ("skill 3 of 10", time left) to the GUI thread.
#pragma once

#include <QObject>
#include <QString>
#include <vector>

#include "core/data/demonstration.h"
#include "core/discovery/discovery.h"
#include "core/project/labels.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"
#include "core/vlm/skill_labeling.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/background_work.h"

namespace sb {

// One skill to label: its id and the decoded mean the robot plays (robot base frame).
struct LabelingJob {
    int skillId = 0;
    EeTrajectory played;
};

// The options a run uses: the offline labeler when `useVlm` is false or the provider is
// "offline", else the configured VLM with the key of the settings or of the environment.
LabelingOptions labelingOptions(const VlmSettings& settings, const QString& apiKey, bool useVlm);
// "openai:gpt-4o", "offline": what the user is told labels, and the source of accepted labels.
QString proposalSource(const LabelProposal& proposal);

struct LabelingOutcome {
    int requested = 0;
    int proposed = 0;
    bool stopped = false;  // ended by Cancel
    QString error;         // the failure that ended the run early, else empty
};

class LabelingTask : public QObject {
    Q_OBJECT

public:
    explicit LabelingTask(QObject* parent = nullptr);
    ~LabelingTask() override;  // stops and joins

    // Does nothing while a run is going on.
    void start(KitchenScene scene, std::vector<LabelingJob> jobs, LabelingOptions options);
    // Returns at once; finished(outcome with stopped set) follows when the current request ends
    // (libcurl checks about once a second).
    void requestStop();
    // Stops and joins; nothing more is emitted for the run.
    void stopAndWait();
    bool isRunning() const { return work_.isRunning(); }

signals:
    // Before skill `index` (0-based) of `total` starts; seconds left is negative until one
    // skill has finished.
    void progress(int index, int total, int skillId, double secondsLeft);
    void proposed(const sb::LabelProposal& proposal);
    void finished(const sb::LabelingOutcome& outcome);

private:
    BackgroundWork work_{this};
};

}  // namespace sb
