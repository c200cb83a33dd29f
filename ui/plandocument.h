#pragma once

// The one document of the application: the plan (with its machine), the undo stack and the
// latest computed profile. Everything else — table models, the machine editor, the check
// panel and the charts — reads from here and listens to the typed change signals; none keeps a
// copy of the plan.
//
// The primitive mutators (setTask, insertTasks, …) are meant for the undo commands: user edits
// go through a QUndoCommand pushed on undoStack(), never through these directly.

#include "machines/machinejson.h"
#include "plan/plan.h"
#include "powertrain/powertrainjson.h"
#include "profile/compute.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QUndoStack>

#include <cstdint>
#include <memory>
#include <vector>

namespace lpg::ui {

class PlanDocument : public QObject {
    Q_OBJECT

public:
    explicit PlanDocument(std::shared_ptr<const PresetCatalog> presets, QObject* parent = nullptr);
    ~PlanDocument() override;

    const Plan& plan() const { return plan_; }
    const MachineRef& machineRef() const { return plan_.machine; }
    //! The machine the plan runs on; may be null for a plan whose machine failed to resolve.
    const Machine* machine() const { return plan_.machine.machine.get(); }
    const PresetCatalog& presets() const { return *presets_; }
    //! The machine types' powertrain defaults (resources/powertrains), loaded once.
    const pt::PowertrainDefaults& powertrainDefaults() const { return *powertrainDefaults_; }
    std::shared_ptr<const PresetCatalog> presetCatalog() const { return presets_; }
    QUndoStack* undoStack() { return &undoStack_; }
    int taskCount() const { return static_cast<int>(plan_.tasks.size()); }
    const Task& task(int index) const { return plan_.tasks.at(static_cast<std::size_t>(index)); }

    // --- file -------------------------------------------------------------------------------
    //! Path the plan is saved to; empty for a new plan, an import or an example (templates).
    const QString& filePath() const { return filePath_; }
    //! Name for the title bar: the file name, else the given display name.
    QString displayName() const;
    //! Replaces the whole plan (open, new, import). Not undoable: clears the undo stack.
    void reset(Plan plan, const QString& filePath, const QString& displayName = {});
    //! Records that the plan now lives in `path` (after Save As) and marks it clean.
    void setSaved(const QString& path);

    // --- computation ------------------------------------------------------------------------
    //! The latest finished computation (of this or an earlier state of the plan), or null.
    std::shared_ptr<const Computation> computation() const { return computation_; }
    //! True when computation() belongs to the current plan.
    bool isComputationCurrent() const { return computedGeneration_ == generation_; }
    //! Counts the changes of the plan (every edit, undo, redo and reset increments it).
    std::uint64_t generation() const { return generation_; }
    bool isComputing() const { return watcher_.isRunning() || recomputeTimer_.isActive(); }
    //! Blocks (processing events) until the computation of the current plan has arrived.
    //! Returns false on timeout. Meant for tests and for exports.
    bool waitForComputation(int timeoutMs = 30000);
    //! Options every computation uses.
    ComputeOptions computeOptions() const;

    // --- primitive mutators (for the undo commands) ----------------------------------------
    void setTask(int index, Task task);
    void insertTasks(int index, std::vector<Task> tasks);
    std::vector<Task> removeTasks(int index, int count);
    void moveTask(int from, int to);
    void setMachineRef(MachineRef ref);
    //! Name, Δt, default ramp, cycle repeats, dynamics and initial pose (the task list and the
    //! machine stay).
    void setSettings(const PlanSettings& settings);
    //! The plan's "powertrain" and "compare" objects together, as written to the plan file (null
    //! when absent; powertrain.md §6.1).
    void setPowertrain(json::Value powertrain, json::Value compare);
    //! The plan's "variability" object (variability.md §1; null when absent). The nominal
    //! computation does not depend on it: nothing is recomputed.
    void setVariability(json::Value variability);

signals:
    void planAboutToBeReset();
    void planReset();
    void taskChanged(int index);
    void tasksAboutToBeInserted(int first, int last);
    void tasksInserted(int first, int last);
    void tasksAboutToBeRemoved(int first, int last);
    void tasksRemoved(int first, int last);
    void taskAboutToBeMoved(int from, int to);
    void taskMoved(int from, int to);
    //! The machine (parameters or type) changed; the task list did not.
    void machineChanged();
    //! The plan's settings (name, Δt, default ramp, cycle repeats, dynamics, initial pose).
    void settingsChanged();
    //! The plan's powertrain or its variants to compare ("powertrain", "compare").
    void powertrainChanged();
    //! The plan's "variability" settings (the ensemble panel's).
    void variabilityChanged();
    void filePathChanged();
    //! A new computation started (the shown results are about to become stale).
    void computationStarted();
    //! computation() now holds the result for the current plan.
    void computationChanged();

private:
    struct Result {
        std::uint64_t generation = 0;
        std::shared_ptr<const Computation> computation;
    };

    void planChanged();
    void startComputation();
    void computationFinished();

    std::shared_ptr<const PresetCatalog> presets_;
    std::shared_ptr<const pt::PowertrainDefaults> powertrainDefaults_;
    Plan plan_;
    QString filePath_;
    QString displayName_;
    QUndoStack undoStack_;

    std::uint64_t generation_ = 1; //!< incremented by every change of the plan
    std::uint64_t computedGeneration_ = 0;
    std::shared_ptr<const Computation> computation_;
    //! The computation before computation_ (or a dropped stale one): once nobody else holds
    //! it, the next computation reuses its column memory (ComputeOptions::recycle) — fresh
    //! pages for a 1-hour profile (130 MB) cost far more than the computation itself.
    std::shared_ptr<const Computation> spare_;
    QFutureWatcher<Result> watcher_;
    QTimer recomputeTimer_; //!< coalesces the changes of one event-loop turn
};

} // namespace lpg::ui
