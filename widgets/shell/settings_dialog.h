// Tools > Settings: the interface language (applied at the next start), the package search
// paths for robot meshes, and the vision-language model that labels skills.
#pragma once

#include <QDialog>

#include "widgets/shell/app_settings.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QSpinBox;
class QTabWidget;

namespace sb {

class SettingsDialog : public QDialog {
    Q_OBJECT

public:
    explicit SettingsDialog(QWidget* parent = nullptr);

    // "" (system), "en" or "tr": what the user picked.
    QString language() const;
    // The package search path entries as listed, empty ones left out.
    QStringList packagePaths() const;
    // The Vision-language model page as filled in, and its key.
    VlmSettings vlm() const;
    QString apiKey() const;
    bool rememberKey() const;
    QTabWidget* tabs() const { return tabs_; }
    // Stores the choices (the key through setVlmApiKey); returns true when the language differs
    // from what was stored before.
    bool apply();
    // Whether apply() stored other package paths than there were (the robot should reload).
    bool packagePathsChanged() const { return packagePaths() != initialPaths_; }

private:
    void addPath(const QString& entry);
    QWidget* createRobotSection();
    QWidget* createVlmPage();
    QGroupBox* createModelGroup(QWidget* page, const VlmSettings& stored);
    QGroupBox* createSnapshotGroup(QWidget* page, const VlmSettings& stored);
    void updateVlmFields();

    QTabWidget* tabs_;
    QComboBox* language_;
    QListWidget* paths_;
    QString initial_;
    QStringList initialPaths_;
    QComboBox* provider_ = nullptr;
    QLineEdit* baseUrl_ = nullptr;
    QLineEdit* model_ = nullptr;
    QLineEdit* key_ = nullptr;
    QCheckBox* rememberKey_ = nullptr;
    QCheckBox* moveOn_ = nullptr;
    QLabel* keyHelp_ = nullptr;
    QDoubleSpinBox* timeout_ = nullptr;
    QSpinBox* rows_ = nullptr;
    QSpinBox* cols_ = nullptr;
    QComboBox* view_ = nullptr;
};

}  // namespace sb
