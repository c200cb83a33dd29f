#include "fleetwindow.h"

#include "fleetdocument.h"
#include "fleetloadchart.h"
#include "fleetmixmodel.h"
#include "fleettablemodel.h"

#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

namespace lpg::ui {

FleetWindow::FleetWindow(QWidget* parent)
    : QMainWindow(parent)
    , doc_(new FleetDocument(this))
    , table_(new FleetTableModel(doc_, this))
    , mix_(new FleetMixModel(doc_, this))
    , chart_(new FleetLoadChart)
    , tableView_(new QTableView)
    , mixView_(new QTableView)
    , status_(new QLabel)
    , progress_(new QProgressBar)
    , cancel_(new QPushButton(tr("Cancel"))) {
    setObjectName(QStringLiteral("FleetWindow"));
    setAttribute(Qt::WA_DeleteOnClose);
    tableView_->setModel(table_);
    tableView_->setObjectName(QStringLiteral("fleetTable"));
    tableView_->setSelectionBehavior(QAbstractItemView::SelectRows);
    tableView_->setSelectionMode(QAbstractItemView::SingleSelection);
    tableView_->verticalHeader()->hide();
    tableView_->setAlternatingRowColors(true);
    tableView_->setWordWrap(false);
    mixView_->setModel(mix_);
    mixView_->setObjectName(QStringLiteral("fleetMix"));
    mixView_->verticalHeader()->hide();
    mixView_->horizontalHeader()->setStretchLastSection(true);
    mixView_->setWordWrap(false);
    auto* mixBox = new QWidget;
    auto* mixLayout = new QVBoxLayout(mixBox);
    mixLayout->setContentsMargins(0, 0, 0, 0);
    auto* mixTitle = new QLabel(tr("Mix of the selected class"));
    mixLayout->addWidget(mixTitle);
    mixLayout->addWidget(mixView_);
    auto* top = new QSplitter(Qt::Horizontal);
    top->addWidget(tableView_);
    top->addWidget(mixBox);
    top->setStretchFactor(0, 3);
    top->setStretchFactor(1, 1);
    top->setSizes({880, 400});
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(top);
    split->addWidget(chart_);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);
    split->setSizes({380, 480});
    setCentralWidget(split);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open Scenario…"), this, &FleetWindow::open)
        ->setShortcut(QKeySequence::Open);
    QAction* saveAction = file->addAction(tr("&Save Scenario"), this, &FleetWindow::save);
    saveAction->setShortcut(QKeySequence::Save);
    file->addAction(tr("Save Scenario &As…"), this, &FleetWindow::saveAs)
        ->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction* annual =
        file->addAction(tr("Export &Annual Table…"), this, &FleetWindow::exportAnnual);
    QAction* hourly =
        file->addAction(tr("Export &Hourly Load Curve…"), this, &FleetWindow::exportHourly);
    hourly->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    file->addSeparator();
    file->addAction(tr("&Close"), this, &QWidget::close)->setShortcut(QKeySequence::Close);
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Whole Year"), chart_, &FleetLoadChart::resetZoom)
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    QToolBar* bar = addToolBar(tr("Fleet"));
    bar->setObjectName(QStringLiteral("fleetToolBar"));
    bar->addAction(saveAction);
    bar->addAction(annual);
    bar->addAction(hourly);
    bar->addSeparator();
    bar->addAction(undo);
    bar->addAction(redo);
    for (QAction* a : {saveAction, annual, hourly})
        a->setEnabled(false);

