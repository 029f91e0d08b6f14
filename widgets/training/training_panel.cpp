// The Training dock: discovery settings, Start/Cancel, progress bars and the live loss chart.
#include "widgets/training/training_panel.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QScrollArea>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>

#include "core/data/channel_selection.h"
#include "core/data/ground_truth.h"
#include "core/discovery/discovery.h"
#include "widgets/shell/qt_text.h"
#include "widgets/training/discovery_task.h"
#include "widgets/training/loss_chart.h"
#include "widgets/training/training_progress.h"

namespace sb {
namespace {

QSpinBox* spin(QWidget* parent, const char* name, int min, int max, int value) {
    auto* box = new QSpinBox(parent);
    box->setObjectName(QString::fromLatin1(name));
    box->setRange(min, max);
    box->setValue(value);
    box->setGroupSeparatorShown(true);
    return box;
}

}  // namespace

TrainingPanel::TrainingPanel(QWidget* parent)
    : QWidget(parent),
      task_(new DiscoveryTask(this)),
      progress_(new TrainingProgress(this)),
      chart_(new LossChart(this)) {
    setObjectName(QStringLiteral("trainingPanel"));
    connect(task_, &DiscoveryTask::runProgress, this, &TrainingPanel::onRunProgress);
    connect(task_, &DiscoveryTask::runFinished, this, &TrainingPanel::onRunFinished);
    connect(task_, &DiscoveryTask::retrainProgress, progress_, &TrainingProgress::retrainProgress);
    connect(progress_, &TrainingProgress::jobStarted, this, [this](int run, int job) {
        chart_->setRunState(run, LossChart::RunState::Running, job);
    });
    connect(task_, &DiscoveryTask::finished, this, &TrainingPanel::onFinished);
    connect(task_, &DiscoveryTask::clusterProgress, progress_, &TrainingProgress::clusterProgress);
    connect(task_, &DiscoveryTask::clusterSubmitted, this, [this](const QString& job) {
        emit logMessage(LogView::Level::Info,
                        tr("Submitted %n run(s) as Slurm job %1; the tasks' logs go to %2.",
                           nullptr, static_cast<int>(keys_.size()))
                            .arg(job, toQString(dir_ / "logs")));
        showStatus(tr("Slurm job %1 trains the runs; results in %2. Closing the window leaves "
                      "it running: the project watches it again when reopened.")
                       .arg(job, toQString(dir_)));
        emit clusterSubmitted(dir_);
    });
    connect(task_, &DiscoveryTask::message, this,
            [this](const QString& text) { emit logMessage(LogView::Level::Info, text); });

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(createSettings());
    layout->addWidget(createProgress());
    layout->addWidget(chart_, 1);
    setRunning(false);
    showStatus(tr("Load demonstrations, then press Start to discover their skills."));
}

TrainingPanel::~TrainingPanel() = default;

QWidget* TrainingPanel::createSettings() {
    const FoldSettings defaults;
    channels_ = new QListWidget(this);
    channels_->setObjectName(QStringLiteral("trainingChannels"));
    channels_->setToolTip(tr("The channels the models learn from"));
    channels_->setFlow(QListView::LeftToRight);
    channels_->setWrapping(true);
    channels_->setResizeMode(QListView::Adjust);
    channels_->setSpacing(1);
    // Two rows of ticks; more channels scroll.
    channels_->setFixedHeight(2 * (fontMetrics().height() + 8) + 2 * channels_->frameWidth());

    sizes_ = new QLineEdit(QStringLiteral("3,5,10,20"), this);
    sizes_->setObjectName(QStringLiteral("sizesEdit"));
    sizes_->setToolTip(
        tr("Skill-space sizes K to try, separated by commas. Discovery estimates "
           "the number of skills from the runs of all sizes."));
    sizes_->setValidator(new QRegularExpressionValidator(
        QRegularExpression(QStringLiteral(R"(\s*\d*(\s*,\s*\d*)*\s*)")), sizes_));
    connect(sizes_, &QLineEdit::textChanged, this, &TrainingPanel::checkSizes);
    seeds_ = spin(this, "seedsSpin", 1, 1000, defaults.seeds);
    seeds_->setToolTip(tr("Training runs per size, each from a different random start"));
    iterations_ = spin(this, "iterationsSpin", 1, 10'000'000, defaults.train.iterations);
    iterations_->setSingleStep(1000);

    createAdvanced();
    QWidget* cluster = createCluster();

    auto* form = new QFormLayout;
    form->setContentsMargins(0, 0, 0, 0);
    form->addRow(tr("Run on:"), runOn_);
    form->addRow(tr("Channels:"), channels_);
    form->addRow(tr("Sizes (K):"), sizes_);
    form->addRow(tr("Seeds:"), seeds_);
    form->addRow(tr("Iterations:"), iterations_);
    auto* fields = new QWidget(this);
    auto* fieldsLayout = new QVBoxLayout(fields);
    fieldsLayout->setContentsMargins(0, 0, 4, 0);
    fieldsLayout->addLayout(form);
    fieldsLayout->addWidget(cluster);
    fieldsLayout->addWidget(advancedToggle_, 0, Qt::AlignLeft);
    fieldsLayout->addWidget(advanced_);
    fieldsLayout->addStretch(1);
    // The advanced group makes the form taller than a low dock: it scrolls, the buttons stay.
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(fields);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

    auto* box = new QWidget(this);
    box->setObjectName(QStringLiteral("trainingSettings"));
    box->setFixedWidth(330);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(scroll, 1);
    layout->addLayout(createButtons());
    return box;
}

void TrainingPanel::createAdvanced() {
    const FoldSettings defaults;
    advanced_ = new QWidget(this);
    advanced_->setObjectName(QStringLiteral("advancedSettings"));
    jobs_ = spin(advanced_, "jobsSpin", 0, 256, defaults.jobs);
    jobs_->setSpecialValueText(tr("all cores"));
    jobs_->setToolTip(tr("Runs trained side by side, one per worker thread"));
    batch_ = spin(advanced_, "batchSpin", 1, 4096, defaults.train.batch);
    learningRate_ = new QDoubleSpinBox(advanced_);
    learningRate_->setObjectName(QStringLiteral("learningRateSpin"));
    learningRate_->setDecimals(5);
    learningRate_->setRange(0.00001, 1.0);
    learningRate_->setSingleStep(0.0001);
    learningRate_->setValue(defaults.train.learningRate);
    latent_ = spin(advanced_, "latentSpin", 1, 4096, defaults.model.latent);
    firstSeed_ = spin(advanced_, "firstSeedSpin", 0, std::numeric_limits<int>::max(),
                      int(defaults.firstSeed));
    auto* advancedForm = new QFormLayout(advanced_);
    advancedForm->setContentsMargins(12, 0, 0, 0);
    advancedForm->addRow(tr("Jobs:"), jobs_);
    advancedForm->addRow(tr("Batch:"), batch_);
    advancedForm->addRow(tr("Learning rate:"), learningRate_);
    advancedForm->addRow(tr("Latent size:"), latent_);
    advancedForm->addRow(tr("First seed:"), firstSeed_);
    advanced_->hide();

    advancedToggle_ = new QToolButton(this);
    advancedToggle_->setObjectName(QStringLiteral("advancedToggle"));
    advancedToggle_->setText(tr("Advanced"));
    advancedToggle_->setCheckable(true);
    advancedToggle_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    advancedToggle_->setArrowType(Qt::RightArrow);
    advancedToggle_->setAutoRaise(true);
    connect(advancedToggle_, &QToolButton::toggled, this, [this](bool open) {
        advancedToggle_->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
        advanced_->setVisible(open);
    });
}

QWidget* TrainingPanel::createCluster() {
    runOn_ = new QComboBox(this);
    runOn_->setObjectName(QStringLiteral("runOnBox"));
    runOn_->addItems({tr("this computer"), tr("Slurm cluster")});
    runOn_->setToolTip(tr("Train the runs here, or as the tasks of a Slurm job array"));
    cluster_ = new QWidget(this);
    cluster_->setObjectName(QStringLiteral("clusterSettings"));
    auto line = [this](const char* name, const QString& placeholder, const QString& tip) {
        auto* edit = new QLineEdit(cluster_);
        edit->setObjectName(QString::fromLatin1(name));
        edit->setPlaceholderText(placeholder);
        edit->setToolTip(tip);
        return edit;
    };
    partition_ = line("partitionEdit", tr("the cluster's default"), tr("sbatch --partition"));
    arrayParallelism_ = spin(cluster_, "arrayParallelismSpin", 0, 1'000'000, 0);
    arrayParallelism_->setSpecialValueText(tr("no cap"));
    arrayParallelism_->setToolTip(tr("At most this many tasks run at once (--array=…%N)"));
    timeLimit_ = line("timeLimitEdit", tr("the partition's, e.g. 01:00:00"),
                      tr("sbatch --time, per task; a task is warned a minute before it"));
    memory_ = line("memoryEdit", tr("the partition's, e.g. 4G"), tr("sbatch --mem, per task"));
    sbatchArgs_ = line("sbatchArgsEdit", QStringLiteral("--qos=normal --account=lab"),
                       tr("More sbatch options, separated by spaces"));
    sharedFolder_ = line("sharedFolderEdit", tr("the project's discovery folder"),
                         tr("A folder every node of the cluster can read and write: the fold's "
                            "files, the tasks' results and logs go there"));
    auto* browse = new QToolButton(cluster_);
    browse->setText(QStringLiteral("…"));
    browse->setToolTip(tr("Choose the shared folder"));
    connect(browse, &QToolButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Shared folder"),
                                                              sharedFolder_->text());
        if (!dir.isEmpty()) sharedFolder_->setText(dir);
    });
    auto* folderRow = new QHBoxLayout;
    folderRow->setSpacing(2);
    folderRow->addWidget(sharedFolder_, 1);
    folderRow->addWidget(browse);

    auto* form = new QFormLayout(cluster_);
    form->setContentsMargins(12, 0, 0, 4);
    form->addRow(tr("Partition:"), partition_);
    form->addRow(tr("Tasks at once:"), arrayParallelism_);
    form->addRow(tr("Time limit:"), timeLimit_);
    form->addRow(tr("Memory:"), memory_);
    form->addRow(tr("sbatch options:"), sbatchArgs_);
    form->addRow(tr("Shared folder:"), folderRow);
    cluster_->hide();
    connect(runOn_, &QComboBox::currentIndexChanged, this, [this] {
        cluster_->setVisible(onCluster());
        setRunning(isRunning());
    });
    return cluster_;
}

