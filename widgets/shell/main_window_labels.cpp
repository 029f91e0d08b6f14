// The main window's skill labels: Edit > Undo/Redo, labels kept in the project and restored
// with the skills, and File > Export labels.
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QStatusBar>
#include <QUndoStack>
#include <exception>

#include "core/util/diagnostic.h"
#include "core/util/atomic_file.h"
#include "core/project/labels.h"
#include "widgets/shell/main_window.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/shell/qt_text.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_panel.h"

namespace sb {

void MainWindow::createEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("editMenu"));
    // Spelled out rather than QKeySequence::Redo, which is Ctrl+Y on some platforms.
    QAction* undo = undoStack_->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("undoAction"));
    undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    QAction* redo = undoStack_->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("redoAction"));
    redo->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    edit->addAction(undo);
    edit->addAction(redo);
}

std::string MainWindow::discoveryName() const {
    std::filesystem::path dir = project_.discoveryDir.lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();  // "a/b/" names b
    return dir.filename().string();
}

void MainWindow::restoreLabels() {
    SkillTableModel* model = skills_->model();
    model->setDiscoveryName(discoveryName());
    std::vector<SkillLabel> stored;
    try {
        stored = labelsFromJson(project_.labels, toPath(projectFile_));
    } catch (const InputError& e) {
        log(LogView::Level::Warning,
            tr("The labels were not loaded: %1").arg(toQString(e.diagnostic().text())));
        return;
    }
    int restored = 0;
    restoringLabels_ = true;
    for (const SkillLabel& label : stored) {
        if (!label.discovery.empty() && label.discovery != discoveryName()) continue;
        const std::vector<DiscoveredSkill>& skills = model->skills();
        for (size_t row = 0; row < skills.size(); ++row) {
            if (skills[row].id != label.skillId) continue;
            if (!label.members.empty() && label.members != skills[row].members) break;
            model->setLabel(static_cast<int>(row), label);
            ++restored;
            break;
        }
    }
    restoringLabels_ = false;
    const int dropped = static_cast<int>(stored.size()) - restored;
    if (dropped > 0) {
        log(LogView::Level::Warning,
            tr("Dropped %n label(s) that no longer match a discovered skill.", nullptr, dropped));
    }
    updatePlanSkills();
}

void MainWindow::onLabelsChanged() {
    if (restoringLabels_) return;
    project_.labels = labelsToJson(skills_->model()->labels());
    plan_->setLabels(skills_->model()->labels());
    setModified(true);
}

bool MainWindow::exportLabelsTo(const QString& file) {
    const std::vector<SkillLabel> labels = skills_->model()->labels();
    AtomicWriteOptions options;
    options.keepBackup = false;  // an export is made again at will; no .bak beside it
    try {
        // Machine proposals not yet accepted go with it, apart from the labels.
        writeFileAtomically(toPath(file),
                            labelsExportJson(labels, project_.proposals).dump(4) + "\n", options);
    } catch (const std::exception& e) {
        log(LogView::Level::Error, toQString(std::string(e.what())));
        QMessageBox::warning(this, tr("Export labels"),
                             tr("The labels could not be exported:\n%1").arg(e.what()));
        return false;
    }
    const QString done = tr("Exported %n label(s) to %1.", nullptr, static_cast<int>(labels.size()))
                             .arg(QFileInfo(file).absoluteFilePath());
    log(LogView::Level::Info, done);
    statusBar()->showMessage(done, 8000);
    return true;
}

void MainWindow::exportLabelsWithDialog() {
    const QFileInfo project(projectFile_);
    const QString base = projectFile_.isEmpty() ? QStringLiteral("labels.json")
                                                : project.absolutePath() + '/' +
                                                      project.completeBaseName() + ".labels.json";
    QString file = QFileDialog::getSaveFileName(this, tr("Export labels"), base,
                                                tr("JSON files (*.json);;All files (*)"));
    if (file.isEmpty()) return;
    if (QFileInfo(file).suffix().isEmpty()) file += QStringLiteral(".json");
    exportLabelsTo(file);
}

}  // namespace sb
