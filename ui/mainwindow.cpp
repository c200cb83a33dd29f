#include "mainwindow.h"

#include "autosave.h"
#include "charts/chartpanel.h"
#include "checkpanel.h"
#include "helpwindows.h"
#include "machineeditor.h"
#include "plandocument.h"
#include "planeditor.h"
#include "plansettingsdialog.h"
#include "plantablemodel.h"
#include "poseview.h"
#include "preferences.h"
#include "reportexport.h"
#include "setsettingscommand.h"
#include "summarypanel.h"
#include "taskparameterspanel.h"
#include "taskselector.h"
#include "units.h"

#include "core/messages.h"
#include "io/library.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>
#include <QUndoView>

#include <algorithm>
#include <atomic>
#include <thread>

namespace lpg::ui {

namespace {

constexpr char kDefaultExample[] = "material_handler_cycle";
constexpr char kPlanSuffix[] = ".lpg.json";

QString planFilter() {
    return MainWindow::tr("LPG plans (*.lpg.json);;JSON files (*.json);;All files (*)");
}

//! "material_handler_cycle" for ".../material_handler_cycle.lpg.json".
QString planStem(const QString& path) {
    QString name = QFileInfo(path).fileName();
    if (name.endsWith(QLatin1StringView(kPlanSuffix)))
        name.chop(static_cast<int>(sizeof(kPlanSuffix)) - 1);
    else if (name.endsWith(QLatin1StringView(".json")))
        name.chop(5);
    return name;
}

bool isExampleFile(const QString& path) {
    const QString dir = QString::fromStdString(io::dataDirectory());
    if (dir.isEmpty())
        return false;
    const QString examples = QFileInfo(dir + QStringLiteral("/examples")).canonicalFilePath();
    return !examples.isEmpty() && QFileInfo(path).canonicalPath() == examples;
}

QString startDirectory() {
    const QString last = preferences::lastDirectory.get();
    return last.isEmpty() || !QFileInfo(last).isDir() ? QDir::homePath() : last;
}

} // namespace

MainWindow::MainWindow(std::shared_ptr<const PresetCatalog> presets, QWidget* parent)
    : QMainWindow(parent)
    , document_(new PlanDocument(std::move(presets), this))
    , planEditor_(new PlanEditor(document_, this)) {
    setObjectName(QStringLiteral("MainWindow"));
    // The plan on top, the charts under it; the splitter keeps the plan visible.
    chartPanel_ = new ChartPanel(document_, this);
    centralSplitter_ = new QSplitter(Qt::Vertical, this);
    centralSplitter_->setObjectName(QStringLiteral("CentralSplitter"));
    centralSplitter_->addWidget(planEditor_);
    centralSplitter_->addWidget(chartPanel_);
    centralSplitter_->setChildrenCollapsible(false);
    centralSplitter_->setStretchFactor(0, 2);
    centralSplitter_->setStretchFactor(1, 3);
    planEditor_->setMinimumHeight(120);
    setCentralWidget(centralSplitter_);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
    // The side docks run the full height; the plan check sits under the plan only.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    createDocks();
    createMenus();
    statusSummary_ = new QLabel(this);
    statusBar()->addPermanentWidget(statusSummary_);

    connect(document_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(document_, &PlanDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(document_, &PlanDocument::computationStarted, this, &MainWindow::updateStatus);
    connect(document_, &PlanDocument::computationChanged, this, &MainWindow::updateStatus);
    connect(planEditor_, &PlanEditor::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 4000); });
    connect(taskSelector_, &TaskSelector::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 6000); });
    connect(taskSelector_, &TaskSelector::taskActivated, this, [this](const QString& name) {
        planEditor_->addTask(name);
        planEditor_->view()->setFocus();
    });
    connect(checkPanel_, &CheckPanel::taskActivated, this, [this](int task) {
        planEditor_->selectRows({task});
        planEditor_->view()->setFocus();
    });
    connectViews();

    resize(1400, 850);
    restoreSettings();
    updateTitle();
    updateStatus();
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
    taskSelector_ = new TaskSelector(document_, this);
    taskDock_ = new QDockWidget(tr("Working Tasks"), this);
    taskDock_->setObjectName(QStringLiteral("TaskSelectorDock"));
    taskDock_->setWidget(taskSelector_);
    addDockWidget(Qt::LeftDockWidgetArea, taskDock_);

    machineEditor_ = new MachineEditor(document_, this);
    machineDock_ = new QDockWidget(tr("Machine"), this);
    machineDock_->setObjectName(QStringLiteral("MachineDock"));
    machineDock_->setWidget(machineEditor_);
    addDockWidget(Qt::RightDockWidgetArea, machineDock_);

    poseView_ = new PoseView(document_, this);
    poseDock_ = new QDockWidget(tr("Pose"), this);
    poseDock_->setObjectName(QStringLiteral("PoseDock"));
    poseDock_->setWidget(poseView_);
    splitDockWidget(machineDock_, poseDock_, Qt::Vertical); // before tabbing the machine dock

    checkPanel_ = new CheckPanel(document_, this);
    checkDock_ = new QDockWidget(tr("Plan Check"), this);
    checkDock_->setObjectName(QStringLiteral("CheckDock"));
    checkDock_->setWidget(checkPanel_);
    addDockWidget(Qt::BottomDockWidgetArea, checkDock_);

    summaryPanel_ = new SummaryPanel(document_, this);
    summaryDock_ = new QDockWidget(tr("Summary"), this);
    summaryDock_->setObjectName(QStringLiteral("SummaryDock"));
    summaryDock_->setWidget(summaryPanel_);
    addDockWidget(Qt::BottomDockWidgetArea, summaryDock_);
    tabifyDockWidget(checkDock_, summaryDock_);
    checkDock_->raise();

    auto* history = new QUndoView(document_->undoStack(), this);
    history->setEmptyLabel(tr("<opened plan>"));
    historyDock_ = new QDockWidget(tr("Undo History"), this);
    historyDock_->setObjectName(QStringLiteral("UndoHistoryDock"));
    historyDock_->setWidget(history);
    addDockWidget(Qt::RightDockWidgetArea, historyDock_);
    tabifyDockWidget(machineDock_, historyDock_);

    taskParameters_ = new TaskParametersPanel(document_, this);
    taskParametersDock_ = new QDockWidget(tr("Task Parameters"), this);
    taskParametersDock_->setObjectName(QStringLiteral("TaskParametersDock"));
    taskParametersDock_->setWidget(taskParameters_);
    addDockWidget(Qt::RightDockWidgetArea, taskParametersDock_);
    tabifyDockWidget(machineDock_, taskParametersDock_);
    machineDock_->raise();
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAction = file->addAction(tr("&New"), this, &MainWindow::newPlan);
    newAction->setShortcut(QKeySequence::New);
    newAction->setToolTip(tr("A new, empty plan on the current machine"));
    file->addAction(tr("&Open…"), this, &MainWindow::open)->setShortcut(QKeySequence::Open);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::updateRecentMenu);
    examplesMenu_ = file->addMenu(tr("&Examples"));
    updateExamplesMenu();
    file->addSeparator();
    file->addAction(tr("&Save"), this, &MainWindow::save)->setShortcut(QKeySequence::Save);
    file->addAction(tr("Save &As…"), this, &MainWindow::saveAs)->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    file->addAction(tr("&Import Paper Listing…"), this, &MainWindow::importListing);
    file->addAction(tr("E&xport CSV Report…"), this, &MainWindow::exportCsvReport)
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    file->addAction(chartPanel_->exportImageAction());
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(planEditor_->cutAction());
    edit->addAction(planEditor_->copyAction());
    edit->addAction(planEditor_->pasteAction());
    edit->addSeparator();
    edit->addAction(planEditor_->addAction());
    edit->addAction(planEditor_->duplicateAction());
    edit->addAction(planEditor_->deleteAction());
    edit->addSeparator();
    edit->addAction(planEditor_->moveUpAction());
    edit->addAction(planEditor_->moveDownAction());
    QAction* selectAll =
        edit->addAction(tr("Select &All Tasks"), planEditor_->view(), &QTableView::selectAll);
    selectAll->setShortcut(QKeySequence::SelectAll);
    selectAll->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    planEditor_->QWidget::addAction(selectAll);
    edit->addSeparator();
    QAction* params = edit->addAction(tr("&Task Parameters"), this, [this] {
        taskParametersDock_->show();
        taskParametersDock_->raise();
        taskParameters_->focusFirstEditor();
    });
    params->setObjectName(QStringLiteral("TaskParametersAction"));
    params->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    params->setToolTip(tr("Surface, grade, implement, soil … of the selected task"));
    QAction* settings = edit->addAction(tr("Plan &Settings…"), this, &MainWindow::editPlanSettings);
    settings->setObjectName(QStringLiteral("PlanSettingsAction"));
    settings->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));

    edit->addSeparator();
    edit->addAction(chartPanel_->copyCsvAction());

    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : {taskDock_, machineDock_, taskParametersDock_, poseDock_, checkDock_,
                              summaryDock_, historyDock_})
        view->addAction(dock->toggleViewAction());
    QMenu* charts = menuBar()->addMenu(tr("&Charts"));
    charts->addAction(chartPanel_->resetZoomAction());
    charts->addAction(chartPanel_->horizontalZoomAction());
    charts->addAction(chartPanel_->accelerationsAction());
    charts->addAction(chartPanel_->clearSecondCursorAction());
    charts->addSeparator();
    charts->addAction(poseView_->playAction());
    charts->addSeparator();
    charts->addAction(chartPanel_->copyCsvAction());
    charts->addAction(chartPanel_->exportImageAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* docs =
        help->addAction(tr("&Model Documentation"), this, &MainWindow::showModelDocumentation);
    docs->setShortcut(QKeySequence::HelpContents);
    docs->setObjectName(QStringLiteral("ModelDocumentationAction"));
    // The language of the next start (a running window keeps its texts).
    QMenu* language = help->addMenu(tr("&Language"));
    language->setObjectName(QStringLiteral("LanguageMenu"));
    auto* languages = new QActionGroup(this);
    const QString current = preferences::language.get();
    const std::pair<QString, QString> choices[] = {
        {QString(), tr("System Default")},
        {QStringLiteral("en"), QStringLiteral("English")},
        {QStringLiteral("de"), QStringLiteral("Deutsch")},
    };
    for (const auto& [code, name] : choices) {
        QAction* a = language->addAction(name);
        a->setCheckable(true);
        a->setChecked(code == current);
        a->setData(code);
        languages->addAction(a);
        connect(a, &QAction::triggered, this, [this, code = code] {
            preferences::language.set(code);
            statusBar()->showMessage(tr("The language changes when LPG is started next."), 6000);
        });
    }
    help->addSeparator();
    help->addAction(tr("&About LPG"), this, &MainWindow::about);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::editPlanSettings() {
    PlanSettingsDialog dialog(document_, this);
    if (dialog.exec() == QDialog::Accepted)
        document_->undoStack()->push(new SetSettingsCommand(document_, dialog.settings()));
}

void MainWindow::showModelDocumentation() {
    if (!documentation_)
        documentation_ = new DocumentationWindow(this);
    QString error;
    if (!documentation_->load(modelDocumentationPath(), error)) {
        QMessageBox::warning(this, tr("Model Documentation"), error);
        return;
    }
    documentation_->show();
    documentation_->raise();
    documentation_->activateWindow();
}

void MainWindow::connectViews() {
    // Plan selection → shaded task windows; a click on a chart → the tasks active then.
    connect(planEditor_->view()->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this] {
                QList<int> rows;
                for (int r : planEditor_->selectedRows())
                    rows << r;
                chartPanel_->setHighlightedTasks(rows);
            });
    // One selected task → its machine-specific parameters.
    auto showTaskParameters = [this] {
        const std::vector<int> rows = planEditor_->selectedRows();
        taskParameters_->setTask(rows.size() == 1 ? rows.front() : -1);
    };
    connect(planEditor_->view()->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            showTaskParameters);
    connect(planEditor_->view()->model(), &QAbstractItemModel::modelReset, this,
            showTaskParameters);
    connect(chartPanel_, &ChartPanel::tasksClicked, this, [this](const QList<int>& tasks) {
        planEditor_->selectRows(std::vector<int>(tasks.begin(), tasks.end()));
    });
    connect(checkPanel_, &CheckPanel::taskSelected, this,
            [this](int task) { planEditor_->selectRows({task}); });
    connect(checkPanel_, &CheckPanel::timeSelected, chartPanel_, &ChartPanel::showTime);
    connect(summaryPanel_, &SummaryPanel::taskActivated, this,
            [this](int task) { planEditor_->selectRows({task}); });
    // The pose view shows the cursor, or the time under the mouse while it is over a chart;
    // its playback and slider move the cursor.
    connect(chartPanel_, &ChartPanel::cursorTimeChanged, this, &MainWindow::updatePoseTime);
    connect(chartPanel_, &ChartPanel::hoverTimeChanged, this, &MainWindow::updatePoseTime);
    connect(chartPanel_, &ChartPanel::hoverLeft, this, &MainWindow::updatePoseTime);
    connect(poseView_, &PoseView::timeChanged, chartPanel_, &ChartPanel::setCursorTime);
    connect(chartPanel_, &ChartPanel::timeRangeChanged, poseView_, &PoseView::setPlayRange);
    connect(chartPanel_, &ChartPanel::updated, this, [this] {
        poseView_->setPlayRange(chartPanel_->viewStart(), chartPanel_->viewEnd());
        updatePoseTime();
    });
    connect(chartPanel_, &ChartPanel::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 6000); });
}

