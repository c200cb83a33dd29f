#include "varianttablemodel.h"

#include "plandocument.h"
#include "powertrainparametermodel.h"
#include "units.h"

#include "profile/compute.h"

#include <QFont>
#include <QLocale>

#include <cmath>
#include <limits>

namespace lpg::ui {

namespace {

using Column = VariantTableModel::Column;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

//! Decimals a column shows: enough to tell variants apart, no more.
int decimalsOf(Column c) {
    switch (c) {
    case Column::FuelPerHour:
    case Column::Co2PerHour:
    case Column::PeakCRate:
        return 2;
    case Column::H2PerHour:
        return 3;
    case Column::BatteryPerHour:
    case Column::GridPerHour:
    case Column::MeanPower:
    case Column::FuelPerShift:
    case Column::BatteryBol:
    case Column::BatteryEol:
    case Column::MinSoc:
    case Column::H2PerShift:
    case Column::SavingEnergy:
    case Column::SavingFuel:
        return 1;
    default:
        return 0;
    }
}

bool isText(Column c) {
    return c == Column::Variant || c == Column::Supply || c == Column::Drive;
}

} // namespace

VariantTableModel::VariantTableModel(PlanDocument* document, QObject* parent)
    : QAbstractTableModel(parent)
    , document_(document) {
    connect(document_, &PlanDocument::computationChanged, this, &VariantTableModel::refresh);
    refresh();
}

void VariantTableModel::refresh() {
    beginResetModel();
    auto c = document_->computation();
    computation_ = c && c->evaluated && !c->powertrain.empty() ? c : nullptr;
    endResetModel();
}

int VariantTableModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() || !computation_)
        return 0;
    return static_cast<int>(computation_->powertrain.size());
}

int VariantTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : column(Column::Count);
}

const pt::VariantResult* VariantTableModel::result(int row) const {
    if (!computation_ || row < 0 || row >= rowCount())
        return nullptr;
    return &computation_->powertrain[static_cast<std::size_t>(row)];
}

double VariantTableModel::value(int row, Column c) const {
    const pt::VariantResult* r = result(row);
    if (!r)
        return kNaN;
    const pt::ShiftFigures& f = r->figures;
    switch (c) {
    case Column::FuelPerHour:
        return f.fuel_l;
    case Column::Co2PerHour:
        return f.co2_fossil_kg;
    case Column::BatteryPerHour:
        return f.battery_chemical_kWh;
    case Column::GridPerHour:
        return f.grid_kWh;
    case Column::H2PerHour:
        return f.h2_kg;
    case Column::MeanPower:
        return f.prime_mover_mean_kW;
    case Column::FuelPerShift:
        return f.shift_fuel_l;
    case Column::BatteryBol:
        return f.battery_kWh_bol;
    case Column::BatteryEol:
        return f.battery_kWh_eol;
    case Column::BatteryMass:
        return f.battery_mass_kg;
    case Column::BatteryVolume:
        return f.battery_volume_l;
    case Column::PeakCRate:
        return f.peak_c_rate;
    case Column::MinSoc:
        return 100 * f.soc_min;
    case Column::H2PerShift:
        return f.shift_h2_kg;
    case Column::H2TankMass:
        return f.h2_tank_mass_kg;
    case Column::H2TankVolume:
        return f.h2_tank_volume_l;
    case Column::SavingEnergy:
        return r->saving_carrier ? 100 * *r->saving_carrier : kNaN;
    case Column::SavingFuel:
        return r->saving_fuel ? 100 * *r->saving_fuel : kNaN;
    default:
        return kNaN;
    }
}

QString VariantTableModel::unitOf(Column c) {
    switch (c) {
    case Column::FuelPerHour:
        return QStringLiteral("l/h");
    case Column::Co2PerHour:
    case Column::H2PerHour:
        return QStringLiteral("kg/h");
    case Column::BatteryPerHour:
    case Column::GridPerHour:
        return QStringLiteral("kWh/h");
    case Column::MeanPower:
        return QStringLiteral("kW");
    case Column::FuelPerShift:
    case Column::BatteryVolume:
    case Column::H2TankVolume:
        return QStringLiteral("l");
    case Column::BatteryBol:
    case Column::BatteryEol:
        return QStringLiteral("kWh");
    case Column::BatteryMass:
    case Column::H2PerShift:
    case Column::H2TankMass:
        return QStringLiteral("kg");
    case Column::PeakCRate:
        return QStringLiteral("C");
    case Column::MinSoc:
    case Column::SavingEnergy:
    case Column::SavingFuel:
        return QStringLiteral("%");
    default:
        return {};
    }
}

