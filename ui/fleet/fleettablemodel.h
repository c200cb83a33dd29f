#pragma once

// The annual table of a fleet (fleet.md §3): one row per class, then one per category and the
// total; every figure with its unit in the header. Machines and hours per year of a class are
// editable (an undoable edit of the document).

#include <QAbstractTableModel>

namespace lpg::ui {

class FleetDocument;

class FleetTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column {
        Name,
        Category,
        Machines,
        HoursPerYear,
        OperatingHours,
        DieselLitres,
        DieselTWh,
        HvoLitres,
        HvoTWh,
        GridTWh,
        H2Tonnes,
        H2TWh,
        Co2Fossil,
        Co2Biogenic,
        ColumnCount
    };
    explicit FleetTableModel(FleetDocument* doc, QObject* parent = nullptr);

    //! The class of a row, or −1 for the category and total rows.
    int classAt(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

signals:
    //! An edit was refused (the text says why).
    void editRefused(const QString& why);

private:
    FleetDocument* doc_;
};

} // namespace lpg::ui