void MainWindow::updatePoseTime() {
    const auto hover = chartPanel_->hoverTime();
    poseView_->setTime(hover && !poseView_->isPlaying() ? *hover : chartPanel_->cursorTime());
}

void MainWindow::restoreSettings() {
    const QByteArray geometry = preferences::mainWindowGeometry.get();
    if (!geometry.isEmpty())
        restoreGeometry(geometry);
    const QByteArray state = preferences::mainWindowState.get();
    layoutRestored_ = !state.isEmpty() && restoreState(state);
    const QByteArray splitter = preferences::centralSplitterState.get();
    if (!splitter.isEmpty())
        centralSplitter_->restoreState(splitter);
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (shown_)
        return;
    shown_ = true;
    if (layoutRestored_)
        return;
    // First run: side docks in proportion to the window, so the plan and the charts keep most
    // of the room on a small screen too.
    const int w = width();
    const int h = height();
    if (w < 1200) {
        // Too narrow for three columns: the machine shares the left side with the selector,
        // the pose view sits under them (split first: a tabbed dock cannot be split).
        addDockWidget(Qt::LeftDockWidgetArea, poseDock_);
        splitDockWidget(taskDock_, poseDock_, Qt::Vertical);
        addDockWidget(Qt::LeftDockWidgetArea, machineDock_);
        tabifyDockWidget(taskDock_, machineDock_);
        tabifyDockWidget(taskDock_, historyDock_);
        addDockWidget(Qt::LeftDockWidgetArea, taskParametersDock_);
        tabifyDockWidget(poseDock_, taskParametersDock_); // four tabs above would be unreadable
        poseDock_->raise();
        taskDock_->raise();
        resizeDocks({taskDock_}, {std::clamp(w * 28 / 100, 240, 320)}, Qt::Horizontal);
        resizeDocks({taskDock_, poseDock_}, {h * 55 / 100, h * 45 / 100}, Qt::Vertical);
    } else {
        resizeDocks({taskDock_, machineDock_},
                    {std::clamp(w * 16 / 100, 200, 260), std::clamp(w * 25 / 100, 300, 380)},
                    Qt::Horizontal);
        resizeDocks({machineDock_, poseDock_}, {h * 56 / 100, h * 44 / 100}, Qt::Vertical);
    }
    resizeDocks({checkDock_}, {std::clamp(h * 11 / 100, 70, 120)}, Qt::Vertical);
    const int central = centralSplitter_->height();
    centralSplitter_->setSizes({central * 34 / 100, central * 66 / 100});
}

