#pragma once

// File → Fleet Scenario…: a window of its own for one *.lpg-fleet.json (fleet.md): the annual
// table (per class, category and total), the selected class's mix of plans and powertrains, and
// the hourly load curve per carrier stacked by category. Counts, hours and shares are editable
// (undoable); the scenario can be saved and both tables exported as CSV.

#include <QMainWindow>

class QLabel;
class QProgressBar;
class QPushButton;
class QTableView;

namespace lpg::ui {

class FleetDocument;
class FleetLoadChart;
class FleetMixModel;
class FleetTableModel;

class FleetWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit FleetWindow(QWidget* parent = nullptr);

    //! Opens `path` (asynchronously; FleetDocument::loaded() or failed() follows).
    void openScenario(const QString& path);

    FleetDocument* document() const { return doc_; }
    FleetTableModel* tableModel() const { return table_; }
    FleetMixModel* mixModel() const { return mix_; }
    FleetLoadChart* chart() const { return chart_; }
    QTableView* tableView() const { return tableView_; }

public slots:
    void open();
    bool save();
    bool saveAs();
    void exportAnnual();
    void exportHourly();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void updateTitle();
    void showFailure(const QString& text);
    bool maybeSave();

    FleetDocument* doc_;
    FleetTableModel* table_;
    FleetMixModel* mix_;
    FleetLoadChart* chart_;
    QTableView* tableView_;
    QTableView* mixView_;
    QLabel* status_;
    QProgressBar* progress_;
    QPushButton* cancel_;
};

} // namespace lpg::ui
