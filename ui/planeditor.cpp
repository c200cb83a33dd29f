#include "planeditor.h"

#include "inserttaskscommand.h"
#include "movetaskscommand.h"
#include "plandocument.h"
#include "plantabledelegate.h"
#include "plantablemodel.h"
#include "removetaskscommand.h"
#include "taskclipboard.h"
#include "taskdefaults.h"
#include "units.h"

#include <QAction>
#include <QClipboard>
#include <QGuiApplication>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QMessageBox>
#include <QMimeData>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>

namespace lpg::ui {

namespace {
using Column = PlanTableModel::Column;
}

PlanEditor::PlanEditor(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , model_(new PlanTableModel(document, this))
    , view_(new QTableView(this))
    , toolBar_(new QToolBar(this)) {
    view_->setObjectName(QStringLiteral("planTable"));
    view_->setModel(model_);
    view_->setItemDelegate(new PlanTableDelegate(view_));
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked | QAbstractItemView::AnyKeyPressed);
    view_->setAlternatingRowColors(true);
    view_->setWordWrap(false);
    view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 10);
    view_->horizontalHeader()->setStretchLastSection(true);
    view_->horizontalHeader()->setHighlightSections(false);
    view_->setDragDropMode(QAbstractItemView::DropOnly);
    view_->setAcceptDrops(true);
    view_->setDropIndicatorShown(true);
    view_->setDefaultDropAction(Qt::CopyAction);
    view_->setToolTip(tr("Drop a function from the working-task selector here to add it"));

    auto makeAction = [this](const QString& text, const QKeySequence& key, const QString& tip,
                             auto slot) {
        auto* a = new QAction(text, this);
        a->setShortcut(key);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
        connect(a, &QAction::triggered, this, slot);
        QWidget::addAction(a);
        return a;
    };
    add_ = makeAction(tr("&Add Task"), QKeySequence(Qt::Key_Insert),
                      tr("Add a task after the selection, continuing where the plan is"),
                      &PlanEditor::addTaskLikeCurrent);
    duplicate_ = makeAction(tr("D&uplicate"), QKeySequence(Qt::CTRL | Qt::Key_D),
                            tr("Duplicate the selected tasks"), &PlanEditor::duplicateSelection);
    delete_ = makeAction(tr("&Delete Tasks"), QKeySequence::Delete, tr("Delete the selected tasks"),
                         &PlanEditor::deleteSelection);
    moveUp_ = makeAction(tr("Move &Up"), QKeySequence(Qt::CTRL | Qt::Key_Up),
                         tr("Move the selected tasks up"), [this] { moveSelection(-1); });
    moveDown_ = makeAction(tr("Move Do&wn"), QKeySequence(Qt::CTRL | Qt::Key_Down),
                           tr("Move the selected tasks down"), [this] { moveSelection(+1); });
    copy_ = makeAction(tr("&Copy"), QKeySequence::Copy,
                       tr("Copy the selected tasks (as spreadsheet rows and as JSON)"),
                       &PlanEditor::copySelection);
    cut_ = makeAction(tr("Cu&t"), QKeySequence::Cut, tr("Cut the selected tasks"),
                      &PlanEditor::cutSelection);
    paste_ = makeAction(tr("&Paste"), QKeySequence::Paste,
                        tr("Insert tasks from the clipboard (spreadsheet rows or JSON) after the "
                           "selection"),
                        [this] { paste(); });

    toolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    toolBar_->setIconSize(QSize(16, 16));
    for (QAction* a : {add_, duplicate_, delete_})
        toolBar_->addAction(a);
    toolBar_->addSeparator();
    toolBar_->addAction(moveUp_);
    toolBar_->addAction(moveDown_);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(toolBar_);
    layout->addWidget(view_, 1);

    connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &PlanEditor::updateActions);
    connect(model_, &QAbstractItemModel::rowsInserted, this,
            [this](const QModelIndex&, int first, int last) {
                std::vector<int> rows;
                for (int r = first; r <= last; ++r)
                    rows.push_back(r);
                selectRows(rows);
            });
    connect(model_, &QAbstractItemModel::modelReset, this, [this] {
        fitColumns();
        updateActions();
    });
    connect(document_, &PlanDocument::machineChanged, this, &PlanEditor::fitColumns);
    connect(document_, &PlanDocument::computationChanged, this, &PlanEditor::growColumns);
    connect(model_, &QAbstractItemModel::rowsRemoved, this, &PlanEditor::updateActions);
    fitColumns();
    updateActions();
}

void PlanEditor::fitColumns() {
    view_->resizeColumnsToContents();
    QHeaderView* h = view_->horizontalHeader();
    // Room for the editors and for values that appear later (derived ramps, effective times).
    const int em = view_->fontMetrics().horizontalAdvance(QLatin1Char('M'));
    auto atLeast = [&](Column c, int chars) {
        const int i = PlanTableModel::column(c);
        h->resizeSection(i, std::max(h->sectionSize(i), chars * em));
    };
    atLeast(Column::Task, 8);
    atLeast(Column::Start, 6);
    atLeast(Column::Duration, 5);
    atLeast(Column::From, 4);
    atLeast(Column::To, 4);
    atLeast(Column::VelocityMax, 4);
    atLeast(Column::Ramp, 6);
    atLeast(Column::Load, 5);
    atLeast(Column::EffectiveStart, 5);
    atLeast(Column::EffectiveEnd, 5);
}

void PlanEditor::growColumns() {
    QHeaderView* h = view_->horizontalHeader();
    // The last column stretches; the others grow to fit their cells and header.
    for (int c = 0; c + 1 < model_->columnCount(); ++c) {
        const QAbstractItemView* view = view_; // sizeHintForColumn is public here
        const int wanted = std::max(view->sizeHintForColumn(c), h->sectionSizeHint(c));
        if (wanted > h->sectionSize(c))
            h->resizeSection(c, wanted);
    }
}

std::vector<int> PlanEditor::selectedRows() const {
    std::vector<int> rows;
    for (const QModelIndex& i : view_->selectionModel()->selectedRows())
        rows.push_back(i.row());
    std::sort(rows.begin(), rows.end());
    return rows;
}

std::vector<int> PlanEditor::rowsOrCurrent() const {
    std::vector<int> rows = selectedRows();
    if (rows.empty() && view_->currentIndex().isValid())
        rows.push_back(view_->currentIndex().row());
    return rows;
}

void PlanEditor::selectRows(const std::vector<int>& rows) {
    QItemSelection selection;
    for (int r : rows)
        if (r >= 0 && r < model_->rowCount())
            selection.select(model_->index(r, 0), model_->index(r, model_->columnCount() - 1));
    QItemSelectionModel* sm = view_->selectionModel();
    sm->select(selection, QItemSelectionModel::ClearAndSelect);
    if (!rows.empty() && rows.back() < model_->rowCount()) {
        const QModelIndex current =
            model_->index(rows.back(), PlanTableModel::column(Column::Task));
        sm->setCurrentIndex(current, QItemSelectionModel::NoUpdate);
        view_->scrollTo(current);
    }
    updateActions();
}

int PlanEditor::insertionRow() const {
    const std::vector<int> rows = rowsOrCurrent();
    return rows.empty() ? -1 : rows.back();
}

bool PlanEditor::addTask(const QString& taskName) {
    const Machine* m = document_->machine();
    const TaskKind* kind = m ? m->findTaskKind(taskName.toStdString()) : nullptr;
    if (!kind)
        return false;
    const int after = insertionRow();
    const int row = after < 0 ? document_->taskCount() : after + 1;
    // The defaults continue from where the plan is at the insertion point.
    document_->waitForComputation(2000);
    document_->undoStack()->push(new InsertTasksCommand(document_, row,
                                                        {defaultTask(*document_, *kind, row)},
                                                        tr("Add %1").arg(toQString(kind->label))));
    return true;
}