QVariant VariantTableModel::data(const QModelIndex& index, int role) const {
    const pt::VariantResult* r = index.isValid() ? result(index.row()) : nullptr;
    if (!r || index.column() >= columnCount())
        return {};
    const Column c = static_cast<Column>(index.column());
    if (isText(c)) {
        QString text;
        if (c == Column::Variant)
            text = toQString(r->config.id);
        else if (c == Column::Supply)
            text = PowertrainParameterModel::supplyText(r->config.supply);
        else
            text = PowertrainParameterModel::driveText(r->config.drive);
        switch (role) {
        case Qt::DisplayRole:
        case SortRole:
            return text;
        case Qt::ToolTipRole:
            if (c == Column::Variant && index.row() == 0)
                return tr("The first variant is the reference of the savings.");
            return {};
        case Qt::FontRole:
            if (c == Column::Variant && index.row() == 0) {
                QFont f;
                f.setBold(true);
                return f;
            }
            return {};
        default:
            return {};
        }
    }
    const double v = value(index.row(), c);
    switch (role) {
    case Qt::DisplayRole: {
        if (!std::isfinite(v))
            return QStringLiteral("–");
        QLocale locale;
        locale.setNumberOptions(QLocale::OmitGroupSeparator);
        return locale.toString(v == 0 ? 0.0 : v, 'f', decimalsOf(c)); // no "-0"
    }
    case SortRole:
        return std::isfinite(v) ? QVariant(v) : QVariant();
    case ValueRole:
        return v;
    case Qt::TextAlignmentRole:
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole:
        if (!std::isfinite(v))
            return tr("Does not apply to this powertrain");
        return {};
    default:
        return {};
    }
}

QString VariantTableModel::headerText(Column c) const {
    // One line: "Battery\nmass\n[kg]" → "Battery mass [kg]"; a hyphenated break joins
    // ("Batterie-\nmasse" → "Batteriemasse", "Spitzen-\nC-Rate" → "Spitzen-C-Rate").
    const QString text = headerData(column(c), Qt::Horizontal).toString();
    QString out;
    for (qsizetype i = 0; i < text.size(); ++i) {
        if (text[i] != QLatin1Char('\n')) {
            out += text[i];
        } else if (out.endsWith(QLatin1Char('-')) && i + 1 < text.size() && text[i + 1].isLower()) {
            out.chop(1);
        } else if (!out.endsWith(QLatin1Char('-'))) {
            out += QLatin1Char(' ');
        }
    }
    return out;
}

QVariant VariantTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || section < 0 || section >= columnCount())
        return QAbstractTableModel::headerData(section, orientation, role);
    const Column c = static_cast<Column>(section);
    if (role == Qt::ToolTipRole) {
        switch (c) {
        case Column::FuelPerHour:
        case Column::Co2PerHour:
        case Column::BatteryPerHour:
        case Column::GridPerHour:
        case Column::H2PerHour:
        case Column::MeanPower:
            return tr("Per hour of work (the plan's cycles repeated)");
        case Column::FuelPerShift:
        case Column::H2PerShift:
            return tr("Per shift: the cycles for the shift's work share, idling for the rest");
        case Column::BatteryBol:
            return tr("Battery a shift needs at the beginning of life (BoL): the shift's "
                      "energy over the usable depth of discharge");
        case Column::BatteryEol:
            return tr("Battery a shift needs at the end of life (EoL): at 80 % state of health");
        case Column::BatteryMass:
        case Column::BatteryVolume:
            return tr("Of the battery installed");
        case Column::PeakCRate:
            return tr("Highest battery current over the run, in multiples of its capacity");
        case Column::MinSoc:
            return tr("Lowest state of charge over the shift");
        case Column::H2TankMass:
        case Column::H2TankVolume:
            return tr("Hydrogen tank for one shift (350 bar)");
        case Column::SavingEnergy:
            return tr("Less energy drawn from the carrier than the first variant");
        case Column::SavingFuel:
            return tr("Less fuel than the first variant");
        default:
            return {};
        }
        return {};
    }
    if (role != Qt::DisplayRole)
        return {};
    QString name;
    switch (c) {
    case Column::Variant:
        return tr("Variant");
    case Column::Supply:
        return tr("Supply");
    case Column::Drive:
        return tr("Drive");
    case Column::FuelPerHour:
        name = tr("Fuel");
        break;
    case Column::Co2PerHour:
        name = tr("CO₂\nfossil");
        break;
    case Column::BatteryPerHour:
        name = tr("Battery");
        break;
    case Column::GridPerHour:
        name = tr("Grid");
        break;
    case Column::H2PerHour:
        name = tr("H₂");
        break;
    case Column::MeanPower:
        name = tr("Mean\npower");
        break;
    case Column::FuelPerShift:
        name = tr("Fuel per\nshift");
        break;
    case Column::BatteryBol:
        name = tr("Battery\nBoL");
        break;
    case Column::BatteryEol:
        name = tr("Battery\nEoL");
        break;
    case Column::BatteryMass:
        name = tr("Battery\nmass");
        break;
    case Column::BatteryVolume:
        name = tr("Battery\nvolume");
        break;
    case Column::PeakCRate:
        name = tr("Peak\nC-rate");
        break;
    case Column::MinSoc:
        name = tr("Min. state\nof charge");
        break;
    case Column::H2PerShift:
        name = tr("H₂ per\nshift");
        break;
    case Column::H2TankMass:
        name = tr("H₂ tank\nmass");
        break;
    case Column::H2TankVolume:
        name = tr("H₂ tank\nvolume");
        break;
    case Column::SavingEnergy:
        name = tr("Energy\nsaving");
        break;
    case Column::SavingFuel:
        name = tr("Fuel\nsaving");
        break;
    case Column::Count:
        return {};
    }
    return QStringLiteral("%1\n[%2]").arg(name, unitOf(c));
}

} // namespace lpg::ui
