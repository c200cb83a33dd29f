#pragma once

// The rigid upper-carriage blocks of one Boxes parameter (model.md §4.4) as a small table.
// Edits push a SetMachineCommand with an edited clone; repeated edits of one cell merge.

#include <QAbstractTableModel>

namespace lpg::ui {

class PlanDocument;

class BoxTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum class Column {
        Name,   //!< e.g. "counterweight"
        Mass,   //!< [kg]
        Length, //!< along the boom [m]
        Width,  //!< across [m]
        Offset, //!< signed distance of the centre from the slew axis, behind < 0 [m]
        Count
    };
    static constexpr int column(Column c) { return static_cast<int>(c); }

    //! `parameter` is the index of a Boxes parameter of the document's machine.
    BoxTableModel(PlanDocument* document, int parameter, QObject* parent = nullptr);

    int parameter() const { return parameter_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    //! Appends a block (undoable).
    void addBox();
    //! Removes a block (undoable).
    void removeBox(int row);

private:
    void machineChanged();
    int currentCount() const;

    PlanDocument* document_;
    int parameter_;
    int rows_ = 0; //!< row count the views know (kept in step with the machine's block list)
};

} // namespace lpg::ui
