#include "ledgermodel.h"

#include "plandocument.h"
#include "units.h"

#include "profile/summaryfields.h"

#include <QCoreApplication>

namespace lpg::ui {

LedgerModel::LedgerModel(PlanDocument* document, QObject* parent)
    : QAbstractTableModel(parent)
    , document_(document) {
    connect(document_, &PlanDocument::computationChanged, this, &LedgerModel::refresh);
    refresh();
}

void LedgerModel::refresh() {
    beginResetModel();
    auto c = document_->computation();
    computation_ = c && c->evaluated ? c : nullptr;
    endResetModel();
}

int LedgerModel::actuatorCount() const {
    return computation_ ? static_cast<int>(computation_->summary.actuators.size()) : 0;
}

int LedgerModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() || !computation_)
        return 0;
    return static_cast<int>(computation_->summary.tasks.size());
}

int LedgerModel::columnCount(const QModelIndex& parent) const {
    if (parent.isValid() || !computation_)
        return 0;
    return kFixedColumns + actuatorCount() + 1;
}

double LedgerModel::energy_kJ(int row, int actuator) const {
    if (!computation_ || row < 0 || row >= rowCount())
        return 0;
    const TaskSummary& t = computation_->summary.tasks[static_cast<std::size_t>(row)];
    if (actuator == actuatorCount())
        return kTaskEnergyUnit.fromSI(t.energy_total_J);
    if (actuator < 0 || actuator >= static_cast<int>(t.energy_J.size()))
        return 0;
    return kTaskEnergyUnit.fromSI(t.energy_J[static_cast<std::size_t>(actuator)]);
}

QVariant LedgerModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !computation_ || index.row() >= rowCount())
        return {};
    const TaskSummary& t = computation_->summary.tasks[static_cast<std::size_t>(index.row())];
    const int column = index.column();
    if (role == TaskRole)
        return t.task;
    if (column == 0) {
        if (role == Qt::DisplayRole)
            return t.task + 1;
        if (role == SortRole)
            return t.task;
        if (role == Qt::TextAlignmentRole)
            return QVariant(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    }
    if (column == 1) {
        if (role == Qt::DisplayRole || role == SortRole)
            return toQString(t.name);
        if (role == Qt::ToolTipRole && !t.adjustment.empty())
            return toQString(t.adjustment);
        return {};
    }
    const double kJ = energy_kJ(index.row(), column - kFixedColumns);
    switch (role) {
    case Qt::DisplayRole:
        return formatNumber(kJ, 4);
    case SortRole:
        return kJ;
    case Qt::TextAlignmentRole:
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole:
        return formatQuantity(kJ, QStringLiteral("kJ"), 6);
    default:
        return {};
    }
}

QVariant LedgerModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || !computation_)
        return {};
    if (role == Qt::ToolTipRole && section >= kFixedColumns)
        return tr("Energy demand during every copy and cycle of the task [kJ]");
    if (role != Qt::DisplayRole)
        return {};
    if (section == 0)
        return tr("#");
    if (section == 1)
        return tr("Task");
    const int a = section - kFixedColumns;
    if (a == actuatorCount())
        return tr("Total [kJ]");
    if (a < 0 || a > actuatorCount())
        return {};
    const ActuatorSummary& act = computation_->summary.actuators[static_cast<std::size_t>(a)];
    return tr("%1 [kJ]").arg(machineText("Channel", act.label, document_->machine()));
}

} // namespace lpg::ui
