#pragma once

// The plan's task list as a table: a thin adapter over PlanDocument (Tiled's LayerModel).
// setData() never writes the plan; it pushes a SetTaskCommand on the document's undo stack,
// and the table follows the document's change signals.

#include "machines/machine.h"
#include "plan/plan.h"
#include "settaskcommand.h"

#include <QAbstractTableModel>

#include <optional>

namespace lpg {
struct Message;
}

namespace lpg::ui {

class PlanDocument;

class PlanTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    //! The task number (#) is the vertical header, so column 0 moves with its task.
    enum class Column {
        Task,           //!< task kind (label; edit role: the task name)
        Start,          //!< append / simultaneous / absolute time
        Duration,       //!< set duration [s]
        From,           //!< value_ini [deg | m]
        To,             //!< value_fin [deg | m]
        VelocityMax,    //!< [deg/s | m/s]
        Ramp,           //!< "ramp %" fraction, or derived
        Load,           //!< payload from the task's start on [kg], or kept
        Repeats,        //!< task_repeats
        EffectiveStart, //!< scheduled start of the first copy [s] (read-only)
        EffectiveEnd,   //!< scheduled end of the last copy [s] (read-only)
        Status,         //!< worst plan-check message of the task; tooltip lists them
        Count
    };
    static constexpr int column(Column c) { return static_cast<int>(c); }
    static constexpr Column columnAt(int c) { return static_cast<Column>(c); }

    explicit PlanTableModel(PlanDocument* document, QObject* parent = nullptr);

    PlanDocument* document() const { return document_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    //! Pushes an undoable edit. Edit-role values: Task — the task name; Start — "append",
    //! "simultan" or a number [s]; numbers — a double, or an empty QVariant to unset an
    //! optional value; Repeats — an integer ≥ 1.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    QStringList mimeTypes() const override;
    Qt::DropActions supportedDropActions() const override;
    bool canDropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                         const QModelIndex& parent) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override;

    //! The machine's task kind of a row, or null for an unknown task name.
    const TaskKind* taskKind(int row) const;
    //! Kind of the DOF the row's task moves; empty for wait or an unknown task.
    std::optional<DofKind> dofKind(int row) const;
    //! Unit of the row's value (derivative 0) or rate (1), in display spelling ("°", "m").
    QString rowUnit(int row, int derivative) const;
    //! The task field a column edits (nullopt for read-only columns).
    static std::optional<TaskField> fieldOf(Column column);
    //! The plan key a column shows ("duration", "ramp %"), matching Message::field.
    static QString planKeyOf(Column column);

private:
    QVariant displayData(int row, Column column) const;
    QVariant editData(int row, Column column) const;
    QString statusToolTip(int row) const;
    //! Messages of the current computation about task `row` (and `key`, if given).
    std::vector<const Message*> messagesOf(int row, const QString& key = {}) const;
    void allDataChanged();

    PlanDocument* document_;
};

} // namespace lpg::ui
