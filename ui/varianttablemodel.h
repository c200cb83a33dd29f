#pragma once

// The powertrain variants of the latest computation side by side (powertrain.md §3.2): one row
// per variant; per hour fuel, CO₂, battery and grid energy, H₂ and the mean prime-mover power;
// per shift litres, the battery at beginning and end of life with mass and volume, peak C-rate,
// minimum state of charge, H₂ with tank mass and volume; the savings against the first variant.
// Units are in the headers; "–" where a figure does not apply. Sort through a
// QSortFilterProxyModel on SortRole (numbers, NaN as an invalid value).

#include "powertrain/powertrain.h"

#include <QAbstractTableModel>

#include <memory>

namespace lpg {
struct Computation;
}

namespace lpg::ui {

class PlanDocument;

class VariantTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum class Column {
        Variant,
        Supply,
        Drive,
        FuelPerHour,
        Co2PerHour,
        BatteryPerHour,
        GridPerHour,
        H2PerHour,
        MeanPower,
        FuelPerShift,
        BatteryBol,
        BatteryEol,
        BatteryMass,
        BatteryVolume,
        PeakCRate,
        MinSoc,
        H2PerShift,
        H2TankMass,
        H2TankVolume,
        SavingEnergy,
        SavingFuel,
        Count
    };
    static constexpr int column(Column c) { return static_cast<int>(c); }
    enum Role {
        SortRole = Qt::UserRole + 1, //!< the number in the column's unit (invalid for NaN), or text
        ValueRole //!< the number in the column's unit (NaN where it does not apply)
    };

    explicit VariantTableModel(PlanDocument* document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    //! Horizontal, display role: the name (on up to two lines) and the unit on its own line
    //! ("Fuel\n[l/h]", "Battery\nmass\n[kg]").
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    //! The value of a row and number column in the column's unit (NaN where it does not apply).
    double value(int row, Column c) const;
    //! The header of a column on one line ("Fuel [l/h]").
    QString headerText(Column c) const;
    //! The unit of a column ("l/h"), empty for the text columns.
    static QString unitOf(Column c);
    const pt::VariantResult* result(int row) const;

private:
    void refresh();

    PlanDocument* document_;
    std::shared_ptr<const Computation> computation_;
};

} // namespace lpg::ui
