// The questions a main window asks, answered without a modal box: unsaved changes (and authored
// demonstrations) are discarded and data opened into a project replaces its data.
#pragma once

#include "widgets/authoring/authoring_controller.h"
#include "widgets/shell/main_window.h"
#include "widgets/shell/project_session.h"

namespace sb::test {

inline void quietPrompts(sb::MainWindow& window) {
    window.session()->setUnsavedChangesPrompt([] { return QMessageBox::Discard; });
    window.authoring()->setDiscardPrompt([] { return true; });
    window.session()->setSaveFailedPrompt([](const QString&) { return false; });
    window.session()->setOpenDataPrompt(
        [](const QString&) { return sb::ProjectHost::DataTarget::ReplaceData; });
}

}  // namespace sb::test
