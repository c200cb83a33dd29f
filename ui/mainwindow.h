#pragma once

// LPG's main window: the plan editor and under it the charts in the centre; the working-task
// selector, the machine editor, the powertrain, the pose view, the plan check, the summary, the
// powertrain variants, their energy flows and the undo history in docks; the File, Edit, View
// and Help menus.
//
// The files (open, save, import, recent files, examples, the unsaved-changes prompt, autosave)
// are DocumentFiles', the CSV report export is ReportExporter's; the window puts their actions
// into its menus and passes on the calls below (tests make them).

#include "machines/machinejson.h"

#include <QMainWindow>

#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QSplitter;

namespace lpg::ui {

class Autosave;
class ChartPanel;
class CheckPanel;
class DocumentFiles;
class DocumentationWindow;
class MachineEditor;
class PlanDocument;
class PlanEditor;
class PoseView;
class PowertrainPanel;
class ReportExporter;
class SankeyView;
class SummaryPanel;
class TaskParametersPanel;
class TaskSelector;
class VariantTable;
class EnsemblePanel;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(std::shared_ptr<const PresetCatalog> presets, QWidget* parent = nullptr);
    ~MainWindow() override;

    PlanDocument* document() const { return document_; }
    PlanEditor* planEditor() const { return planEditor_; }
    TaskSelector* taskSelector() const { return taskSelector_; }
    MachineEditor* machineEditor() const { return machineEditor_; }
    CheckPanel* checkPanel() const { return checkPanel_; }
    ChartPanel* chartPanel() const { return chartPanel_; }
    PoseView* poseView() const { return poseView_; }
    SummaryPanel* summaryPanel() const { return summaryPanel_; }
    SankeyView* sankeyView() const { return sankeyView_; }
    QDockWidget* energyFlowsDock() const { return energyFlowsDock_; }
    QDockWidget* taskSelectorDock() const { return taskDock_; }
    QDockWidget* machineDock() const { return machineDock_; }
    QDockWidget* checkDock() const { return checkDock_; }
    QDockWidget* poseDock() const { return poseDock_; }
    QDockWidget* summaryDock() const { return summaryDock_; }
    QDockWidget* taskParametersDock() const { return taskParametersDock_; }
    TaskParametersPanel* taskParametersPanel() const { return taskParameters_; }
    PowertrainPanel* powertrainPanel() const { return powertrainPanel_; }
    QDockWidget* powertrainDock() const { return powertrainDock_; }
    VariantTable* variantTable() const { return variantTable_; }
    QDockWidget* variantDock() const { return variantDock_; }
    EnsemblePanel* ensemblePanel() const { return ensemblePanel_; }
    QDockWidget* ensembleDock() const { return ensembleDock_; }

    DocumentFiles* files() const { return files_; }
    ReportExporter* reportExporter() const { return reportExporter_; }

    // --- work without dialogs (false + a message naming the file and the problem) ---------
    //! Reads a plan; on failure the current document stays as it is. An example (a file in
    //! the data directory's examples/) opens as an untitled copy, so Save never overwrites it.
    bool loadFile(const QString& path, QString& error);
    //! The bundled default example (io::defaultExampleId()).
    bool loadDefaultPlan(QString& error);
    bool saveFile(const QString& path, QString& error);
    bool importListingFile(const QString& path, const QString& presetId, QString& error);
    //! The time series to `path`, the summary next to it (summaryPathFor), behind a progress
    //! dialog with Cancel.
    bool exportCsv(const QString& path, bool germanFormat, QString& error);
    //! How long an export runs before its progress dialog appears (tests set 0).
    void setProgressDelay(int milliseconds);

    //! Path of the example plan an id names (its file name without .lpg.json), or "".
    static QString examplePath(const QString& id);

    // --- autosave and recovery (DocumentFiles::startAutosave) -------------------------------
    //! Starts autosaving unsaved changes every `intervalMs` to `directory` (default: the
    //! user's state directory). If the last session did not exit cleanly and left an autosave,
    //! first asks whether to restore it. Returns true if the autosave was restored.
    bool startAutosave(const QString& directory = {}, int intervalMs = 30000);
    //! Null until startAutosave().
    Autosave* autosave() const;
    //! Null until Help → Model Documentation was shown.
    DocumentationWindow* documentationWindow() const { return documentation_; }

public slots:
    //! Opens a file after asking about unsaved changes; shows errors in a dialog.
    bool openFile(const QString& path);
    //! File → Export CSV Report…: asks for the file and the format.
    void exportCsvReport();
    //! File → Fleet Scenario…: asks for a *.lpg-fleet.json and opens it in a fleet window.
    void openFleetScenario();
    void about();
    //! Edit → Plan Settings…: name, Δt, default ramp, cycle repeats, dynamics, initial pose.
    void editPlanSettings();
    //! Help → Model Documentation: docs/model.md from the installed copy.
    void showModelDocumentation();

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void createDocks();
    void createMenus();
    void connectViews();
    //! The pose view follows the mouse over the charts, else the cursor.
    void updatePoseTime();
    void restoreSettings();
    void saveSettings();
    void updateTitle();
    void updateStatus();

    PlanDocument* document_;
    PlanEditor* planEditor_;
    DocumentFiles* files_;
    ReportExporter* reportExporter_;
    TaskSelector* taskSelector_ = nullptr;
    MachineEditor* machineEditor_ = nullptr;
    CheckPanel* checkPanel_ = nullptr;
    ChartPanel* chartPanel_ = nullptr;
    PoseView* poseView_ = nullptr;
    SummaryPanel* summaryPanel_ = nullptr;
    SankeyView* sankeyView_ = nullptr;
    QDockWidget* energyFlowsDock_ = nullptr;
    QSplitter* centralSplitter_ = nullptr;
    QDockWidget* poseDock_ = nullptr;
    QDockWidget* summaryDock_ = nullptr;
    QDockWidget* taskDock_ = nullptr;
    QDockWidget* machineDock_ = nullptr;
    QDockWidget* checkDock_ = nullptr;
    QDockWidget* historyDock_ = nullptr;
    QDockWidget* taskParametersDock_ = nullptr;
    TaskParametersPanel* taskParameters_ = nullptr;
    PowertrainPanel* powertrainPanel_ = nullptr;
    QDockWidget* powertrainDock_ = nullptr;
    VariantTable* variantTable_ = nullptr;
    QDockWidget* variantDock_ = nullptr;
    EnsemblePanel* ensemblePanel_ = nullptr;
    QDockWidget* ensembleDock_ = nullptr;
    QLabel* statusSummary_ = nullptr;
    DocumentationWindow* documentation_ = nullptr;
    bool layoutRestored_ = false; //!< the user's dock layout came from the settings
    bool shown_ = false;
};

} // namespace lpg::ui
