#pragma once

#include <QWidget>

class QModelIndex;
class QTreeView;

namespace lpg::ui {

class PlanDocument;
class TaskSelectorModel;

//! The working-task selector: pick a machine (double-click/Enter sets the plan's machine,
//! undoably) and add its functions to the plan (double-click, Enter, or drag into the table).
class TaskSelector : public QWidget {
    Q_OBJECT

public:
    explicit TaskSelector(PlanDocument* document, QWidget* parent = nullptr);

    QTreeView* view() const { return view_; }
    TaskSelectorModel* model() const { return model_; }

    //! What double-click/Enter does with a node: use the machine, or add the function.
    void activate(const QModelIndex& index);

signals:
    //! The user wants a task of this function added to the plan (after the selected row).
    void taskActivated(const QString& taskName);
    void statusMessage(const QString& text);

private:
    PlanDocument* document_;
    TaskSelectorModel* model_;
    QTreeView* view_;
};

} // namespace lpg::ui