void PlanEditor::addTaskLikeCurrent() {
    const Machine* m = document_->machine();
    if (!m || m->taskKinds().empty())
        return;
    const int after = insertionRow();
    const TaskKind* kind = after >= 0 ? model_->taskKind(after) : nullptr;
    if (!kind && document_->taskCount() > 0)
        kind = model_->taskKind(document_->taskCount() - 1);
    if (!kind)
        kind = &m->taskKinds().front();
    addTask(toQString(kind->name));
}

void PlanEditor::duplicateSelection() {
    const std::vector<int> rows = rowsOrCurrent();
    if (rows.empty())
        return;
    std::vector<Task> copies;
    for (int r : rows)
        copies.push_back(document_->task(r));
    const int n = static_cast<int>(copies.size());
    document_->undoStack()->push(new InsertTasksCommand(
        document_, rows.back() + 1, std::move(copies), tr("Duplicate %n task(s)", nullptr, n)));
}

void PlanEditor::deleteSelection() {
    const std::vector<int> rows = rowsOrCurrent();
    if (rows.empty())
        return;
    document_->undoStack()->push(new RemoveTasksCommand(document_, rows));
    const int next = std::min(rows.front(), document_->taskCount() - 1);
    if (next >= 0)
        selectRows({next});
}

void PlanEditor::moveSelection(int delta) {
    const std::vector<int> rows = rowsOrCurrent();
    if (!MoveTasksCommand::canMove(rows, delta, document_->taskCount()))
        return;
    auto* command = new MoveTasksCommand(document_, rows, delta);
    const std::vector<int> moved = command->movedRows();
    document_->undoStack()->push(command);
    selectRows(moved);
}

void PlanEditor::copySelection() {
    const std::vector<int> rows = rowsOrCurrent();
    if (rows.empty())
        return;
    std::vector<Task> tasks;
    for (int r : rows)
        tasks.push_back(document_->task(r));
    QGuiApplication::clipboard()->setMimeData(tasksToMimeData(tasks));
    emit statusMessage(tr("Copied %n task(s)", nullptr, static_cast<int>(tasks.size())));
}

void PlanEditor::cutSelection() {
    copySelection();
    deleteSelection();
}

bool PlanEditor::paste() {
    ParsedTasks parsed =
        tasksFromMimeData(QGuiApplication::clipboard()->mimeData(), document_->machine());
    if (!parsed.ok()) {
        QMessageBox::warning(this, tr("Paste Tasks"),
                             tr("The clipboard does not hold tasks LPG can paste:\n\n%1\n\nLPG "
                                "pastes spreadsheet rows with the columns %2, or a JSON list of "
                                "task objects.")
                                 .arg(parsed.errors.mid(0, 10).join(QLatin1Char('\n')),
                                      tsvColumnNames().join(QStringLiteral(", "))));
        return false;
    }
    const int after = insertionRow();
    const int row = after < 0 ? document_->taskCount() : after + 1;
    const int n = static_cast<int>(parsed.tasks.size());
    document_->undoStack()->push(new InsertTasksCommand(document_, row, std::move(parsed.tasks),
                                                        tr("Paste %n task(s)", nullptr, n)));
    emit statusMessage(tr("Pasted %n task(s)", nullptr, n));
    return true;
}

void PlanEditor::updateActions() {
    const std::vector<int> rows = rowsOrCurrent();
    const bool any = !rows.empty();
    duplicate_->setEnabled(any);
    delete_->setEnabled(any);
    copy_->setEnabled(any);
    cut_->setEnabled(any);
    moveUp_->setEnabled(MoveTasksCommand::canMove(rows, -1, document_->taskCount()));
    moveDown_->setEnabled(MoveTasksCommand::canMove(rows, +1, document_->taskCount()));
    add_->setEnabled(document_->machine() != nullptr);
}

} // namespace lpg::ui
