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
    if (const ActuatorSummaryField* f = field(c))
        return f->display(a);
    return std::nullopt;
}

const ActuatorSummaryField* ActuatorSummaryModel::field(Column c) {
    namespace f = summaryfield;
    switch (c) {
    case Column::PeakDemand:
        return &f::kPeakDemand;
    case Column::PeakTime:
        return &f::kPeakDemandTime;
    case Column::MeanDemand:
        return &f::kMeanDemand;
    case Column::Energy:
        return &f::kActuatorEnergyKJ;
    case Column::Recoverable:
        return &f::kActuatorRecoverableKJ;
    case Column::PeakForce:
        return &f::kPeakForce;
    case Column::PeakPressure:
        return &f::kPeakPressure;
    case Column::Actuator:
    case Column::Count:
        break;
    }
    return nullptr;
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
