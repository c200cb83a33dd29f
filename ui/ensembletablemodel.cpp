#include "ensembletablemodel.h"

#include <QLocale>

#include <cmath>
#include <limits>

namespace lpg::ui {

EnsembleTableModel::EnsembleTableModel(QObject* parent)
    : QAbstractTableModel(parent) {}

void EnsembleTableModel::setEnsemble(std::shared_ptr<const var::Ensemble> ensemble,
                                     const QList<QPair<QString, QString>>& actuatorLabels) {
    beginResetModel();
    ensemble_ = std::move(ensemble);
    actuators_ = actuatorLabels;
    endResetModel();
}

std::uint64_t EnsembleTableModel::variantAt(int row) const {
    return ensemble_ && row >= 0 && row < rowCount()
               ? ensemble_->records[static_cast<std::size_t>(row)].variant
               : 0;
}

QString EnsembleTableModel::keyHeader(const std::string& key) const {
    const QString k = QString::fromStdString(key);
    struct Fixed {
        const char* key;
        QString text;
    };
    const Fixed fixed[] = {
        {"duration_s", tr("Duration [s]")},
        {"cycle_time_mean_s", tr("Mean cycle time [s]")},
        {"energy_demand_kWh", tr("Energy demand [kWh]")},
        {"energy_per_hour_kWh_h", tr("Energy per hour [kWh/h]")},
        {"energy_recoverable_kWh", tr("Recoverable [kWh]")},
        {"peak_total_demand_kW", tr("Peak demand [kW]")},
        {"mean_total_demand_kW", tr("Mean demand [kW]")},
        {"adjustments", tr("Adjustments")},
        {"warnings", tr("Warnings")},
    };
    for (const Fixed& f : fixed)
        if (k == QLatin1String(f.key))
            return f.text;
    for (const auto& [id, label] : actuators_)
        if (k == id + QStringLiteral("_energy_demand_kWh"))
            return tr("%1 energy [kWh]").arg(label);
    if (k.startsWith(QLatin1String("pt:"))) {
        const QString rest = k.mid(3);
        const int colon = rest.lastIndexOf(QLatin1Char(':'));
        const QString id = rest.left(colon), figure = rest.mid(colon + 1);
        if (figure == QLatin1String("fuel_l_h"))
            return tr("%1: fuel [l/h]").arg(id);
        if (figure == QLatin1String("battery_terminal_kWh_h"))
            return tr("%1: battery [kWh/h]").arg(id);
        if (figure == QLatin1String("h2_kg_h"))
            return tr("%1: H₂ [kg/h]").arg(id);
    }
    return k;
}

int EnsembleTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() || !ensemble_ ? 0 : static_cast<int>(ensemble_->records.size());
}

int EnsembleTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() || !ensemble_ ? 0 : static_cast<int>(ensemble_->keys.size()) + 2;
}

QVariant EnsembleTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !ensemble_)
        return {};
    const var::Record& r = ensemble_->records[static_cast<std::size_t>(index.row())];
    const int keys = static_cast<int>(ensemble_->keys.size());
    const int c = index.column();
    if (c == 0) {
        if (role == Qt::DisplayRole || role == Qt::UserRole)
            return static_cast<qulonglong>(r.variant);
        if (role == Qt::ToolTipRole && r.variant == 0)
            return tr("Variant 0 is the nominal plan");
        return {};
    }
    if (c == keys + 1) {
        if (role == Qt::DisplayRole || role == Qt::UserRole || role == Qt::ToolTipRole)
            return QString::fromStdString(r.error);
        return {};
    }
    const std::size_t k = static_cast<std::size_t>(c - 1);
    const double v = k < r.values.size() ? r.values[k] : std::numeric_limits<double>::quiet_NaN();
    if (role == Qt::UserRole)
        return std::isfinite(v) ? v : -std::numeric_limits<double>::infinity();
    if (role == Qt::TextAlignmentRole)
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::DisplayRole) {
        if (!std::isfinite(v))
            return QStringLiteral("–");
        const std::string& key = ensemble_->keys[k];
        if (key == "adjustments" || key == "warnings")
            return QLocale().toString(static_cast<qlonglong>(v));
        return QLocale().toString(v, 'g', 5);
    }
    return {};
}

QVariant EnsembleTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole || !ensemble_)
        return QAbstractTableModel::headerData(section, orientation, role);
    const int keys = static_cast<int>(ensemble_->keys.size());
    if (section == 0)
        return tr("Variant");
    if (section == keys + 1)
        return tr("Error");
    return keyHeader(ensemble_->keys[static_cast<std::size_t>(section - 1)]);
}

} // namespace lpg::ui