    statusBar()->addWidget(status_, 1);
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancel_);
    progress_->hide();
    cancel_->hide();
    connect(cancel_, &QPushButton::clicked, doc_, &FleetDocument::cancel);

    connect(doc_, &FleetDocument::progress, this, [this](int done, int total) {
        progress_->setRange(0, total);
        progress_->setValue(done);
    });
    connect(doc_, &FleetDocument::loaded, this, [this, saveAction, annual, hourly] {
        progress_->hide();
        cancel_->hide();
        for (QAction* a : {saveAction, annual, hourly})
            a->setEnabled(true);
        tableView_->resizeColumnsToContents();
        if (table_->rowCount() > 0)
            tableView_->selectRow(0);
        status_->setText(
            tr("%n class(es) computed", "", static_cast<int>(doc_->scenario().classes.size())));
        updateTitle();
    });
    connect(doc_, &FleetDocument::failed, this, [this](const QString& text) {
        progress_->hide();
        cancel_->hide();
        showFailure(text);
    });
    connect(doc_, &FleetDocument::changed, this,
            [this] { chart_->setResult(doc_->result(), doc_->calendar()); });
    connect(tableView_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                mix_->setClassIndex(table_->classAt(current.row()));
                mixView_->resizeColumnsToContents();
            });
    connect(doc_->undoStack(), &QUndoStack::cleanChanged, this, &FleetWindow::updateTitle);
    const auto refused = [this](const QString& why) {
        status_->setText(why);
        QMessageBox::warning(this, tr("Fleet"), why);
    };
    connect(table_, &FleetTableModel::editRefused, this, refused);
    connect(mix_, &FleetMixModel::editRefused, this, refused);
    tableView_->resizeColumnsToContents();
    mixView_->resizeColumnsToContents();
    updateTitle();
    resize(1200, 820);
}

void FleetWindow::openScenario(const QString& path) {
    progress_->setRange(0, 0);
    progress_->show();
    cancel_->show();
    status_->setText(tr("Computing the plans of %1…").arg(QFileInfo(path).fileName()));
    doc_->open(path);
}

void FleetWindow::open() {
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open Fleet Scenario"), QFileInfo(doc_->path()).absolutePath(),
        tr("Fleet scenarios (*.lpg-fleet.json);;JSON files (*.json)"));
    if (!path.isEmpty())
        openScenario(path);
}

bool FleetWindow::save() {
    if (doc_->path().isEmpty())
        return saveAs();
    QString error;
    if (!doc_->save(doc_->path(), error)) {
        QMessageBox::critical(this, tr("Save Scenario"), error);
        return false;
    }
    status_->setText(tr("Saved %1").arg(doc_->path()));
    return true;
}

bool FleetWindow::saveAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save Fleet Scenario"), doc_->path(),
                                                tr("Fleet scenarios (*.lpg-fleet.json)"));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".json")))
        path += QStringLiteral(".lpg-fleet.json");
    QString error;
    if (!doc_->save(path, error)) {
        QMessageBox::critical(this, tr("Save Scenario"), error);
        return false;
    }
    updateTitle();
    return true;
}

void FleetWindow::exportAnnual() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Annual Table"), QString(),
                                                      tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!doc_->exportAnnual(path, error))
        QMessageBox::critical(this, tr("Export Annual Table"), error);
    else
        status_->setText(tr("Wrote %1").arg(path));
}

void FleetWindow::exportHourly() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Hourly Load Curve"),
                                                      QString(), tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!doc_->exportHourly(path, error))
        QMessageBox::critical(this, tr("Export Hourly Load Curve"), error);
    else
        status_->setText(tr("Wrote %1").arg(path));
}

void FleetWindow::updateTitle() {
    const QString name =
        doc_->isLoaded() ? QString::fromStdString(doc_->scenario().name) : tr("no scenario");
    setWindowTitle(tr("Fleet — %1[*]").arg(name));
    setWindowModified(!doc_->undoStack()->isClean());
}

void FleetWindow::showFailure(const QString& text) {
    status_->setText(tr("The scenario could not be computed."));
    QMessageBox box(QMessageBox::Warning, tr("Fleet Scenario"),
                    tr("The scenario could not be computed; nothing was changed."), QMessageBox::Ok,
                    this);
    box.setDetailedText(text);
    box.setInformativeText(text.section(QLatin1Char('\n'), 0, 2));
    box.exec();
}

bool FleetWindow::maybeSave() {
    if (doc_->undoStack()->isClean())
        return true;
    const auto answer = QMessageBox::question(
        this, tr("Fleet Scenario"), tr("The scenario has unsaved changes. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void FleetWindow::closeEvent(QCloseEvent* event) {
    if (maybeSave()) {
        doc_->cancel();
        event->accept();
    } else {
        event->ignore();
    }
}

} // namespace lpg::ui
