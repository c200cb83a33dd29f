#pragma once

// Per actuator figures of the latest computation's summary: peak and mean demand, energy
// demand and recoverable energy, peak force and peak pressure (with units in the headers).

#include "profile/compute.h"
#include "profile/summaryfields.h"

#include <QAbstractTableModel>

#include <memory>

namespace lpg::ui {

class PlanDocument;

class ActuatorSummaryModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum class Column {
        Actuator,
        PeakDemand,
        PeakTime,
        MeanDemand,
        Energy,
        Recoverable,
        PeakForce,
        PeakPressure,
        Count
    };
    static constexpr int column(Column c) { return static_cast<int>(c); }
    enum Role { SortRole = Qt::UserRole + 1 };

    explicit ActuatorSummaryModel(PlanDocument* document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    void refresh();
    //! The value in display units (kW, s, kJ, kN, bar), or nullopt for "not applicable".
    std::optional<double> value(const ActuatorSummary& a, Column c) const;
    //! The summary figure a column shows; null for the actuator's name.
    static const ActuatorSummaryField* field(Column c);

    PlanDocument* document_;
    std::shared_ptr<const Computation> computation_;
};

} // namespace lpg::ui
