#pragma once

// The ensemble dock (variability.md): the plan's operator variability — preset, every setting
// with its unit and range, N and the seed, saved in the plan, each edit one undoable
// SetVariabilityCommand — and Run (off the GUI thread, with progress and Cancel). The results:
// the sortable variant table (a double-click opens that variant as an untitled plan), the
// load-duration curve (the plan's own, and the ensemble's P5–P95 band and P50), the time bands
// of the total demand over the nominal plan's, and histograms of the energy per hour and the
// peak power across the variants; and, for a plan of several cycles, the per-cycle trend of its
// energy and peak power (where the raw trace of a shift is an unreadable band). Nothing here
// computes physics: runEnsemble() and cycleFigures() do.

#include "plan/plan.h"
#include "variability/ensemble.h"

#include <QFutureWatcher>
#include <QTimer>
#include <QWidget>

#include <atomic>
#include <cstdint>
#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSortFilterProxyModel;
class QTabWidget;
class QTableView;

namespace lpg::ui {

class EnsemblePlot;
class EnsembleTableModel;
class PlanDocument;
class QuantitySpinBox;

class EnsemblePanel : public QWidget {
    Q_OBJECT

public:
    explicit EnsemblePanel(PlanDocument* document, QWidget* parent = nullptr);
    ~EnsemblePanel() override;

    //! The settings the form shows (the plan's, resolved over its preset).
    var::Settings settings() const;
    //! Edits one setting as the form does (one undoable command).
    void setSettings(const var::Settings& settings, const QString& text, const QString& key);

    //! Starts the ensemble of the current plan (no-op while one runs).
    void run();
    void cancel();
    bool isRunning() const { return watcher_.isRunning(); }
    //! Blocks (processing events) until the running ensemble has finished (tests).
    bool waitForFinished(int timeoutMs = 60000);
    //! The latest finished ensemble, or null.
    std::shared_ptr<const var::Ensemble> ensemble() const { return ensemble_; }

    // Introspection (tests, screenshots).
    QComboBox* operatorBox() const { return operator_; }
    QPushButton* runButton() const { return run_; }
    QPushButton* cancelButton() const { return cancel_; }
    QProgressBar* progressBar() const { return progress_; }
    QTableView* table() const { return table_; }
    QSortFilterProxyModel* proxy() const { return proxy_; }
    EnsembleTableModel* model() const { return model_; }
    EnsemblePlot* ldcPlot() const { return ldc_; }
    EnsemblePlot* bandPlot() const { return bands_; }
    EnsemblePlot* energyHistogram() const { return energyHistogram_; }
    EnsemblePlot* peakHistogram() const { return peakHistogram_; }
    EnsemblePlot* cycleEnergyPlot() const { return cycleEnergy_; }
    EnsemblePlot* cyclePeakPlot() const { return cyclePeak_; }
    QTabWidget* tabs() const { return tabs_; }
    QString statusText() const;

    //! Modest, as the other bottom docks: the dock must not take the charts' height.
    QSize sizeHint() const override { return {900, 200}; }

signals:
    //! A row was activated: open this plan as an untitled copy.
    void openPlanRequested(const lpg::Plan& plan, const QString& name);
    void statusMessage(const QString& text);
    //! ensemble() changed (a run finished, or the plan was replaced and it was dropped).
    void ensembleChanged();

private:
    struct Job;
    void loadForm();
    void formEdited(const QString& text, const QString& key);
    void finished();
    void showResults();
    void showPlanCurves();
    void openVariant(const QModelIndex& index);

    PlanDocument* document_;
    QComboBox* operator_;
    QuantitySpinBox *median_, *sigma_, *operatorSigma_, *pause_, *cv_, *sigmaDeg_, *sigmaM_;
    QDoubleSpinBox *variants_, *seed_;
    QPushButton *run_, *cancel_;
    QProgressBar* progress_;
    QLabel* status_;
    QTabWidget* tabs_;
    QTableView* table_;
    EnsembleTableModel* model_;
    QSortFilterProxyModel* proxy_;
    EnsemblePlot *ldc_, *bands_, *energyHistogram_, *peakHistogram_, *cycleEnergy_, *cyclePeak_;
    bool loading_ = false;

    std::shared_ptr<Job> job_;
    QFutureWatcher<std::shared_ptr<const var::Ensemble>> watcher_;
    QTimer progressTimer_;
    std::shared_ptr<const var::Ensemble> ensemble_;
    Plan ensemblePlan_; //!< the plan the shown ensemble ran on (to open its variants)
    std::uint64_t ensembleGeneration_ = 0;
};

} // namespace lpg::ui