void MainWindow::saveSettings() {
    preferences::mainWindowGeometry.set(saveGeometry());
    preferences::mainWindowState.set(saveState());
    preferences::centralSplitterState.set(centralSplitter_->saveState());
}

void MainWindow::updateTitle() {
    setWindowTitle(tr("%1[*] — LPG").arg(document_->displayName()));
    setWindowModified(!document_->undoStack()->isClean());
}

void MainWindow::updateStatus() {
    const auto c = document_->computation();
    if (!c || !document_->isComputationCurrent()) {
        statusSummary_->setText(tr("Computing…"));
        return;
    }
    const Messages& m = c->messages;
    const QString counts = tr("%1 adjusted, %2 warning(s), %3 error(s)")
                               .arg(m.count(Severity::Adjustment))
                               .arg(m.count(Severity::Warning))
                               .arg(m.count(Severity::Error));
    if (!c->ok()) {
        statusSummary_->setText(tr("Not computed: %1").arg(counts));
        return;
    }
    const Schedule& s = c->schedule;
    statusSummary_->setText(tr("Cycle %1 · %2 cycle(s) · %3 samples at %4 · %5")
                                .arg(formatQuantity(s.cycle_time_s, QStringLiteral("s"), 5))
                                .arg(s.cycles)
                                .arg(s.samples)
                                .arg(formatQuantity(s.dt, QStringLiteral("s")), counts));
}

