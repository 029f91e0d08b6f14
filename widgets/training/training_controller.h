// The Training dock: skill discovery on the data, in the project's discovery folder; stopping a
// running discovery; the skills found go to the Skills dock.
#pragma once

#include <QObject>
#include <filesystem>
#include <functional>
#include <memory>

class QWidget;

namespace sb {

class LabelingController;
class ProjectHost;
class SkillsController;
class TrainingPanel;
struct Dataset;
struct DiscoveryOutcome;

class TrainingController : public QObject {
    Q_OBJECT

public:
    // Asked when a running discovery would be stopped: true means "stop it".
    using StopPrompt = std::function<bool()>;

    TrainingController(ProjectHost& host, SkillsController& skills, LabelingController& labeling,
                       QWidget* parent);

    TrainingPanel* panel() const { return panel_; }
    void setDataset(std::shared_ptr<const Dataset> dataset);
    // After an import: the data's ground truth, and for the data of a new project (not of an
    // opened one) no discovery folder yet.
    void dataImported(bool forProject);
    // The project's discovered skills (when it has a discovery folder) into the Skills dock, and
    // watching the fold it submitted to a cluster (when one is not merged yet).
    void loadDiscovery();
    // Asks (through the prompt) whether to stop a running discovery; true means "go ahead".
    bool confirmStop();
    // Stops a running discovery and forgets its folder: another project comes.
    void stopForNewProject();
    bool isRunning() const;
    void setStopPrompt(StopPrompt prompt) { stopPrompt_ = std::move(prompt); }

private:
    std::filesystem::path discoveryBase() const;
    void loadFinishedDiscovery();
    void finishDiscovery(const DiscoveryOutcome& outcome);

    ProjectHost& host_;
    SkillsController& skills_;
    LabelingController& labeling_;
    TrainingPanel* panel_;
    StopPrompt stopPrompt_;
};

}  // namespace sb
