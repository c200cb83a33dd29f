#include "fleetdocument.h"

#include "io/files.h"

#include <QCoreApplication>
#include <QMetaObject>
#include <QUndoCommand>
#include <QtConcurrent/QtConcurrentRun>

namespace lpg::ui {

namespace {

QString messageText(const Messages& m) {
    QStringList lines;
    for (const Message& msg : m.items())
        if (msg.severity == Severity::Error)
            lines << QString::fromStdString(msg.text);
    return lines.join(QLatin1Char('\n'));
}

//! One edit of a class: the class before and after (count, hours, shares).
class EditFleetClassCommand : public QUndoCommand {
public:
    EditFleetClassCommand(FleetDocument* doc, int index, fleet::FleetClass before,
                          fleet::FleetClass after, const QString& text)
        : QUndoCommand(text)
        , doc_(doc)
        , index_(index)
        , before_(std::move(before))
        , after_(std::move(after)) {}
    void undo() override { doc_->setClass(index_, before_); }
    void redo() override { doc_->setClass(index_, after_); }

private:
    FleetDocument* doc_;
    int index_;
    fleet::FleetClass before_, after_;
};

} // namespace

FleetDocument::FleetDocument(QObject* parent)
    : QObject(parent) {
    connect(&watcher_, &QFutureWatcherBase::finished, this, &FleetDocument::finished);
}

FleetDocument::~FleetDocument() {
    if (cancel_)
        cancel_->store(true);
    watcher_.waitForFinished();
}

void FleetDocument::open(const QString& path) {
    if (busy())
        return;
    path_ = path;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    QPointer<FleetDocument> self(this);
    watcher_.setFuture(QtConcurrent::run([file = path.toStdString(), cancel = cancel_, self]() {
        auto run = std::make_shared<io::FleetRun>(io::runFleetFile(
            file, 0,
            [self](std::size_t done, std::size_t total) {
                QMetaObject::invokeMethod(
                    self.data(),
                    [self, done, total] {
                        if (self)
                            emit self->progress(static_cast<int>(done), static_cast<int>(total));
                    },
                    Qt::QueuedConnection);
            },
            cancel.get()));
        return run;
    }));
}

void FleetDocument::cancel() {
    if (cancel_)
        cancel_->store(true);
}

void FleetDocument::finished() {
    std::shared_ptr<io::FleetRun> run = watcher_.result();
    if (!run || !run->ok()) {
        emit failed(run ? messageText(run->messages) : tr("The scenario could not be computed."));
        return;
    }
    run_ = std::move(*run);
    messages_ = run_.messages;
    loaded_ = true;
    undo_.clear();
    emit changed();
    emit loaded();
}

void FleetDocument::recompute() {
    Messages m;
    fleet::FleetResult r = fleet::computeFleet(run_.scenario, run_.inputs, run_.calendar, m);
    messages_ = m;
    if (!m.hasErrors())
        run_.result = std::move(r);
    emit changed();
}

void FleetDocument::setClass(int index, const fleet::FleetClass& c) {
    if (index < 0 || index >= static_cast<int>(run_.scenario.classes.size()))
        return;
    run_.scenario.classes[static_cast<std::size_t>(index)] = c;
    recompute();
}

QString FleetDocument::editClass(int index, const fleet::FleetClass& after, const QString& text) {
    if (index < 0 || index >= static_cast<int>(run_.scenario.classes.size()))
        return {};
    fleet::Scenario trial = run_.scenario;
    trial.classes[static_cast<std::size_t>(index)] = after;
    Messages m;
    fleet::computeFleet(trial, run_.inputs, run_.calendar, m);
    if (m.hasErrors())
        return messageText(m);
    undo_.push(new EditFleetClassCommand(
        this, index, run_.scenario.classes[static_cast<std::size_t>(index)], after, text));
    return {};
}

bool FleetDocument::save(const QString& path, QString& error) {
    std::string e;
    if (!io::saveScenarioFile(path.toStdString(), run_.scenario, e)) {
        error = QString::fromStdString(e);
        return false;
    }
    path_ = path;
    undo_.setClean();
    return true;
}

bool FleetDocument::exportAnnual(const QString& path, QString& error) const {
    std::string e;
    const bool ok = io::writeFileAtomically(
        path.toStdString(), fleet::annualCsv(run_.scenario, run_.result, run_.calendar), e);
    error = QString::fromStdString(e);
    return ok;
}

bool FleetDocument::exportHourly(const QString& path, QString& error) const {
    std::string e;
    const bool ok = io::writeFileAtomically(
        path.toStdString(),
        fleet::hourlyCsv(run_.scenario, run_.result, run_.calendar, fleet::GroupBy::Category), e);
    error = QString::fromStdString(e);
    return ok;
}

} // namespace lpg::ui