QString MainWindow::messagesText(const Messages& messages, int limit) {
    QStringList lines;
    int shown = 0;
    for (const Message& m : messages.items()) {
        if (m.severity != Severity::Error && m.severity != Severity::Warning)
            continue;
        if (shown++ == limit) {
            lines << tr("… and more");
            break;
        }
        lines << QStringLiteral("• %1").arg(QString::fromStdString(m.text));
    }
    return lines.join(QLatin1Char('\n'));
}

void MainWindow::showError(const QString& title, const QString& text) {
    QMessageBox::warning(this, title, text);
}

QString MainWindow::examplePath(const QString& id) {
    return QString::fromStdString(io::examplePlanPath(id.toStdString()));
}

bool MainWindow::loadFile(const QString& path, QString& error) {
    io::LoadedPlan loaded = io::loadPlanFile(path.toStdString(), document_->presets());
    if (!loaded.ok()) {
        error = tr("Could not open %1:\n\n%2")
                    .arg(QDir::toNativeSeparators(path), messagesText(loaded.messages));
        return false;
    }
    if (isExampleFile(path)) {
        document_->reset(std::move(loaded.plan), {}, tr("%1 (example)").arg(planStem(path)));
    } else {
        document_->reset(std::move(loaded.plan), QFileInfo(path).absoluteFilePath());
        addRecentFile(path);
    }
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

bool MainWindow::loadDefaultPlan(QString& error) {
    const QString path = examplePath(QString::fromLatin1(kDefaultExample));
    if (path.isEmpty()) {
        error = tr("The example plan %1 was not found: LPG's data directory (share/lpg) is "
                   "missing; set LPG_DATA_DIR.")
                    .arg(QString::fromLatin1(kDefaultExample));
        return false;
    }
    return loadFile(path, error);
}

bool MainWindow::saveFile(const QString& path, QString& error) {
    std::string why;
    if (!io::savePlanFile(path.toStdString(), document_->plan(), why)) {
        error = tr("Could not save %1:\n\n%2")
                    .arg(QDir::toNativeSeparators(path), QString::fromStdString(why));
        return false;
    }
    document_->setSaved(QFileInfo(path).absoluteFilePath());
    addRecentFile(path);
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

bool MainWindow::importListingFile(const QString& path, const QString& presetId, QString& error) {
    io::LoadedPlan loaded =
        io::importListingFile(path.toStdString(), presetId.toStdString(), document_->presets());
    if (!loaded.ok()) {
        error = tr("Could not import %1:\n\n%2")
                    .arg(QDir::toNativeSeparators(path), messagesText(loaded.messages));
        return false;
    }
    document_->reset(std::move(loaded.plan), {}, QFileInfo(path).completeBaseName());
    document_->undoStack()->resetClean(); // imported, not yet saved as a plan
    updateTitle();
    return true;
}

bool MainWindow::exportCsv(const QString& path, bool germanFormat, QString& error) {
    ReportOptions options;
    options.timeSeriesPath = path;
    options.summaryPath = summaryPathFor(path);
    options.format = germanFormat ? io::CsvFormat::german() : io::CsvFormat();
    QString why;
    const auto fail = [&] {
        error = tr("Could not export %1:\n\n%2").arg(QDir::toNativeSeparators(path), why);
        return false;
    };
    const auto computation = document_->waitForComputation() ? document_->computation() : nullptr;
    if (!computation || !computation->ok())
        return exportReports(*document_, options, why) || fail(); // says why
    // The files are written on a worker thread; a progress dialog with Cancel appears when that
    // takes more than a moment (an 8-hour plan is about 900 MB of CSV).
    const Plan plan = document_->plan();
    std::atomic<std::size_t> rows{0};
    std::atomic<bool> cancel{false};
    std::atomic<bool> done{false};
    bool written = false;
    std::thread worker([&] {
        written = writeReports(*computation, plan, options, why, [&](std::size_t r, std::size_t) {
            rows = r;
            return !cancel.load();
        });
        done = true;
    });
    const std::size_t total = computation->profile.size;
    QProgressDialog progress(tr("Writing %1 …").arg(QFileInfo(path).fileName()), tr("Cancel"), 0,
                             1000, this);
    progress.setWindowTitle(tr("Export CSV Report"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(progressDelay_);
    progress.setValue(0);
    QEventLoop loop;
    QTimer poll;
    poll.setInterval(30);
    connect(&poll, &QTimer::timeout, &loop, [&] {
        if (progress.wasCanceled())
            cancel = true;
        if (total > 0 && !done)
            progress.setValue(
                static_cast<int>(1000.0 * static_cast<double>(rows) / static_cast<double>(total)));
        if (done)
            loop.quit();
    });
    poll.start();
    loop.exec();
    worker.join();
    progress.reset();
    if (!written)
        return fail();
    statusBar()->showMessage(
        tr("Exported %1 and %2")
            .arg(QDir::toNativeSeparators(path), QDir::toNativeSeparators(options.summaryPath)),
        6000);
    return true;
}

bool MainWindow::maybeSave() {
    if (document_->undoStack()->isClean())
        return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved Changes"),
        tr("The plan %1 has unsaved changes. Save them?").arg(document_->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newPlan() {
    if (!maybeSave())
        return;
    Plan plan;
    plan.name = tr("New plan").toStdString();
    plan.machine = document_->machineRef(); // stay on the machine the user works with
    document_->reset(std::move(plan), {});
}

void MainWindow::open() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open Plan"), startDirectory(), planFilter());
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::openFile(const QString& path) {
    if (!maybeSave())
        return false;
    QString error;
    if (!loadFile(path, error)) {
        showError(tr("Open Plan"), error);
        return false;
    }
    return true;
}

bool MainWindow::save() {
    if (document_->filePath().isEmpty())
        return saveAs();
    QString error;
    if (!saveFile(document_->filePath(), error)) {
        showError(tr("Save Plan"), error);
        return false;
    }
    return true;
}

bool MainWindow::saveAs() {
    QString suggestion = document_->filePath();
    if (suggestion.isEmpty()) {
        QString stem = planStem(document_->displayName());
        stem.remove(tr(" (example)"));
        if (stem.isEmpty() || stem == tr("Untitled"))
            stem = QStringLiteral("plan");
        suggestion = QDir(startDirectory()).filePath(stem + QLatin1StringView(kPlanSuffix));
    }
    QString path = QFileDialog::getSaveFileName(this, tr("Save Plan As"), suggestion, planFilter());
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QLatin1StringView(".json")))
        path += QLatin1StringView(kPlanSuffix);
    QString error;
    if (!saveFile(path, error)) {
        showError(tr("Save Plan"), error);
        return false;
    }
    return true;
}

void MainWindow::importListing() {
    if (!maybeSave())
        return;
    QString dir = startDirectory();
    const QString listings =
        QString::fromStdString(io::dataDirectory()) + QStringLiteral("/listings");
    if (preferences::lastDirectory.get().isEmpty() && QFileInfo(listings).isDir())
        dir = listings;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import Paper Listing"), dir,
        tr("Paper listings (task_list = [...]) (*.txt *.py);;All files (*)"));
    if (path.isEmpty())
        return;
    QStringList items;
    QStringList ids;
    int current = 0;
    for (const std::string& id : document_->presets().ids()) {
        const auto m = document_->presets().find(id);
        if (document_->machineRef().preset == id)
            current = static_cast<int>(ids.size());
        ids << QString::fromStdString(id);
        items << tr("%1 — %2").arg(QString::fromStdString(id), QString::fromStdString(m->name));
    }
    if (ids.isEmpty()) {
        showError(tr("Import Paper Listing"), tr("No machine presets were found."));
        return;
    }
    bool ok = false;
    const QString choice =
        QInputDialog::getItem(this, tr("Import Paper Listing"),
                              tr("The listing gives only the tasks. Machine to run them on:"),
                              items, current, false, &ok);
    if (!ok)
        return;
    QString error;
    if (!importListingFile(path, ids[static_cast<int>(items.indexOf(choice))], error))
        showError(tr("Import Paper Listing"), error);
}

void MainWindow::exportCsvReport() {
    const QString plain = tr("CSV, comma-separated, decimal point (*.csv)");
    const QString german = tr("CSV for German spreadsheets, semicolon, decimal comma (*.csv)");
    QString selected = preferences::germanCsv.get() ? german : plain;
    QString stem = planStem(document_->displayName());
    stem.remove(tr(" (example)"));
    const QString suggestion = QDir(startDirectory()).filePath(stem + QStringLiteral(".csv"));
    QString path = QFileDialog::getSaveFileName(this, tr("Export CSV Report"), suggestion,
                                                plain + QStringLiteral(";;") + german, &selected);
    if (path.isEmpty())
        return;
    if (!path.endsWith(QLatin1StringView(".csv"), Qt::CaseInsensitive))
        path += QStringLiteral(".csv");
    const bool germanFormat = selected == german;
    preferences::germanCsv.set(germanFormat);
    preferences::lastDirectory.set(QFileInfo(path).absolutePath());
    QString error;
    if (!exportCsv(path, germanFormat, error)) {
        showError(tr("Export CSV Report"), error);
        return;
    }
    const auto c = document_->computation();
    statusBar()->showMessage(tr("Wrote %1 (%2 rows)")
                                 .arg(QDir::toNativeSeparators(path))
                                 .arg(c ? static_cast<qulonglong>(c->profile.size) : 0),
                             6000);
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = preferences::recentFiles.get();
    for (const QString& f : files) {
        QAction* a =
            recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); });
        a->setToolTip(QDir::toNativeSeparators(f));
        a->setStatusTip(QDir::toNativeSeparators(f));
    }
    if (files.isEmpty()) {
        recentMenu_->addAction(tr("(no recent plans)"))->setEnabled(false);
        return;
    }
    recentMenu_->addSeparator();
    recentMenu_->addAction(tr("Clear List"), this, [] { preferences::recentFiles.clear(); });
}

