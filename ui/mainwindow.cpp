#include "mainwindow.h"

#include "charts/chartpanel.h"
#include "checkpanel.h"
#include "documentfiles.h"
#include "ensemblepanel.h"
#include "fleet/fleetwindow.h"
#include "helpwindows.h"
#include "machineeditor.h"
#include "plandocument.h"
#include "planeditor.h"
#include "plansettingsdialog.h"
#include "plantablemodel.h"
#include "poseview.h"
#include "powertrainpanel.h"
#include "preferences.h"
#include "reportexporter.h"
#include "reportpdf.h"
#include "sankeyview.h"
#include "setsettingscommand.h"
#include "summarypanel.h"
#include "taskparameterspanel.h"
#include "taskselector.h"
#include "units.h"
#include "varianttable.h"

#include "core/messages.h"
#include "io/library.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QUndoView>

#include <algorithm>

namespace lpg::ui {

MainWindow::MainWindow(std::shared_ptr<const PresetCatalog> presets, QWidget* parent)
    : QMainWindow(parent)
    , document_(new PlanDocument(std::move(presets), this))
    , planEditor_(new PlanEditor(document_, this))
    , files_(new DocumentFiles(document_, this))
    , reportExporter_(new ReportExporter(document_, this)) {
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
    connect(files_, &DocumentFiles::statusMessage, statusBar(), &QStatusBar::showMessage);
    connect(reportExporter_, &ReportExporter::statusMessage, statusBar(), &QStatusBar::showMessage);
    connect(planEditor_, &PlanEditor::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 4000); });
    connect(taskSelector_, &TaskSelector::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 6000); });
    connect(taskSelector_, &TaskSelector::taskActivated, this, [this](const QString& name) {
        planEditor_->addTask(name);
        planEditor_->view()->setFocus();
    });
    connect(powertrainPanel_, &PowertrainPanel::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 6000); });
    connect(ensemblePanel_, &EnsemblePanel::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 6000); });
    connect(ensemblePanel_, &EnsemblePanel::ensembleChanged, this, [this] {
        // The ensemble's time bands over the power chart.
        const auto e = ensemblePanel_->ensemble();
        if (!e || e->records.empty()) {
            chartPanel_->setEnsembleBand(std::nullopt);
            return;
        }
        const var::Curve c = var::ensembleBands(*e);
        ChartOverlay::Band band{c.x,
                                c.p5,
                                c.p50,
                                c.p95,
                                e->window_s,
                                tr("Ensemble of %1 variants: P5–P95 and P50 of the total demand "
                                   "(%2-s means)")
                                    .arg(e->records.size())
                                    .arg(QLocale().toString(e->window_s))};
        chartPanel_->setEnsembleBand(std::move(band));
    });
    connect(ensemblePanel_, &EnsemblePanel::openPlanRequested, this,
            [this](const Plan& plan, const QString& name) { files_->openUntitled(plan, name); });
    connect(variantTable_, &VariantTable::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 6000); });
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

    variantTable_ = new VariantTable(document_, this);
    variantDock_ = new QDockWidget(tr("Powertrain Variants"), this);
    variantDock_->setObjectName(QStringLiteral("VariantDock"));
    variantDock_->setWidget(variantTable_);
    addDockWidget(Qt::BottomDockWidgetArea, variantDock_);
    tabifyDockWidget(checkDock_, variantDock_);

    sankeyView_ = new SankeyView(document_, this);
    energyFlowsDock_ = new QDockWidget(tr("Energy Flows"), this);
    energyFlowsDock_->setObjectName(QStringLiteral("EnergyFlowsDock"));
    energyFlowsDock_->setWidget(sankeyView_);
    addDockWidget(Qt::BottomDockWidgetArea, energyFlowsDock_);
    tabifyDockWidget(checkDock_, energyFlowsDock_);
    checkDock_->raise();
    // Raised, the table gets the height for its rows (to at most 30 % of the window).
    connect(variantDock_, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        const int wanted = std::min(variantTable_->comfortableHeight(), height() * 30 / 100);
        if (visible && !variantDock_->isFloating() && variantDock_->height() < wanted)
            resizeDocks({variantDock_}, {wanted}, Qt::Vertical);
    });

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

    powertrainPanel_ = new PowertrainPanel(document_, this);
    powertrainDock_ = new QDockWidget(tr("Powertrain"), this);
    powertrainDock_->setObjectName(QStringLiteral("PowertrainDock"));
    powertrainDock_->setWidget(powertrainPanel_);
    // The full height for its parameters, beside the selector (a fourth tab on the right would
    // be unreadable).
    addDockWidget(Qt::LeftDockWidgetArea, powertrainDock_);
    tabifyDockWidget(taskDock_, powertrainDock_);
    taskDock_->raise();
    // Its parameter labels need more room than the selector's list: raised, it widens its
    // column (to at most 22 % of the window).
    connect(powertrainDock_, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        const int wanted = std::min(300, width() * 22 / 100);
        if (visible && !powertrainDock_->isFloating() && powertrainDock_->width() < wanted)
            resizeDocks({powertrainDock_}, {wanted}, Qt::Horizontal);
    });
    ensemblePanel_ = new EnsemblePanel(document_, this);
    ensembleDock_ = new QDockWidget(tr("Ensemble"), this);
    ensembleDock_->setObjectName(QStringLiteral("EnsembleDock"));
    ensembleDock_->setWidget(ensemblePanel_);
    addDockWidget(Qt::BottomDockWidgetArea, ensembleDock_);
    tabifyDockWidget(checkDock_, ensembleDock_);
    checkDock_->raise();
    machineDock_->raise();
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAction = file->addAction(tr("&New"), files_, &DocumentFiles::newPlan);
    newAction->setShortcut(QKeySequence::New);
    newAction->setToolTip(tr("A new, empty plan on the current machine"));
    file->addAction(tr("&Open…"), files_, &DocumentFiles::open)->setShortcut(QKeySequence::Open);
    QMenu* recent = file->addMenu(tr("Open &Recent"));
    connect(recent, &QMenu::aboutToShow, files_,
            [this, recent] { files_->fillRecentMenu(recent); });
    files_->fillExamplesMenu(file->addMenu(tr("&Examples")));
    file->addSeparator();
    file->addAction(tr("&Save"), files_, &DocumentFiles::save)->setShortcut(QKeySequence::Save);
    file->addAction(tr("Save &As…"), files_, &DocumentFiles::saveAs)
        ->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    file->addAction(tr("&Import Paper Listing…"), files_, &DocumentFiles::importListing);
    QAction* fleet = file->addAction(tr("&Fleet Scenario…"), this, &MainWindow::openFleetScenario);
    fleet->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
    fleet->setToolTip(tr("A region's fleet: annual energy per carrier and the hourly load curve"));
    file->addAction(tr("E&xport CSV Report…"), this, &MainWindow::exportCsvReport)
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    file->addAction(chartPanel_->exportImageAction());
    file->addAction(tr("Export &Report…"), this,
                    [this] {
                        const QString note = ReportPdf::exportInteractively(
                            *document_, chartPanel_, this,
                            QDir(DocumentFiles::startDirectory())
                                .filePath(files_->fileStem() + QStringLiteral(".pdf")));
                        statusBar()->showMessage(note, 6000);
                    })
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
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
    QAction* powertrain = edit->addAction(tr("P&owertrain"), this, [this] {
        powertrainDock_->show();
        powertrainDock_->raise();
        variantDock_->show();
        variantDock_->raise();
    });
    powertrain->setObjectName(QStringLiteral("PowertrainAction"));
    powertrain->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W));
    powertrain->setToolTip(tr("Hydraulic supply, prime mover and the variants to compare"));

    edit->addSeparator();
    edit->addAction(chartPanel_->copyCsvAction());

    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock :
         {taskDock_, machineDock_, taskParametersDock_, powertrainDock_, poseDock_, checkDock_,
          summaryDock_, variantDock_, energyFlowsDock_, ensembleDock_, historyDock_})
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
    charts->addAction(sankeyView_->exportAction());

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
    connect(sankeyView_, &SankeyView::statusMessage, this,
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
        // the pose view sits under them (split first: a tabbed dock cannot be split, so the
        // powertrain leaves the selector's tabs first).
        addDockWidget(Qt::RightDockWidgetArea, powertrainDock_);
        addDockWidget(Qt::LeftDockWidgetArea, poseDock_);
        splitDockWidget(taskDock_, poseDock_, Qt::Vertical);
        addDockWidget(Qt::LeftDockWidgetArea, machineDock_);
        tabifyDockWidget(taskDock_, machineDock_);
        tabifyDockWidget(taskDock_, historyDock_);
        addDockWidget(Qt::LeftDockWidgetArea, taskParametersDock_);
        tabifyDockWidget(poseDock_, taskParametersDock_); // four tabs above would be unreadable
        addDockWidget(Qt::LeftDockWidgetArea, powertrainDock_);
        tabifyDockWidget(poseDock_, powertrainDock_);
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

bool MainWindow::loadFile(const QString& path, QString& error) {
    return files_->loadFile(path, error);
}

bool MainWindow::loadDefaultPlan(QString& error) {
    return files_->loadDefaultPlan(error);
}

bool MainWindow::saveFile(const QString& path, QString& error) {
    return files_->saveFile(path, error);
}

bool MainWindow::importListingFile(const QString& path, const QString& presetId, QString& error) {
    return files_->importListingFile(path, presetId, error);
}

bool MainWindow::exportCsv(const QString& path, bool germanFormat, QString& error) {
    return reportExporter_->exportCsv(path, germanFormat, error);
}

void MainWindow::setProgressDelay(int milliseconds) {
    reportExporter_->setProgressDelay(milliseconds);
}

QString MainWindow::examplePath(const QString& id) {
    return DocumentFiles::examplePath(id);
}

bool MainWindow::startAutosave(const QString& directory, int intervalMs) {
    return files_->startAutosave(directory, intervalMs);
}

Autosave* MainWindow::autosave() const {
    return files_->autosave();
}

bool MainWindow::openFile(const QString& path) {
    return files_->openFile(path);
}

void MainWindow::exportCsvReport() {
    reportExporter_->exportWithDialog(QDir(DocumentFiles::startDirectory())
                                          .filePath(files_->fileStem() + QStringLiteral(".csv")));
}

void MainWindow::about() {
    QMessageBox::about(this, tr("About LPG"), aboutText());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!files_->maybeSave()) {
        event->ignore();
        return;
    }
    saveSettings();
    files_->markCleanExit();
    event->accept();
}

} // namespace lpg::ui

namespace lpg::ui {

void MainWindow::openFleetScenario() {
    const QString dir = QString::fromStdString(io::dataDirectory()) + QStringLiteral("/fleets");
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open Fleet Scenario"), dir,
                                     tr("Fleet scenarios (*.lpg-fleet.json);;JSON files (*.json)"));
    if (path.isEmpty())
        return;
    auto* window = new FleetWindow(this);
    window->setWindowFlag(Qt::Window);
    window->show();
    window->openScenario(path);
}

} // namespace lpg::ui
