#include "fleettablemodel.h"

#include "fleetdocument.h"

#include <QBrush>
#include <QFont>
#include <QLocale>
#include <QPalette>

#include <cmath>

namespace lpg::ui {

namespace {

//! The value of a column for an annual figure.
double annualValue(const fleet::Annual& a, int column) {
    switch (column) {
    case FleetTableModel::Machines:
        return a.machines;
    case FleetTableModel::OperatingHours:
        return a.operating_h;
    case FleetTableModel::DieselLitres:
        return a.use.diesel_l;
    case FleetTableModel::DieselTWh:
        return a.use.diesel_kWh * 1e-9;
    case FleetTableModel::HvoLitres:
        return a.use.hvo_l;
    case FleetTableModel::HvoTWh:
        return a.use.hvo_kWh * 1e-9;
    case FleetTableModel::GridTWh:
        return a.use.grid_kWh * 1e-9;
    case FleetTableModel::H2Tonnes:
        return a.use.h2_kg * 1e-3;
    case FleetTableModel::H2TWh:
        return a.use.h2_kWh * 1e-9;
    case FleetTableModel::Co2Fossil:
        return a.use.co2_fossil_kg * 1e-3;
    case FleetTableModel::Co2Biogenic:
        return a.use.co2_biogenic_kg * 1e-3;
    default:
        return std::nan("");
    }
}

bool isEnergy(int column) {
    return column == FleetTableModel::DieselTWh || column == FleetTableModel::HvoTWh ||
           column == FleetTableModel::GridTWh || column == FleetTableModel::H2TWh;
}

} // namespace

FleetTableModel::FleetTableModel(FleetDocument* doc, QObject* parent)
    : QAbstractTableModel(parent)
    , doc_(doc) {
    connect(doc_, &FleetDocument::changed, this, [this] {
        beginResetModel();
        endResetModel();
    });
}

int FleetTableModel::classAt(int row) const {
    const int classes = static_cast<int>(doc_->result().classes.size());
    return row >= 0 && row < classes ? row : -1;
}

int FleetTableModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() || !doc_->isLoaded())
        return 0;
    const fleet::FleetResult& r = doc_->result();
    return r.classes.empty() ? 0 : static_cast<int>(r.classes.size() + r.categories.size() + 1);
}

int FleetTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant FleetTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const fleet::FleetResult& r = doc_->result();
    const fleet::Scenario& s = doc_->scenario();
    const int row = index.row(), col = index.column();
    const int classes = static_cast<int>(r.classes.size());
    const int categories = static_cast<int>(r.categories.size());
    const bool isClass = row < classes;
    const bool isTotal = row == classes + categories;
    const fleet::Annual& a = isClass   ? r.classes[static_cast<std::size_t>(row)].annual
                             : isTotal ? r.total
                                       : r.category_annual[static_cast<std::size_t>(row - classes)];
    if (role == Qt::FontRole && !isClass) {
        QFont f;
        f.setBold(true);
        return f;
    }
    if (role == Qt::TextAlignmentRole)
        return col <= Category ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                               : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && isClass && col == Name)
        return QString::fromStdString(s.classes[static_cast<std::size_t>(row)].note);
    if (role == Qt::ToolTipRole && isClass && (col == Machines || col == HoursPerYear))
        return tr("Double-click to edit (undoable)");
    if (role != Qt::DisplayRole && role != Qt::EditRole && role != Qt::UserRole)
        return {};
    if (col == Name) {
        if (isClass)
            return QString::fromStdString(s.classes[static_cast<std::size_t>(row)].id);
        return isTotal ? tr("Total")
                       : tr("Σ %1").arg(QString::fromStdString(
                             r.categories[static_cast<std::size_t>(row - classes)]));
    }
    if (col == Category)
        return isClass ? QString::fromStdString(s.classes[static_cast<std::size_t>(row)].category)
                       : QString();
    if (col == HoursPerYear) {
        if (!isClass)
            return {};
        const double h = s.classes[static_cast<std::size_t>(row)].hours_per_year;
        return role == Qt::DisplayRole ? QLocale().toString(h, 'g', 10) : QVariant(h);
    }
    const double v = annualValue(a, col);
    if (role != Qt::DisplayRole)
        return v;
    if (isEnergy(col))
        return QLocale().toString(v, 'f', v != 0 && std::fabs(v) < 0.01 ? 5 : 3);
    return QLocale().toString(v, 'f', 0);
}

QVariant FleetTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Name:
        return tr("Class");
    case Category:
        return tr("Category");
    case Machines:
        return tr("Machines");
    case HoursPerYear:
        return tr("Hours per year [h]");
    case OperatingHours:
        return tr("Operating hours [h]");
    case DieselLitres:
        return tr("Diesel [l]");
    case DieselTWh:
        return tr("Diesel [TWh]");
    case HvoLitres:
        return tr("HVO [l]");
    case HvoTWh:
        return tr("HVO [TWh]");
    case GridTWh:
        return tr("Grid [TWh]");
    case H2Tonnes:
        return tr("H₂ [t]");
    case H2TWh:
        return tr("H₂ [TWh]");
    case Co2Fossil:
        return tr("CO₂ fossil [t]");
    case Co2Biogenic:
        return tr("CO₂ biogenic [t]");
    default:
        return {};
    }
}

Qt::ItemFlags FleetTableModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (classAt(index.row()) >= 0 && (index.column() == Machines || index.column() == HoursPerYear))
        f |= Qt::ItemIsEditable;
    return f;
}

bool FleetTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    const int ci = classAt(index.row());
    if (role != Qt::EditRole || ci < 0)
        return false;
    bool ok = false;
    const double v = value.toString().isEmpty() ? value.toDouble(&ok)
                                                : QLocale().toDouble(value.toString(), &ok);
    double x = ok ? v : value.toDouble(&ok);
    fleet::FleetClass c = doc_->scenario().classes[static_cast<std::size_t>(ci)];
    const QString id = QString::fromStdString(c.id);
    if (!ok || !std::isfinite(x) || x < 0) {
        emit editRefused(tr("%1: enter a number ≥ 0").arg(id));
        return false;
    }
    QString text;
    if (index.column() == Machines) {
        if (x == c.count)
            return false;
        c.count = x;
        text = tr("Set machines of %1 to %2").arg(id, QLocale().toString(x, 'g', 10));
    } else if (index.column() == HoursPerYear) {
        if (x == c.hours_per_year)
            return false;
        c.hours_per_year = x;
        text = tr("Set hours per year of %1 to %2 h").arg(id, QLocale().toString(x, 'g', 10));
    } else {
        return false;
    }
    const QString why = doc_->editClass(ci, c, text);
    if (!why.isEmpty()) {
        emit editRefused(why);
        return false;
    }
    return true;
}

} // namespace lpg::ui
