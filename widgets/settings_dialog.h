// Tools > Settings: the interface language (applied at the next start).
#pragma once

#include <QDialog>

class QComboBox;

namespace sb {

class SettingsDialog : public QDialog {
    Q_OBJECT

public:
    explicit SettingsDialog(QWidget* parent = nullptr);

    // "" (system), "en" or "tr": what the user picked.
    QString language() const;
    // Stores the choice; returns true when it differs from what was stored before.
    bool apply();

private:
    QComboBox* language_;
    QString initial_;
};

}  // namespace sb
