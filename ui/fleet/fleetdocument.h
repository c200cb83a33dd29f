#pragma once

// An open fleet scenario (fleet.md): the scenario, its computed plans (once, off the GUI thread,
// with progress and Cancel), and the fleet result, recomputed at once when a count, the hours or
// a share changes (that needs no plan again). Every edit is an undoable command on undoStack().

#include "io/fleetio.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QUndoStack>

#include <atomic>
#include <memory>

namespace lpg::ui {

class FleetDocument : public QObject {
    Q_OBJECT

public:
    explicit FleetDocument(QObject* parent = nullptr);
    ~FleetDocument() override;

    //! Starts reading and computing `path`; loaded() or failed() follows.
    void open(const QString& path);
    //! Stops a running computation (failed() follows with the cancel message).
    void cancel();
    bool busy() const { return watcher_.isRunning(); }

    bool isLoaded() const { return loaded_; }
    QString path() const { return path_; }
    const fleet::Scenario& scenario() const { return run_.scenario; }
    const fleet::Calendar& calendar() const { return run_.calendar; }
    const fleet::FleetResult& result() const { return run_.result; }
    //! The messages of the last computation (warnings of the plans, or the errors of an edit).
    const Messages& messages() const { return messages_; }
    QUndoStack* undoStack() { return &undo_; }

    //! Replaces class `index` (count, hours, shares) and recomputes; used by the commands.
    void setClass(int index, const fleet::FleetClass& c);
    //! Pushes the undoable edit of class `index` to `after` ("Set count of excavator_20t").
    //! An edit the fleet cannot compute (hours above what the schedule allows) is refused:
    //! the error text is returned and nothing changes.
    QString editClass(int index, const fleet::FleetClass& after, const QString& text);

    bool save(const QString& path, QString& error);
    bool exportAnnual(const QString& path, QString& error) const;
    bool exportHourly(const QString& path, QString& error) const;

signals:
    void progress(int done, int total);
    void loaded();
    void failed(const QString& messages);
    //! The result changed (after loading or an edit).
    void changed();

private:
    void finished();
    void recompute();

    QString path_;
    io::FleetRun run_;
    Messages messages_;
    bool loaded_ = false;
    QUndoStack undo_;
    QFutureWatcher<std::shared_ptr<io::FleetRun>> watcher_;
    std::shared_ptr<std::atomic<bool>> cancel_;
};

} // namespace lpg::ui