bool TrainingPanel::onCluster() const { return runOn_->currentIndex() == 1; }

SlurmOptions TrainingPanel::slurmOptions() const {
    SlurmOptions o;
    o.partition = partition_->text().trimmed().toStdString();
    o.arrayParallelism = arrayParallelism_->value();
    o.timeLimit = timeLimit_->text().trimmed().toStdString();
    o.memory = memory_->text().trimmed().toStdString();
    for (const QString& arg : sbatchArgs_->text().split(QLatin1Char(' '), Qt::SkipEmptyParts))
        o.sbatchArgs.push_back(arg.toStdString());
    return o;
}

bool TrainingPanel::prepareCluster(DiscoveryRequest& request, QString& error) const {
    const SlurmOptions options = slurmOptions();
    if (const std::string e = validateSlurmOptions(options); !e.empty()) {
        error = tr("Slurm: %1.").arg(toQString(e));
        return false;
    }
    const std::filesystem::path cli =
        !clusterProgram_.empty()
            ? clusterProgram_
            : toPath(QCoreApplication::applicationDirPath()) / "skillbench-cli";
    if (!std::filesystem::exists(cli)) {
        error = tr("The cluster's tasks run skillbench-cli, which is not at %1.").arg(toQString(cli));
        return false;
    }
    request.cluster = ClusterRequest{options, cli};
    return true;
}

