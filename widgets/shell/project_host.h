// What a feature controller may ask of the shell: the project (read it; change it, which marks
// it modified), the data it works on, and the log and status bar to tell the user.
#pragma once

#include <QString>
#include <functional>

#include "core/project/project.h"
#include "widgets/shell/log_view.h"

namespace sb {

struct Dataset;

class ProjectHost {
public:
    virtual ~ProjectHost() = default;

    virtual const Project& project() const = 0;
    // The project file; empty until the project was saved or opened.
    virtual QString projectFile() const = 0;
    // Runs `edit` on the project at once and marks the project modified.
    virtual void changeProject(const std::function<void(Project&)>& edit) = 0;
    // The data shown; null before an import.
    virtual const Dataset* dataset() const = 0;

    // Where data the user opens goes while a project holds data: nowhere, into a new project, or
    // in place of this project's data (its skills, labels, proposals and plans go with it).
    enum class DataTarget { Cancel, NewProject, ReplaceData };
    // Asks before `source` is imported; after NewProject the window is already empty.
    virtual DataTarget prepareForData(const QString& source) = 0;

    virtual void log(LogView::Level level, const QString& text) = 0;
    virtual void showStatus(const QString& text) = 0;
};

}  // namespace sb
