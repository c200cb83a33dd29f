#include "plandocument.h"

#include "io/library.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace lpg::ui {

PlanDocument::PlanDocument(std::shared_ptr<const PresetCatalog> presets, QObject* parent)
    : QObject(parent)
    , presets_(std::move(presets)) {
    if (!presets_)
        presets_ = std::make_shared<const PresetCatalog>();
    {
        Messages m; // a broken defaults file shows as an unknown preset where it is used
        powertrainDefaults_ =
            std::make_shared<const pt::PowertrainDefaults>(io::loadPowertrainDefaults(m));
    }
    recomputeTimer_.setSingleShot(true);
    recomputeTimer_.setInterval(0);
    connect(&recomputeTimer_, &QTimer::timeout, this, &PlanDocument::startComputation);
    connect(&watcher_, &QFutureWatcher<Result>::finished, this, &PlanDocument::computationFinished);
    planChanged();
}

PlanDocument::~PlanDocument() {
    // The worker owns a snapshot of the plan, so it cannot dangle; waiting keeps it from
    // outliving the application's thread pool teardown.
    // (A finished future whose result was taken is reset: waiting on it would not return.)
    if (watcher_.isRunning())
        watcher_.waitForFinished();
}

QString PlanDocument::displayName() const {
    if (!filePath_.isEmpty())
        return QFileInfo(filePath_).fileName();
    if (!displayName_.isEmpty())
        return displayName_;
    return tr("Untitled");
}

void PlanDocument::reset(Plan plan, const QString& filePath, const QString& displayName) {
    emit planAboutToBeReset();
    plan_ = std::move(plan);
    filePath_ = filePath;
    displayName_ = displayName;
    undoStack_.clear();
    planChanged();
    emit planReset();
    emit machineChanged();
    emit filePathChanged();
}

void PlanDocument::setSaved(const QString& path) {
    filePath_ = path;
    undoStack_.setClean();
    emit filePathChanged();
}

ComputeOptions PlanDocument::computeOptions() const {
    ComputeOptions options;
    options.keep_profile = true; // the charts and the CSV export read the whole profile
    return options;
}

void PlanDocument::setTask(int index, Task task) {
    plan_.tasks.at(static_cast<std::size_t>(index)) = std::move(task);
    planChanged();
    emit taskChanged(index);
}

void PlanDocument::insertTasks(int index, std::vector<Task> tasks) {
    if (tasks.empty())
        return;
    index = std::clamp(index, 0, taskCount());
    const int last = index + static_cast<int>(tasks.size()) - 1;
    emit tasksAboutToBeInserted(index, last);
    plan_.tasks.insert(plan_.tasks.begin() + index, std::make_move_iterator(tasks.begin()),
                       std::make_move_iterator(tasks.end()));
    planChanged();
    emit tasksInserted(index, last);
}

std::vector<Task> PlanDocument::removeTasks(int index, int count) {
    std::vector<Task> removed;
    if (count <= 0 || index < 0 || index + count > taskCount())
        return removed;
    const int last = index + count - 1;
    emit tasksAboutToBeRemoved(index, last);
    const auto first = plan_.tasks.begin() + index;
    removed.assign(std::make_move_iterator(first), std::make_move_iterator(first + count));
    plan_.tasks.erase(first, first + count);
    planChanged();
    emit tasksRemoved(index, last);
    return removed;
}

void PlanDocument::moveTask(int from, int to) {
    if (from == to || from < 0 || to < 0 || from >= taskCount() || to >= taskCount())
        return;
    emit taskAboutToBeMoved(from, to);
    Task t = std::move(plan_.tasks[static_cast<std::size_t>(from)]);
    plan_.tasks.erase(plan_.tasks.begin() + from);
    plan_.tasks.insert(plan_.tasks.begin() + to, std::move(t));
    planChanged();
    emit taskMoved(from, to);
}

void PlanDocument::setMachineRef(MachineRef ref) {
    plan_.machine = std::move(ref);
    planChanged();
    emit machineChanged();
}