QLayout* TrainingPanel::createButtons() {
    start_ = new QPushButton(tr("Start"), this);
    start_->setObjectName(QStringLiteral("startDiscoveryButton"));
    start_->setDefault(true);
    start_->setToolTip(tr("Train the runs and select the model that found the skills"));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName(QStringLiteral("cancelDiscoveryButton"));
    cancel_->setToolTip(tr("Stop; finished runs are kept, and Start continues from them"));
    connect(start_, &QPushButton::clicked, this, &TrainingPanel::start);
    connect(cancel_, &QPushButton::clicked, this, &TrainingPanel::cancel);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(start_);
    buttons->addWidget(cancel_);
    buttons->addStretch(1);
    return buttons;
}

QWidget* TrainingPanel::createProgress() {
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("trainingStatus"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    status_->setAlignment(Qt::AlignLeft | Qt::AlignTop);

    auto* box = new QWidget(this);
    box->setFixedWidth(300);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(4, 0, 4, 0);
    layout->addWidget(progress_);
    layout->addSpacing(4);
    layout->addWidget(status_, 1);
    return box;
}

void TrainingPanel::setDataset(std::shared_ptr<const Dataset> dataset) {
    dataset_ = std::move(dataset);
    fillChannels();
    setRunning(isRunning());
    if (!isRunning()) {
        const QString warning = sizesWarning(foldSettings(nullptr));
        showStatus(dataset_
                       ? tr("Press Start to discover the skills in the %n demonstration(s).",
                            nullptr, static_cast<int>(dataset_->demos.size())) +
                             (warning.isEmpty() ? QString() : QLatin1Char(' ') + warning)
                       : tr("Load demonstrations, then press Start to discover their skills."));
    }
}

void TrainingPanel::fillChannels() {
    channels_->clear();
    if (!dataset_) return;
    for (const std::string& name : dataset_->channels) {
        auto* item = new QListWidgetItem(toQString(name), channels_);
        item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
        item->setCheckState(Qt::Checked);
    }
}

std::vector<std::string> TrainingPanel::checkedChannels() const {
    std::vector<std::string> names;
    for (int i = 0; i < channels_->count(); ++i) {
        if (channels_->item(i)->checkState() == Qt::Checked)
            names.push_back(channels_->item(i)->text().toStdString());
    }
    return names;
}

FoldSettings TrainingPanel::foldSettings(QString* error) const {
    FoldSettings settings;
    settings.sizes.clear();
    for (const QString& part : sizes_->text().split(QLatin1Char(','))) {
        bool ok = false;
        const int size = part.trimmed().toInt(&ok);
        if (!ok || size < 1) {
            if (error) {
                *error =
                    part.trimmed().isEmpty()
                        ? tr("Sizes: give whole numbers separated by commas, e.g. 3,5,10,20.")
                        : tr("Sizes: '%1' is not a positive whole number.").arg(part.trimmed());
            }
            return settings;
        }
        settings.sizes.push_back(size);
    }
    settings.seeds = seeds_->value();
    settings.firstSeed = static_cast<std::uint64_t>(firstSeed_->value());
    settings.jobs = jobs_->value();
    settings.train.iterations = iterations_->value();
    settings.train.batch = batch_->value();
    settings.train.learningRate = learningRate_->value();
    settings.model.latent = latent_->value();
    if (error) error->clear();
    return settings;
}

bool TrainingPanel::isRunning() const { return task_->isRunning(); }

int TrainingPanel::finishedRuns() const { return progress_->finishedRuns(); }

QProgressBar* TrainingPanel::overallBar() const { return progress_->overallBar(); }

const std::vector<QProgressBar*>& TrainingPanel::jobBars() const { return progress_->jobBars(); }

QString TrainingPanel::statusText() const { return status_->text(); }

void TrainingPanel::showStatus(const QString& text, bool error) {
    status_->setText(text);
    status_->setStyleSheet(error ? QStringLiteral("color: #c62828;") : QString());
}

void TrainingPanel::checkSizes() {
    QString error;
    const FoldSettings settings = foldSettings(&error);
    setRunning(isRunning());  // Start only with usable sizes
    if (!error.isEmpty()) {
        showStatus(error, true);
    } else if (!isRunning()) {
        showStatus(sizesWarning(settings));
    }
}

QString TrainingPanel::sizesWarning(const FoldSettings& settings) const {
    if (!dataset_ || settings.sizes.empty()) return {};
    const int demos = static_cast<int>(dataset_->demos.size());
    const int largest = *std::max_element(settings.sizes.begin(), settings.sizes.end());
    if (largest <= demos) return {};
    // Allowed (a size is an upper bound), but worth a word before minutes of training.
    return tr("K = %1 is more than the %n demonstration(s): at most %n skill(s) can be found, "
              "and the other codes stay unused.",
              nullptr, demos)
        .arg(largest);
}

void TrainingPanel::setRunning(bool running) {
    for (QWidget* field :
         std::initializer_list<QWidget*>{runOn_, cluster_, channels_, sizes_, seeds_, iterations_,
                                         batch_, learningRate_, latent_, firstSeed_})
        field->setEnabled(!running);
    jobs_->setEnabled(!running && !onCluster());  // the cluster decides where tasks run
    QString error;
    foldSettings(&error);
    start_->setEnabled(!running && dataset_ && error.isEmpty());
    cancel_->setEnabled(running);
}

std::optional<GroundTruth> TrainingPanel::groundTruth() {
    if (truth_.empty()) return std::nullopt;
    try {
        return loadGroundTruth(truth_);
    } catch (const std::exception& e) {
        emit logMessage(LogView::Level::Warning,
                        tr("No clustering metrics: %1").arg(toQString(std::string(e.what()))));
        return std::nullopt;
    }
}

bool TrainingPanel::start() {
    if (isRunning() || !dataset_) return false;
    QString error;
    const FoldSettings settings = foldSettings(&error);
    const std::vector<std::string> channels = checkedChannels();
    if (error.isEmpty() && channels.empty()) error = tr("Tick at least one channel.");
    if (error.isEmpty()) {
        const std::string e = validateFoldSettings(settings, int(dataset_->demos.size()));
        if (!e.empty()) error = tr("Settings: %1.").arg(toQString(e));
    }
    DiscoveryRequest request;
    if (error.isEmpty() && onCluster()) prepareCluster(request, error);
    if (!error.isEmpty()) {
        showStatus(error, true);
        return false;
    }
    request.dataset = channels == dataset_->channels
                          ? dataset_
                          : std::make_shared<const Dataset>(selectChannels(*dataset_, channels));
    request.settings = settings;
    request.truth = groundTruth();
    const QString shared = sharedFolder_->text().trimmed();
    const std::filesystem::path base = onCluster() && !shared.isEmpty() ? toPath(shared)
                                       : !dir_.empty()                  ? dir_
                                       : folderFn_                      ? folderFn_()
                                                                        : dir_;
    if (base.empty()) {
        showStatus(tr("There is no folder to write the discovery to."), true);
        return false;
    }
    const DiscoveryFolder folder = onCluster()
                                       ? chooseClusterFolder(base, *request.dataset, settings)
                                       : chooseDiscoveryFolder(base, *request.dataset, settings);
    request.dir = folder.dir;
    request.resume = folder.resume;
    for (const std::string& why : folder.skipped)
        emit logMessage(LogView::Level::Info, tr("Not continued: %1.").arg(toQString(why)));
    begin(std::move(request), folder);
    return true;
}

bool TrainingPanel::watchCluster(const std::filesystem::path& dir) {
    if (isRunning() || !dataset_) return false;
    DiscoveryRequest request;
    try {
        const FoldSpec spec = loadFoldSpec(dir);
        const SlurmFold fold = loadSlurmFold(dir);
        request.dataset = std::make_shared<const Dataset>(selectChannels(*dataset_, spec.channels));
        checkFoldData(spec, *request.dataset, dir);
        showSettings(spec.settings, spec.channels);
        runOn_->setCurrentIndex(1);
        partition_->setText(toQString(fold.options.partition));
        arrayParallelism_->setValue(fold.options.arrayParallelism);
        timeLimit_->setText(toQString(fold.options.timeLimit));
        memory_->setText(toQString(fold.options.memory));
        QStringList args;
        for (const std::string& a : fold.options.sbatchArgs) args << toQString(a);
        sbatchArgs_->setText(args.join(QLatin1Char(' ')));
        sharedFolder_->setText(toQString(dir));
        request.settings = spec.settings;
        request.cluster = ClusterRequest{fold.options, {}};
    } catch (const std::exception& e) {
        showStatus(tr("The cluster fold in %1 is not watched: %2")
                       .arg(toQString(dir), toQString(std::string(e.what()))),
                   true);
        return false;
    }
    request.truth = groundTruth();
    request.dir = dir;
    request.resume = true;
    const int runs = int(foldRuns(request.settings).size());
    begin(std::move(request), DiscoveryFolder{dir, true, FoldFolder{dir}.resultsOnDisk(runs), {}});
    return true;
}

void TrainingPanel::begin(DiscoveryRequest request, const DiscoveryFolder& folder) {
    dir_ = folder.dir;
    const FoldSettings& settings = request.settings;
    keys_ = foldRuns(settings);
    const int runs = static_cast<int>(keys_.size());
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const bool cluster = request.cluster.has_value();
    clusterRun_ = cluster;
    progress_->begin(keys_, settings.train.iterations, folder.finishedRuns,
                     cluster ? 0 : settings.jobs > 0 ? settings.jobs : cores);
    chart_->reset(runs, settings.train.iterations);
    const QString where = toQString(dir_);
    QString text;
    if (cluster && folder.resume)
        text = tr("Watching the cluster fold in %1: %2 of %3 runs are done.")
                   .arg(where)
                   .arg(folder.finishedRuns)
                   .arg(runs);
    else if (cluster)
        text = tr("Submitting %n run(s) to Slurm; the fold's files go to %1.", nullptr, runs)
                   .arg(where);
    else if (folder.resume)
        text = tr("Continuing the discovery in %1: %2 of %3 runs are done.")
                   .arg(where)
                   .arg(folder.finishedRuns)
                   .arg(runs);
    else
        text = tr("Discovering skills: %n run(s), results in %1.", nullptr, runs).arg(where);
    emit logMessage(LogView::Level::Info, text);
    showStatus(cluster ? text : tr("Training in %1").arg(where));
    cancel_->setToolTip(cluster ? tr("Stop watching; the cluster's jobs keep running")
                                : tr("Stop; finished runs are kept, and Start continues from them"));
    task_->start(std::move(request));
    setRunning(true);
}

void TrainingPanel::onRunProgress(int run, const TrainProgress& progress) {
    progress_->runProgress(run, progress);
    // The VQ term is not trained in the warm-up: a flat zero there would only squash the axis.
    chart_->addPoint(run, progress.iteration, progress.loss.total,
                     progress.warmup ? std::nan("") : progress.loss.vq);
}

void TrainingPanel::onRunFinished(int run, const RunResult& result) {
    progress_->runFinished(run);
    if (result.failed()) {
        chart_->setRunState(run, LossChart::RunState::Failed);
        emit logMessage(LogView::Level::Warning,
                        tr("Run K = %1, seed %2 failed and takes no part in the selection: %3")
                            .arg(result.size)
                            .arg(result.seed)
                            .arg(toQString(result.failure)));
        return;
    }
    if (chart_->pointCount(run, LossChart::Kind::Total) == 0)  // trained elsewhere (a cluster)
        for (const LossPoint& p : result.curve) chart_->addPoint(run, p.iteration, p.total, p.vq);
    chart_->setRunState(run, LossChart::RunState::Finished);
    emit logMessage(LogView::Level::Info,
                    tr("Run K = %1, seed %2: total loss %3, %4 of %1 codes used (%5 s).")
                        .arg(result.size)
                        .arg(result.seed)
                        .arg(result.loss.total, 0, 'f', 3)
                        .arg(result.codesUsed)
                        .arg(result.seconds, 0, 'f', 1));
}

void TrainingPanel::cancel() {
    if (!isRunning()) return;
    task_->requestStop();
    cancel_->setEnabled(false);
    showStatus(tr("Stopping …"));
}

QString TrainingPanel::stoppedText(int finished) const {
    return tr("Stopped: %1 of %2 runs finished, kept in %3. Start continues from them.")
        .arg(finished)
        .arg(keys_.size())
        .arg(toQString(dir_));
}

void TrainingPanel::stopAndWait() {
    if (!isRunning()) return;
    task_->stopAndWait();
    setRunning(false);
    progress_->end(tr("Stopped"), false);
    showStatus(clusterRun_ ? tr("Stopped watching the cluster fold in %1; its jobs keep running. "
                                "Start, or reopening the project, watches it again.")
                                 .arg(toQString(dir_))
                           : stoppedText(progress_->finishedRuns()));
}

void TrainingPanel::onFinished(const DiscoveryOutcome& outcome) {
    setRunning(false);
    const QString where = toQString(outcome.dir);
    if (!outcome.error.isEmpty()) {
        progress_->end(tr("Failed"), false);
        showStatus(tr("Discovery failed: %1").arg(outcome.error), true);
        emit logMessage(LogView::Level::Error, tr("Discovery failed: %1").arg(outcome.error));
    } else if (outcome.stopped) {
        const int runs = static_cast<int>(outcome.report.runs.size());
        progress_->end(tr("Stopped"), false);
        const QString text =
            outcome.jobs.isEmpty()
                ? stoppedText(runs)
                : tr("Stopped watching the cluster fold in %1; its jobs keep running (scancel %2 "
                     "cancels them). Start, or reopening the project, watches it again.")
                      .arg(where, outcome.jobs);
        showStatus(text);
        emit logMessage(LogView::Level::Info, text);
    } else {
        markSelected(outcome.report);
        progress_->end(
            tr("Done in %1").arg(TrainingProgress::clockText(progress_->elapsedSeconds())), true);
        const QString text = tr("Found %n skill(s); results in %1.", nullptr,
                                static_cast<int>(outcome.report.skills.size()))
                                 .arg(where);
        showStatus(text);
        emit logMessage(LogView::Level::Info, text);
    }
    emit discoveryFinished(outcome);
}

void TrainingPanel::markSelected(const DiscoveryReport& report) {
    const Selection& selection = report.selection;
    if (selection.run < 0 || selection.run >= static_cast<int>(report.runs.size())) return;
    const RunResult& chosen = report.runs[static_cast<std::size_t>(selection.run)];
    const auto key = std::find(keys_.begin(), keys_.end(), RunKey{chosen.size, chosen.seed});
    if (key != keys_.end())
        chart_->setRunState(static_cast<int>(key - keys_.begin()), LossChart::RunState::Selected);
}

void TrainingPanel::showReport(const DiscoveryReport& report, const std::filesystem::path& dir) {
    if (isRunning()) return;
    showSettings(report.settings, report.channels);
    keys_ = foldRuns(report.settings);
    chart_->reset(static_cast<int>(keys_.size()), report.settings.train.iterations);
    for (const RunResult& r : report.runs) {
        const auto key = std::find(keys_.begin(), keys_.end(), RunKey{r.size, r.seed});
        if (key == keys_.end()) continue;
        const int run = static_cast<int>(key - keys_.begin());
        for (const LossPoint& p : r.curve) chart_->addPoint(run, p.iteration, p.total, p.vq);
        chart_->setRunState(run, LossChart::RunState::Finished);
    }
    markSelected(report);
    const int runs = static_cast<int>(report.runs.size());
    const int total = static_cast<int>(keys_.size());
    const bool complete = runs >= total && !report.skills.empty();
    progress_->end(tr("%1 of %2 runs on disk").arg(runs).arg(total), complete);
    const QString where = toQString(dir);
    if (!complete) {
        showStatus(tr("Saved discovery in %1: %2 of %3 runs finished. Start continues from them.")
                       .arg(where)
                       .arg(runs)
                       .arg(total));
        return;
    }
    showStatus(tr("Saved discovery: %n skill(s) found with K = %1 over %2 runs; results in %3.",
                  nullptr, static_cast<int>(report.skills.size()))
                   .arg(report.count.size)
                   .arg(runs)
                   .arg(where));
}

// The fields as the saved discovery was run, so Start with them continues it.
void TrainingPanel::showSettings(const FoldSettings& s, const std::vector<std::string>& channels) {
    QStringList sizes;
    for (int size : s.sizes) sizes << QString::number(size);
    sizes_->setText(sizes.join(QLatin1Char(',')));
    seeds_->setValue(s.seeds);
    firstSeed_->setValue(static_cast<int>(s.firstSeed));
    iterations_->setValue(s.train.iterations);
    batch_->setValue(s.train.batch);
    learningRate_->setValue(s.train.learningRate);
    latent_->setValue(s.model.latent);
    for (int i = 0; i < channels_->count(); ++i) {
        const std::string name = channels_->item(i)->text().toStdString();
        const bool used = std::find(channels.begin(), channels.end(), name) != channels.end();
        channels_->item(i)->setCheckState(used ? Qt::Checked : Qt::Unchecked);
    }
}

}  // namespace sb
