// Tools > Settings.
#include "widgets/settings_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "widgets/app_settings.h"

namespace sb {

SettingsDialog::SettingsDialog(QWidget* parent)
    : QDialog(parent), language_(new QComboBox(this)), initial_(languageSetting()) {
    setObjectName(QStringLiteral("settingsDialog"));
    setWindowTitle(tr("Settings"));

    language_->setObjectName(QStringLiteral("languageCombo"));
    language_->addItem(tr("System default (%1)").arg(QLocale::system().nativeLanguageName()),
                       QString());
    // Each language is named in itself, so a user who cannot read the current one finds theirs.
    language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
    language_->addItem(QStringLiteral("Türkçe"), QStringLiteral("tr"));
    const int current = language_->findData(initial_);
    language_->setCurrentIndex(current < 0 ? 0 : current);

    auto* note = new QLabel(tr("A new language takes effect when skillbench is restarted."), this);
    note->setWordWrap(true);
    note->setEnabled(false);

    auto* form = new QFormLayout;
    form->addRow(tr("&Language:"), language_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(note);
    layout->addStretch(1);
    layout->addWidget(buttons);
    setMinimumWidth(380);
}

QString SettingsDialog::language() const { return language_->currentData().toString(); }

bool SettingsDialog::apply() {
    setLanguageSetting(language());
    return language() != initial_;
}

}  // namespace sb
