#pragma once

// The summary dock, in three tabs: the plan's key figures (cycle time, peak and mean total
// demand, energy per cycle and per operating hour, recoverable energy), the per-actuator table
// and the per-task energy ledger (task × actuator, kJ), both tables sortable. Everything comes from
// the latest computation's Summary, in the units of the summary table (profile/summaryfields.h).

#include <QWidget>

class QLabel;
class QScrollArea;
class QSortFilterProxyModel;
class QTabWidget;
class QTableView;

namespace lpg::ui {

class ActuatorSummaryModel;
class LedgerModel;
class PlanDocument;

class SummaryPanel : public QWidget {
    Q_OBJECT

public:
    explicit SummaryPanel(PlanDocument* document, QWidget* parent = nullptr);

    LedgerModel* ledgerModel() const { return ledger_; }
    QSortFilterProxyModel* ledgerProxy() const { return ledgerProxy_; }
    ActuatorSummaryModel* actuatorModel() const { return actuators_; }
    QTableView* ledgerView() const { return ledgerView_; }
    QTableView* actuatorView() const { return actuatorView_; }
    QTabWidget* tabs() const { return tabs_; }
    //! The key figures as shown ("Cycle time" → "31.1 s" …), for tests.
    QStringList figures() const;

signals:
    //! A ledger row was clicked.
    void taskActivated(int task);

private:
    void refresh();

    PlanDocument* document_;
    LedgerModel* ledger_;
    QSortFilterProxyModel* ledgerProxy_;
    ActuatorSummaryModel* actuators_;
    QSortFilterProxyModel* actuatorProxy_;
    QTabWidget* tabs_;
    QTableView* ledgerView_;
    QTableView* actuatorView_;
    QWidget* overview_;
    QScrollArea* figures_ = nullptr;
    std::vector<std::pair<QLabel*, QLabel*>> figureLabels_;
};

} // namespace lpg::ui