void MainWindow::updateExamplesMenu() {
    examplesMenu_->clear();
    for (const std::string& p : io::examplePlanPaths()) {
        const QString path = QString::fromStdString(p);
        const io::LoadedPlan loaded = io::loadPlanFile(p, document_->presets());
        const QString name = loaded.ok() && !loaded.plan.name.empty()
                                 ? QString::fromStdString(loaded.plan.name)
                                 : planStem(path);
        QAction* a = examplesMenu_->addAction(name, this, [this, path] { openFile(path); });
        a->setStatusTip(planStem(path));
        a->setToolTip(planStem(path));
    }
    if (examplesMenu_->isEmpty())
        examplesMenu_->addAction(tr("(no examples found)"))->setEnabled(false);
}

void MainWindow::about() {
    QMessageBox::about(this, tr("About LPG"), aboutText());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveSettings();
    if (autosave_)
        autosave_->markCleanExit();
    event->accept();
}

bool MainWindow::startAutosave(const QString& directory, int intervalMs) {
    delete autosave_;
    autosave_ = new Autosave(document_, directory, this);
    bool restored = false;
    if (autosave_->recoveryAvailable()) {
        const QString file = autosave_->recoveredFilePath();
        const QString name =
            file.isEmpty() ? autosave_->recoveredName() : QDir::toNativeSeparators(file);
        const auto answer = QMessageBox::question(
            this, tr("Restore Unsaved Plan"),
            tr("LPG did not exit cleanly last time. The plan %1 had unsaved changes; they were "
               "autosaved at %2.\n\nRestore them?")
                .arg(name.isEmpty() ? tr("(untitled)") : name, autosave_->recoveredTime()),
            QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes);
        if (answer == QMessageBox::Yes) {
            io::LoadedPlan loaded =
                io::loadPlanFile(autosave_->autosavePath().toStdString(), document_->presets());
            if (loaded.ok()) {
                // The restored plan belongs to its file (Save writes there) but is not saved.
                document_->reset(std::move(loaded.plan), file, autosave_->recoveredName());
                document_->undoStack()->resetClean();
                updateTitle();
                statusBar()->showMessage(tr("Restored the autosaved plan %1").arg(name), 6000);
                restored = true;
            } else {
                QMessageBox::warning(
                    this, tr("Restore Unsaved Plan"),
                    tr("The autosave could not be read:\n\n%1").arg(messagesText(loaded.messages)));
            }
        }
        if (!restored)
            autosave_->discard();
    }
    autosave_->start(intervalMs);
    return restored;
}

} // namespace lpg::ui
