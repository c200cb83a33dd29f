#pragma once

// The plan editor: the task table with its delegates and the actions that work on selected
// rows (add, duplicate, delete, move, copy, cut, paste). Every change is an undo command.

#include <QWidget>

#include <vector>

class QAction;
class QTableView;
class QToolBar;

namespace lpg::ui {

class PlanDocument;
class PlanTableModel;

class PlanEditor : public QWidget {
    Q_OBJECT

public:
    explicit PlanEditor(PlanDocument* document, QWidget* parent = nullptr);

    QTableView* view() const { return view_; }
    PlanTableModel* model() const { return model_; }

    //! Selected rows, ascending.
    std::vector<int> selectedRows() const;
    void selectRows(const std::vector<int>& rows);
    //! Row after which new tasks go: the last selected row (−1 = none: at the end).
    int insertionRow() const;

    //! Adds a task of the machine's function `taskName` after the selection, with defaults.
    //! Returns false if the machine has no such function.
    bool addTask(const QString& taskName);
    void addTaskLikeCurrent();
    void duplicateSelection();
    void deleteSelection();
    void moveSelection(int delta);
    void copySelection();
    void cutSelection();
    //! Inserts the clipboard's tasks (LPG JSON or TSV) after the selection.
    bool paste();

    QAction* addAction() const { return add_; }
    QAction* duplicateAction() const { return duplicate_; }
    QAction* deleteAction() const { return delete_; }
    QAction* moveUpAction() const { return moveUp_; }
    QAction* moveDownAction() const { return moveDown_; }
    QAction* copyAction() const { return copy_; }
    QAction* cutAction() const { return cut_; }
    QAction* pasteAction() const { return paste_; }

    //! Fits the columns to their contents (after a new plan or machine).
    void fitColumns();
    //! Widens columns whose contents grew (computed values arrive after the plan); never
    //! narrows, so the table does not jump while the user edits.
    void growColumns();

signals:
    //! A short note for the status bar ("Pasted 3 tasks").
    void statusMessage(const QString& text);

private:
    void updateActions();
    //! Tasks of the given rows, in order.
    std::vector<int> rowsOrCurrent() const;

    PlanDocument* document_;
    PlanTableModel* model_;
    QTableView* view_;
    QToolBar* toolBar_;
    QAction* add_;
    QAction* duplicate_;
    QAction* delete_;
    QAction* moveUp_;
    QAction* moveDown_;
    QAction* copy_;
    QAction* cut_;
    QAction* paste_;
};

} // namespace lpg::ui
