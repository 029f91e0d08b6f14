// Tools > Settings: the interface language (applied at the next start) and the package search
// paths for robot meshes.
#pragma once

#include <QDialog>

class QComboBox;
class QListWidget;

namespace sb {

class SettingsDialog : public QDialog {
    Q_OBJECT

public:
    explicit SettingsDialog(QWidget* parent = nullptr);

    // "" (system), "en" or "tr": what the user picked.
    QString language() const;
    // The package search path entries as listed, empty ones left out.
    QStringList packagePaths() const;
    // Stores the choices; returns true when the language differs from what was stored before.
    bool apply();
    // Whether apply() stored other package paths than there were (the robot should reload).
    bool packagePathsChanged() const { return packagePaths() != initialPaths_; }

private:
    void addPath(const QString& entry);
    QWidget* createRobotSection();

    QComboBox* language_;
    QListWidget* paths_;
    QString initial_;
    QStringList initialPaths_;
};

}  // namespace sb
