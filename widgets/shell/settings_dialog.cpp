// Tools > Settings.
#include "widgets/shell/settings_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "core/vlm/vlm_client.h"
#include "widgets/shell/qt_text.h"

namespace sb {

SettingsDialog::SettingsDialog(QWidget* parent)
    : QDialog(parent),
      tabs_(new QTabWidget(this)),
      language_(new QComboBox(this)),
      paths_(new QListWidget(this)),
      initial_(languageSetting()),
      initialPaths_(packagePathsSetting()) {
    setObjectName(QStringLiteral("settingsDialog"));
    setWindowTitle(tr("Settings"));

    language_->setObjectName(QStringLiteral("languageCombo"));
    // The C locale (no LANG set) has no language name: say which language that means.
    const QString system = QLocale::system().nativeLanguageName();
    language_->addItem(
        system.isEmpty() ? tr("System default (English)") : tr("System default (%1)").arg(system),
        QString());
    // Each language is named in itself, so a user who cannot read the current one finds theirs.
    language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
    language_->addItem(QStringLiteral("Türkçe"), QStringLiteral("tr"));
    const int current = language_->findData(initial_);
    language_->setCurrentIndex(current < 0 ? 0 : current);

    auto* note = new QLabel(tr("A new language takes effect when skillbench is restarted."), this);
    note->setWordWrap(true);
    note->setEnabled(false);

    moveOn_ = new QCheckBox(tr("A number key in the Skills list labels and &moves on to the "
                               "next unlabeled skill"),
                            this);
    moveOn_->setObjectName(QStringLiteral("moveOnCheck"));
    moveOn_->setChecked(moveOnAfterLabelSetting());

    auto* form = new QFormLayout;
    form->addRow(tr("&Language:"), language_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* general = new QWidget(tabs_);
    auto* generalLayout = new QVBoxLayout(general);
    generalLayout->addLayout(form);
    generalLayout->addWidget(note);
    generalLayout->addSpacing(8);
    generalLayout->addWidget(moveOn_);
    generalLayout->addSpacing(8);
    generalLayout->addWidget(createRobotSection(), 1);
    tabs_->setObjectName(QStringLiteral("settingsTabs"));
    tabs_->addTab(general, tr("&General"));
    tabs_->addTab(createVlmPage(), tr("&Vision-language model"));

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(tabs_, 1);
    layout->addWidget(buttons);
    setMinimumWidth(560);
}

QWidget* SettingsDialog::createVlmPage() {
    auto* page = new QWidget(tabs_);
    page->setObjectName(QStringLiteral("vlmPage"));
    const VlmSettings stored = vlmSettings();
    auto* layout = new QVBoxLayout(page);
    layout->addWidget(createModelGroup(page, stored));
    layout->addWidget(createSnapshotGroup(page, stored));
    layout->addStretch(1);

    connect(provider_, &QComboBox::currentIndexChanged, this, &SettingsDialog::updateVlmFields);
    updateVlmFields();
    return page;
}

QGroupBox* SettingsDialog::createModelGroup(QWidget* page, const VlmSettings& stored) {
    provider_ = new QComboBox(page);
    provider_->setObjectName(QStringLiteral("vlmProviderCombo"));
    provider_->addItem(tr("Offline labeler (no network)"), QStringLiteral("offline"));
    provider_->addItem(tr("OpenAI-compatible (OpenAI, Ollama, llama.cpp, vLLM)"),
                       QStringLiteral("openai"));
    provider_->addItem(tr("Google Gemini"), QStringLiteral("gemini"));
    provider_->setCurrentIndex(std::max(0, provider_->findData(stored.provider)));

    baseUrl_ = new QLineEdit(stored.baseUrl, page);
    baseUrl_->setObjectName(QStringLiteral("vlmBaseUrlEdit"));
    baseUrl_->setClearButtonEnabled(true);
    model_ = new QLineEdit(stored.model, page);
    model_->setObjectName(QStringLiteral("vlmModelEdit"));

    key_ = new QLineEdit(vlmApiKey(), page);
    key_->setObjectName(QStringLiteral("vlmApiKeyEdit"));
    key_->setEchoMode(QLineEdit::Password);
    key_->setClearButtonEnabled(true);
    rememberKey_ =
        new QCheckBox(tr("&Remember the key (stored unencrypted in the settings)"), page);
    rememberKey_->setObjectName(QStringLiteral("vlmRememberKeyCheck"));
    rememberKey_->setChecked(vlmApiKeyRemembered());
    keyHelp_ = new QLabel(page);
    keyHelp_->setObjectName(QStringLiteral("vlmKeyHelp"));
    keyHelp_->setWordWrap(true);
    keyHelp_->setEnabled(false);

    timeout_ = new QDoubleSpinBox(page);
    timeout_->setObjectName(QStringLiteral("vlmTimeoutSpin"));
    timeout_->setRange(1, 3600);
    timeout_->setDecimals(0);
    timeout_->setSuffix(tr(" s"));
    timeout_->setValue(stored.timeoutSeconds);
    timeout_->setToolTip(tr("Per request; a skill takes two requests"));
    timeout_->setMaximumWidth(timeout_->sizeHint().width() + 40);

    auto* model = new QGroupBox(tr("Model"), page);
    auto* modelForm = new QFormLayout(model);
    modelForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    modelForm->addRow(tr("&Provider:"), provider_);
    modelForm->addRow(tr("&Base URL:"), baseUrl_);
    modelForm->addRow(tr("&Model:"), model_);
    modelForm->addRow(tr("API &key:"), key_);
    modelForm->addRow(QString(), rememberKey_);
    modelForm->addRow(QString(), keyHelp_);
    modelForm->addRow(tr("&Timeout:"), timeout_);
    return model;
}

QGroupBox* SettingsDialog::createSnapshotGroup(QWidget* page, const VlmSettings& stored) {
    rows_ = new QSpinBox(page);
    rows_->setObjectName(QStringLiteral("gridRowsSpin"));
    cols_ = new QSpinBox(page);
    cols_->setObjectName(QStringLiteral("gridColsSpin"));
    for (QSpinBox* spin : {rows_, cols_}) spin->setRange(1, 8);
    rows_->setValue(stored.gridRows);
    cols_->setValue(stored.gridCols);
    auto* grid = new QHBoxLayout;
    grid->addWidget(rows_);
    grid->addWidget(new QLabel(tr("rows ×"), page));
    grid->addWidget(cols_);
    grid->addWidget(new QLabel(tr("columns"), page));
    grid->addStretch(1);

    view_ = new QComboBox(page);
    view_->setObjectName(QStringLiteral("gridViewCombo"));
    const std::pair<const char*, QString> views[] = {{"reset", tr("Default (front corner)")},
                                                     {"front", tr("Front")},
                                                     {"top", tr("Top")},
                                                     {"left", tr("Left")},
                                                     {"right", tr("Right")}};
    for (const auto& [code, name] : views) view_->addItem(name, QString::fromLatin1(code));
    view_->setCurrentIndex(std::max(0, view_->findData(stored.view)));

    auto* snapshots = new QGroupBox(tr("Snapshot grid"), page);
    auto* gridForm = new QFormLayout(snapshots);
    auto* gridCaption = new QLabel(tr("&Grid:"), snapshots);
    gridCaption->setBuddy(rows_);
    gridForm->addRow(gridCaption, grid);
    gridForm->addRow(tr("&View:"), view_);
    auto* gridNote = new QLabel(tr("What the model is shown, and what the Labeling panel shows "
                                   "for every proposal."),
                                snapshots);
    gridNote->setWordWrap(true);
    gridNote->setEnabled(false);
    gridForm->addRow(gridNote);
    return snapshots;
}

void SettingsDialog::updateVlmFields() {
    const QString provider = provider_->currentData().toString();
    const bool offline = provider == QLatin1String("offline");
    for (QWidget* field :
         std::initializer_list<QWidget*>{baseUrl_, model_, key_, rememberKey_, timeout_})
        field->setEnabled(!offline);
    if (offline) {
        baseUrl_->setPlaceholderText({});
        model_->setPlaceholderText({});
        keyHelp_->setText(
            tr("The offline labeler reads the simulated execution of each skill; "
               "it needs no network and no key."));
        return;
    }
    const ProviderKind kind = providerFromName(provider.toStdString());
    baseUrl_->setPlaceholderText(toQString(defaultBaseUrl(kind)));
    model_->setPlaceholderText(kind == ProviderKind::Gemini ? QStringLiteral("gemini-1.5-flash")
                                                            : QStringLiteral("gpt-4o"));
    const char* variable = kind == ProviderKind::Gemini ? "GEMINI_API_KEY" : "OPENAI_API_KEY";
    const bool set = !qEnvironmentVariableIsEmpty(variable);
    keyHelp_->setText(
        tr("Empty: %1 is used (%2). Local servers need no key. Unless remembered, "
           "the key is kept for this session only.")
            .arg(QString::fromLatin1(variable), set ? tr("set in this session") : tr("not set")));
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

VlmSettings SettingsDialog::vlm() const {
    VlmSettings s;
    s.provider = provider_->currentData().toString();
    s.baseUrl = baseUrl_->text().trimmed();
    s.model = model_->text().trimmed();
    s.timeoutSeconds = timeout_->value();
    s.gridRows = rows_->value();
    s.gridCols = cols_->value();
    s.view = view_->currentData().toString();
    return s;
}

QString SettingsDialog::apiKey() const { return key_->text().trimmed(); }

bool SettingsDialog::rememberKey() const { return rememberKey_->isChecked(); }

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
    setMoveOnAfterLabelSetting(moveOn_->isChecked());
    setPackagePathsSetting(packagePaths());
    setVlmSettings(vlm());
    setVlmApiKey(apiKey(), rememberKey());
    return language() != initial_;
}

}  // namespace sb
