// The open project and its file: New, Open, Save, Save As, Recent.
#include "widgets/shell/project_session.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMimeData>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUrl>

#include "core/util/diagnostic.h"
#include "widgets/data/data_controller.h"
#include "widgets/labeling/labeling_controller.h"
#include "widgets/planning/planning_controller.h"
#include "widgets/shell/named_action.h"
#include "widgets/shell/qt_text.h"
#include "widgets/shell/recent_files.h"
#include "widgets/training/training_controller.h"

namespace sb {
namespace {
constexpr int kStatusTimeoutMs = 8000;
// The built-in dataset: the paper's ten kitchen skills, four demonstrations each.
constexpr int kKitchenDemosPerSkill = 4;
constexpr std::uint64_t kKitchenSeed = 1;
}  // namespace

QString projectFileFilter() {
    return ProjectSession::tr("skillbench projects (*.%1);;All files (*)")
        .arg(QLatin1String(kProjectSuffix));
}

bool isProjectFile(const QString& path) {
    return QFileInfo(path).suffix().compare(QLatin1String(kProjectSuffix), Qt::CaseInsensitive) ==
           0;
}

ProjectSession::ProjectSession(QMainWindow* window, LogView* log)
    : QObject(window), window_(window), log_(log) {
    setModified(false);
}

void ProjectSession::setFeatures(const Features& features) {
    features_ = features;
    connect(features_.data, &DataController::imported, this, &ProjectSession::dataImported);
}

void ProjectSession::changeProject(const std::function<void(Project&)>& edit) {
    edit(project_);
    setModified(true);
}

const Dataset* ProjectSession::dataset() const { return features_.data->dataset().get(); }

void ProjectSession::log(LogView::Level level, const QString& text) {
    log_->addMessage(level, text);
}

void ProjectSession::showStatus(const QString& text) {
    window_->statusBar()->showMessage(text, kStatusTimeoutMs);
}

void ProjectSession::dataImported(const std::filesystem::path& source, bool forProject) {
    if (!forProject) {
        recent_->add(toQString(source), false);
        // The import dropped what was derived from the old data; the docks show that.
        features_.labeling->restoreProposals();
        features_.planning->restorePlans();
    }
    features_.training->dataImported(forProject);
}

ProjectHost::DataTarget ProjectSession::prepareForData(const QString& source) {
    if (project_.datasetSource.empty()) return DataTarget::ReplaceData;  // nothing to lose
    const DataTarget answer = dataPrompt_ ? dataPrompt_(source) : askDataTarget(source);
    if (answer != DataTarget::NewProject) return answer;
    if (!confirmDiscardChanges()) return DataTarget::Cancel;
    newProject();
    return answer;
}

ProjectHost::DataTarget ProjectSession::askDataTarget(const QString& source) {
    const auto count = [](const nlohmann::json& items) { return int(items.size()); };
    const QString dropped =
        tr("%n skill(s)", nullptr, count(project_.skills)) + QStringLiteral(", ") +
        tr("%n label(s)", nullptr, count(project_.labels)) + QStringLiteral(", ") +
        tr("%n proposal(s)", nullptr, int(project_.proposals.size())) + QStringLiteral(", ") +
        tr("%n plan(s)", nullptr, count(project_.plans));
    QMessageBox box(QMessageBox::Question, tr("Open data"),
                    tr("This project already holds the data of %1.")
                        .arg(toQString(project_.datasetSource.filename())),
                    QMessageBox::Cancel, window_);
    box.setInformativeText(
        tr("Open %1 in a new project, or replace this project's data? Replacing drops what was "
           "found in the old data: %2.")
            .arg(toQString(toPath(source).filename()), dropped));
    QPushButton* fresh = box.addButton(tr("Open in &New Project"), QMessageBox::AcceptRole);
    QPushButton* replace = box.addButton(tr("&Replace Data"), QMessageBox::DestructiveRole);
    box.setDefaultButton(fresh);
    box.exec();
    if (box.clickedButton() == fresh) return DataTarget::NewProject;
    if (box.clickedButton() == replace) return DataTarget::ReplaceData;
    return DataTarget::Cancel;
}

void ProjectSession::replaceProject(Project project, const QString& file) {
    features_.training->stopForNewProject();
    project_ = std::move(project);
    file_ = file;
    features_.labeling->restoreProposals();
    features_.planning->restorePlans();
    emit dataClosed();
    setModified(false);
}

void ProjectSession::newProject() {
    replaceProject(Project{}, {});
    features_.data->clearProblems();
    window_->statusBar()->clearMessage();
    log(LogView::Level::Info, tr("New project."));
}

void ProjectSession::newFromKitchen(const QString& dir) {
    const std::filesystem::path target = std::filesystem::absolute(toPath(dir));
    newProject();
    features_.data->beginImport(
        target, {}, false, [target](const ImportProgressFn& progress, std::stop_token stop) {
            return runKitchenImport(target, kKitchenDemosPerSkill, kKitchenSeed, progress, stop);
        });
}

bool ProjectSession::openProject(const QString& file) {
    Project loaded;
    try {
        loaded = loadProject(toPath(file));
    } catch (const InputError& e) {
        ImportOutcome failed;
        failed.source = toPath(file);
        failed.problems.push_back(e.diagnostic());
        features_.data->reportProblems(failed, 0);
        showStatus(tr("Could not open the project: see the problem list."));
        return false;
    }
    replaceProject(std::move(loaded), QFileInfo(file).absoluteFilePath());
    recent_->add(file_, true);
    log(LogView::Level::Info, tr("Opened project %1.").arg(file_));
    if (!project_.datasetSource.empty()) {
        features_.data->beginImport(project_.datasetSource, project_.importOptions, true);
    }
    return true;
}

bool ProjectSession::saveProjectTo(const QString& file) {
    if (dataset()) project_.datasetSource = dataset()->source;
    try {
        saveProject(project_, toPath(file));
    } catch (const std::exception& e) {
        // The window keeps every change; the file on disk is the version saved before.
        log(LogView::Level::Error, toQString(std::string(e.what())));
        showStatus(tr("Not saved: the changes are only in this window"));
        const QString error = toQString(std::string(e.what()));
        return (saveFailedPrompt_ ? saveFailedPrompt_(error) : askSaveAsAfterFailure(error)) &&
               saveAs();
    }
    file_ = QFileInfo(file).absoluteFilePath();
    setModified(false);
    recent_->add(file_, true);
    log(LogView::Level::Info, tr("Saved project %1.").arg(file_));
    showStatus(tr("Saved %1").arg(QFileInfo(file).fileName()));
    return true;
}

bool ProjectSession::save() { return file_.isEmpty() ? saveAs() : saveProjectTo(file_); }

bool ProjectSession::askSaveAsAfterFailure(const QString& error) {
    QMessageBox box(QMessageBox::Warning, tr("Save project"),
                    tr("The project could not be saved:\n%1\n\nYour changes are kept in this "
                       "window. Save them somewhere else?")
                        .arg(error),
                    QMessageBox::Cancel, window_);
    QPushButton* saveAs = box.addButton(tr("Save &As…"), QMessageBox::AcceptRole);
    box.setDefaultButton(saveAs);
    box.exec();
    return box.clickedButton() == saveAs;
}

bool ProjectSession::saveAs() {
    QString file = saveAsChooser_ ? saveAsChooser_(file_)
                                  : QFileDialog::getSaveFileName(window_, tr("Save project as"),
                                                                 file_, projectFileFilter());
    if (file.isEmpty()) return false;
    if (QFileInfo(file).suffix().isEmpty())
        file += QLatin1Char('.') + QLatin1String(kProjectSuffix);
    return saveProjectTo(file);
}

void ProjectSession::openProjectWithDialog() {
    if (!confirmDiscardChanges()) return;
    const QString file =
        QFileDialog::getOpenFileName(window_, tr("Open project"), {}, projectFileFilter());
    if (!file.isEmpty()) openProject(file);
}

void ProjectSession::openPath(const QString& path, bool isProject) {
    if (!isProject) {
        features_.data->importPath(path);
    } else if (confirmDiscardChanges()) {
        openProject(path);
    }
}

bool ProjectSession::confirmDiscardChanges() {
    if (!features_.training->confirmStop()) return false;
    if (!modified_) return true;
    const QMessageBox::StandardButton answer =
        savePrompt_ ? savePrompt_()
                    : QMessageBox::question(
                          window_, tr("Unsaved changes"),
                          tr("The project has changed since it was last saved. Save it first?"),
                          QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                          QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

QList<QAction*> ProjectSession::createFileActions() {
    const auto kitchen = [this] {
        if (!confirmDiscardChanges()) return;
        const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
        newFromKitchen(base + QStringLiteral("/kitchen-demos"));
    };
    const auto fresh = [this] {
        if (confirmDiscardChanges()) newProject();
    };
    return {
        namedAction(this, tr("New from built-in &kitchen"), "newFromKitchenAction", kitchen),
        namedAction(this, tr("&New project"), "newProjectAction", fresh, QKeySequence::New),
        namedAction(
            this, tr("&Open project…"), "openProjectAction", [this] { openProjectWithDialog(); },
            QKeySequence::Open),
        namedAction(
            this, tr("&Save project"), "saveProjectAction", [this] { save(); }, QKeySequence::Save),
        namedAction(
            this, tr("Save project &as…"), "saveProjectAsAction", [this] { saveAs(); },
            QKeySequence::SaveAs)};
}

bool ProjectSession::canOpenDropped(const QMimeData& mime) const {
    const QList<QUrl> urls = mime.urls();
    return !urls.isEmpty() && urls.first().isLocalFile() && !features_.data->isImporting();
}

void ProjectSession::openDropped(const QMimeData& mime) {
    const QList<QUrl> urls = mime.urls();
    if (urls.isEmpty() || !urls.first().isLocalFile()) return;
    const QString path = urls.first().toLocalFile();
    if (urls.size() > 1)
        log(LogView::Level::Warning,
            tr("Several items were dropped; only %1 is imported.").arg(path));
    openPath(path, isProjectFile(path));
}

void ProjectSession::createRecentMenu(QMenu* menu) {
    recent_ = new RecentMenu(menu);
    connect(recent_, &RecentMenu::openRequested, this, &ProjectSession::openRecent);
}

void ProjectSession::openRecent(const QString& path, bool isProject) {
    if (!QFileInfo::exists(path)) {
        log(LogView::Level::Error,
            tr("%1 no longer exists; removed from the recent list.").arg(path));
        recent_->remove(path, isProject);
        return;
    }
    openPath(path, isProject);
}

void ProjectSession::setModified(bool modified) {
    modified_ = modified;
    const QString name = file_.isEmpty() ? tr("Untitled project") : QFileInfo(file_).fileName();
    window_->setWindowTitle(tr("%1[*] — skillbench").arg(name));
    window_->setWindowModified(modified_);
}

}  // namespace sb
