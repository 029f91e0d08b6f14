// Tools > Settings.
#include "widgets/settings_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "widgets/app_settings.h"

namespace sb {

SettingsDialog::SettingsDialog(QWidget* parent)
    : QDialog(parent),
      language_(new QComboBox(this)),
      paths_(new QListWidget(this)),
      initial_(languageSetting()),
      initialPaths_(packagePathsSetting()) {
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
    layout->addSpacing(8);
    layout->addWidget(createRobotSection(), 1);
    layout->addWidget(buttons);
    setMinimumWidth(520);
}

QWidget* SettingsDialog::createRobotSection() {
    auto* box = new QGroupBox(tr("Robot"), this);
    paths_->setObjectName(QStringLiteral("packagePathList"));
    paths_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    for (const QString& entry : initialPaths_) addPath(entry);

    auto* addFolder = new QPushButton(tr("Add &folder…"), box);
    addFolder->setObjectName(QStringLiteral("addPackageFolderButton"));
    addFolder->setToolTip(tr("A folder whose subfolders are packages, e.g. a workspace's src"));
    connect(addFolder, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder of packages"));
        if (!dir.isEmpty()) addPath(QDir::toNativeSeparators(dir));
    });
    auto* addPackage = new QPushButton(tr("Add &package…"), box);
    addPackage->setObjectName(QStringLiteral("addPackageButton"));
    addPackage->setToolTip(
        tr("One package folder, named after the folder (edit the part before = to rename it)"));
    connect(addPackage, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Package folder"));
        if (!dir.isEmpty()) addPath(QFileInfo(dir).fileName() + QLatin1Char('=') + dir);
    });
    auto* remove = new QPushButton(tr("&Remove"), box);
    remove->setObjectName(QStringLiteral("removePackagePathButton"));
    connect(remove, &QPushButton::clicked, this, [this] { delete paths_->currentItem(); });
    const auto updateRemove = [this, remove] {
        remove->setEnabled(paths_->currentItem() != nullptr);
    };
    connect(paths_, &QListWidget::currentRowChanged, this, updateRemove);
    updateRemove();

    auto* side = new QVBoxLayout;
    side->addWidget(addFolder);
    side->addWidget(addPackage);
    side->addWidget(remove);
    side->addStretch(1);

    auto* caption = new QLabel(tr("&Package search paths:"), box);
    caption->setBuddy(paths_);
    auto* help = new QLabel(
        tr("Meshes named <tt>package://NAME/…</tt> are looked up here, in this order, then in "
           "ROS_PACKAGE_PATH. An entry is a folder whose subfolders are packages (as in "
           "ROS_PACKAGE_PATH: the folder NAME inside it), or <tt>NAME=DIR</tt> for one package "
           "whose folder has another name. Double-click an entry to edit it. The robot is "
           "reloaded when the list changes."),
        box);
    help->setWordWrap(true);
    help->setObjectName(QStringLiteral("packagePathHelp"));

    auto* row = new QHBoxLayout;
    row->addWidget(paths_, 1);
    row->addLayout(side);
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(caption);
    layout->addLayout(row, 1);
    layout->addWidget(help);
    return box;
}

void SettingsDialog::addPath(const QString& entry) {
    auto* item = new QListWidgetItem(entry, paths_);
    item->setFlags(item->flags() | Qt::ItemIsEditable);
    item->setToolTip(entry);
    paths_->setCurrentItem(item);
}

QString SettingsDialog::language() const { return language_->currentData().toString(); }

QStringList SettingsDialog::packagePaths() const {
    QStringList entries;
    for (int i = 0; i < paths_->count(); ++i) {
        const QString entry = paths_->item(i)->text().trimmed();
        if (!entry.isEmpty()) entries << entry;
    }
    return entries;
}

bool SettingsDialog::apply() {
    setLanguageSetting(language());
    setPackagePathsSetting(packagePaths());
    return language() != initial_;
}

}  // namespace sb
