#pragma once

#include <QWidget>

class QCheckBox;
class QLabel;
class QTreeView;

namespace lpg::ui {

class CheckMessageModel;
class PlanDocument;

//! The plan-check dock: every adjustment, warning and error of the latest computation, with an
//! icon by severity. Clicking a message about a task selects that task in the plan, and a
//! message with a time moves the chart cursor there; double-click (or Enter) also puts the
//! keyboard focus on the plan.
class CheckPanel : public QWidget {
    Q_OBJECT

public:
    explicit CheckPanel(PlanDocument* document, QWidget* parent = nullptr);

    CheckMessageModel* model() const { return model_; }
    QTreeView* view() const { return view_; }

signals:
    //! A message about a task was clicked (focus: double-click or Enter, go to the plan).
    void taskSelected(int task);
    void taskActivated(int task);
    //! A message with a time was clicked [s].
    void timeSelected(double t);

private:
    void updateSummary();

    PlanDocument* document_;
    CheckMessageModel* model_;
    QTreeView* view_;
    QLabel* summary_;
    QCheckBox* showInfo_;
};

} // namespace lpg::ui
