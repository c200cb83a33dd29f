#pragma once

#include <QWidget>

class QCheckBox;
class QLabel;
class QTreeView;

namespace lpg::ui {

class CheckMessageModel;
class PlanDocument;

//! The plan-check dock: every adjustment, warning and error of the latest computation.
//! Double-clicking a message about a task selects that task in the plan.
class CheckPanel : public QWidget {
    Q_OBJECT

public:
    explicit CheckPanel(PlanDocument* document, QWidget* parent = nullptr);

    CheckMessageModel* model() const { return model_; }
    QTreeView* view() const { return view_; }

signals:
    void taskActivated(int task);

private:
    void updateSummary();

    PlanDocument* document_;
    CheckMessageModel* model_;
    QTreeView* view_;
    QLabel* summary_;
    QCheckBox* showInfo_;
};

} // namespace lpg::ui