void PlanDocument::setSettings(const PlanSettings& settings) {
    plan_.settings() = settings;
    planChanged();
    emit settingsChanged();
}

void PlanDocument::setPowertrain(json::Value powertrain, json::Value compare) {
    plan_.powertrain = std::move(powertrain);
    plan_.compare = std::move(compare);
    planChanged();
    emit powertrainChanged();
}

void PlanDocument::setVariability(json::Value variability) {
    plan_.variability = std::move(variability);
    emit variabilityChanged();
}

void PlanDocument::planChanged() {
    ++generation_;
    if (!recomputeTimer_.isActive())
        recomputeTimer_.start();
}

void PlanDocument::startComputation() {
    recomputeTimer_.stop();
    if (watcher_.isRunning())
        return; // computationFinished() starts the next one
    const std::uint64_t generation = generation_;
    const ComputeOptions options = computeOptions();
    auto recycled = std::make_shared<Profile>();
    if (spare_ && spare_.use_count() == 1) {
        // Only this document holds it, and it created it non-const: its memory is free to
        // take. (The panels let go of a computation when the next one arrives.)
        *recycled = std::move(const_cast<Computation&>(*spare_).profile);
    }
    spare_.reset();
    // The worker gets its own snapshot; the machine is shared but immutable (copy-on-write).
    watcher_.setFuture(QtConcurrent::run(
        [plan = plan_, options, generation, recycled, defaults = powertrainDefaults_]() {
            ComputeOptions o = options;
            o.recycle = recycled.get();
            auto c = std::make_shared<Computation>();
            // Machine files are checked when they are read; a machine edited here is checked now
            // (ranges and the cross-parameter rules) and is not computed while it has errors.
            Messages machineMessages;
            if (plan.machine.machine)
                plan.machine.machine->validate(machineMessages);
            // The plan's powertrain variants over the machine type's defaults; with errors the plan
            // computes at the actuator level and the messages say why.
            Messages ptMessages;
            if (plan.machine.machine && (!plan.powertrain.isNull() || !plan.compare.isNull())) {
                o.powertrains =
                    pt::planVariants(plan.powertrain.isNull() ? nullptr : &plan.powertrain,
                                     plan.compare.isNull() ? nullptr : &plan.compare,
                                     plan.machine.machine->type().id, *defaults, ptMessages);
                const std::vector<ActuatorPort> ports = plan.machine.machine->actuators();
                for (const pt::PowertrainConfig& v : o.powertrains)
                    pt::checkPowertrain(v, ports, ptMessages, v.id);
                if (ptMessages.hasErrors())
                    o.powertrains.clear();
            }
            if (machineMessages.hasErrors()) {
                c->messages = std::move(machineMessages);
            } else {
                *c = compute(plan, o); // moves: the schedule's internal pointers stay valid
                if (!machineMessages.empty()) {
                    machineMessages.append(c->messages);
                    c->messages = std::move(machineMessages);
                }
            }
            c->messages.append(ptMessages);
            return Result{generation, std::shared_ptr<const Computation>(std::move(c))};
        }));
    emit computationStarted();
}

void PlanDocument::computationFinished() {
    // Taken, not copied: the future's result store would otherwise keep the computation
    // alive (and its memory from being recycled) until the next future replaces it.
    Result result = watcher_.future().takeResult();
    if (result.generation == generation_) {
        spare_ = std::move(computation_);
        computation_ = std::move(result.computation);
        computedGeneration_ = result.generation;
        emit computationChanged();
    } else {
        spare_ =
            std::move(result.computation); // stale: dropped, but its memory serves the next one
        if (!recomputeTimer_.isActive())
            startComputation(); // compute the current plan
    }
}

bool PlanDocument::waitForComputation(int timeoutMs) {
    const QDeadlineTimer deadline(timeoutMs);
    while (!isComputationCurrent()) {
        if (recomputeTimer_.isActive())
            startComputation();
        if (deadline.hasExpired())
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        if (watcher_.isRunning())
            watcher_.future().waitForFinished();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    return true;
}

} // namespace lpg::ui
