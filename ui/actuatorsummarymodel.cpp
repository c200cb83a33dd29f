#include "actuatorsummarymodel.h"

#include "plandocument.h"
#include "units.h"

#include <QCoreApplication>

namespace lpg::ui {

ActuatorSummaryModel::ActuatorSummaryModel(PlanDocument* document, QObject* parent)
    : QAbstractTableModel(parent)
    , document_(document) {
    connect(document_, &PlanDocument::computationChanged, this, &ActuatorSummaryModel::refresh);
    refresh();
}

void ActuatorSummaryModel::refresh() {
    beginResetModel();
    auto c = document_->computation();
    computation_ = c && c->evaluated ? c : nullptr;
    endResetModel();
}

int ActuatorSummaryModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() || !computation_)
        return 0;
    return static_cast<int>(computation_->summary.actuators.size());
}

int ActuatorSummaryModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : column(Column::Count);
}

std::optional<double> ActuatorSummaryModel::value(const ActuatorSummary& a, Column c) const {
    // SI → display units only.
    switch (c) {
    case Column::PeakDemand:
        return a.peak_demand.value / 1e3;
    case Column::PeakTime:
        return a.peak_demand.time_s;
    case Column::MeanDemand:
        return a.mean_demand_W / 1e3;
    case Column::Energy:
        return a.energy_demand_J / 1e3;
    case Column::Recoverable:
        return a.energy_recoverable_J / 1e3;
    case Column::PeakForce:
        if (a.peak_force)
            return a.peak_force->value / 1e3;
        return std::nullopt;
    case Column::PeakPressure:
        if (a.peak_pressure)
            return a.peak_pressure->value / 1e5;
        return std::nullopt;
    case Column::Actuator:
    case Column::Count:
        break;
    }
    return std::nullopt;
}

QVariant ActuatorSummaryModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !computation_ || index.row() >= rowCount())
        return {};
    const ActuatorSummary& a =
        computation_->summary.actuators[static_cast<std::size_t>(index.row())];
    const auto c = static_cast<Column>(index.column());
    if (c == Column::Actuator) {
        if (role == Qt::DisplayRole || role == SortRole)
            return machineText("Channel", a.label, document_->machine());
        return {};
    }
    const std::optional<double> v = value(a, c);
    switch (role) {
    case Qt::DisplayRole:
        return v ? formatNumber(*v, 4) : tr("–");
    case SortRole:
        return v ? QVariant(*v) : QVariant(-1e300);
    case Qt::TextAlignmentRole:
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole:
        if (c == Column::PeakForce && a.peak_force)
            return tr("at t = %1").arg(formatQuantity(a.peak_force->time_s, QStringLiteral("s")));
        if (c == Column::PeakPressure && a.peak_pressure)
            return tr("at t = %1")
                .arg(formatQuantity(a.peak_pressure->time_s, QStringLiteral("s")));
        return {};
    default:
        return {};
    }
}

QVariant ActuatorSummaryModel::headerData(int section, Qt::Orientation orientation,
                                          int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (static_cast<Column>(section)) {
    case Column::Actuator:
        return tr("Actuator");
    case Column::PeakDemand:
        return tr("Peak demand\n[kW]");
    case Column::PeakTime:
        return tr("at\n[s]");
    case Column::MeanDemand:
        return tr("Mean demand\n[kW]");
    case Column::Energy:
        return tr("Energy demand\n[kJ]");
    case Column::Recoverable:
        return tr("Recoverable\n[kJ]");
    case Column::PeakForce:
        return tr("Peak force\n[kN]");
    case Column::PeakPressure:
        return tr("Peak pressure\n[bar]");
    case Column::Count:
        break;
    }
    return {};
}

} // namespace lpg::ui
