#include "fleetmixmodel.h"

#include "fleetdocument.h"
#include "json/jsonwriter.h"

#include <QLocale>

#include <cmath>

namespace lpg::ui {

std::vector<double> rescaledShares(std::vector<double> shares, std::size_t i, double value) {
    if (i >= shares.size())
        return shares;
    if (shares.size() == 1) {
        shares[0] = 1;
        return shares;
    }
    value = std::clamp(value, 0.0, 1.0);
    double others = 0;
    for (std::size_t k = 0; k < shares.size(); ++k)
        if (k != i)
            others += shares[k];
    const double rest = 1.0 - value;
    for (std::size_t k = 0; k < shares.size(); ++k) {
        if (k == i)
            continue;
        shares[k] =
            others > 0 ? shares[k] / others * rest : rest / static_cast<double>(shares.size() - 1);
    }
    shares[i] = value;
    return shares;
}

namespace {

QString powertrainText(const json::Value& v) {
    const json::Value* preset = v.find("preset");
    if (preset && preset->isString())
        return QString::fromStdString(preset->toString());
    const json::Value* supply = v.find("supply");
    const json::Value* drive = v.find("drive");
    QString s = supply && supply->isString() ? QString::fromStdString(supply->toString())
                                             : FleetMixModel::tr("default supply");
    s += QStringLiteral(" : ");
    s += drive && drive->isString() ? QString::fromStdString(drive->toString())
                                    : FleetMixModel::tr("default drive");
    return s;
}

} // namespace

FleetMixModel::FleetMixModel(FleetDocument* doc, QObject* parent)
    : QAbstractTableModel(parent)
    , doc_(doc) {
    connect(doc_, &FleetDocument::changed, this, [this] {
        beginResetModel();
        if (class_ >= static_cast<int>(doc_->scenario().classes.size()))
            class_ = -1;
        endResetModel();
    });
}

void FleetMixModel::setClassIndex(int index) {
    beginResetModel();
    class_ = index;
    endResetModel();
}

int FleetMixModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() || class_ < 0 || !doc_->isLoaded())
        return 0;
    const fleet::FleetClass& c = doc_->scenario().classes[static_cast<std::size_t>(class_)];
    return static_cast<int>(c.plans.size() + c.powertrains.size());
}

int FleetMixModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant FleetMixModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const fleet::FleetClass& c = doc_->scenario().classes[static_cast<std::size_t>(class_)];
    const int plans = static_cast<int>(c.plans.size());
    const bool isPlan = index.row() < plans;
    const std::size_t k = static_cast<std::size_t>(isPlan ? index.row() : index.row() - plans);
    if (role == Qt::TextAlignmentRole)
        return index.column() == Share ? QVariant(Qt::AlignRight | Qt::AlignVCenter)
                                       : QVariant(Qt::AlignLeft | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole) {
        if (!isPlan && index.column() == Entry)
            return QString::fromStdString(json::writeCompact(c.powertrains[k].powertrain));
        if (index.column() == Share)
            return tr("Double-click to edit; the other shares of the list are scaled so that "
                      "they sum to 100 %");
        return {};
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    const double share = isPlan ? c.plans[k].share : c.powertrains[k].share;
    switch (index.column()) {
    case Part:
        return isPlan ? tr("Plan") : tr("Powertrain");
    case Entry:
        return isPlan ? QString::fromStdString(c.plans[k].plan)
                      : powertrainText(c.powertrains[k].powertrain);
    case Share:
        return role == Qt::EditRole ? QVariant(share * 100)
                                    : QVariant(QLocale().toString(share * 100, 'f', 1));
    case Charging: {
        if (isPlan || !c.powertrains[k].charging)
            return QString();
        const fleet::Charging& ch = *c.powertrains[k].charging;
        const double start = ch.start_h.value_or(c.schedule.end_h);
        return tr("from %1 h for %2 h").arg(QLocale().toString(start, 'g', 4)).arg(ch.hours);
    }
    default:
        return {};
    }
}

QVariant FleetMixModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Part:
        return tr("Part");
    case Entry:
        return tr("Plan or powertrain");
    case Share:
        return tr("Share [%]");
    case Charging:
        return tr("Charging window");
    default:
        return {};
    }
}

Qt::ItemFlags FleetMixModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && index.column() == Share && class_ >= 0) {
        const fleet::FleetClass& c = doc_->scenario().classes[static_cast<std::size_t>(class_)];
        const bool isPlan = index.row() < static_cast<int>(c.plans.size());
        if ((isPlan ? c.plans.size() : c.powertrains.size()) > 1)
            f |= Qt::ItemIsEditable;
    }
    return f;
}

bool FleetMixModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid() || index.column() != Share || class_ < 0)
        return false;
    bool ok = false;
    double pct = value.toDouble(&ok);
    if (!ok)
        pct = QLocale().toDouble(value.toString(), &ok);
    fleet::FleetClass c = doc_->scenario().classes[static_cast<std::size_t>(class_)];
    const QString id = QString::fromStdString(c.id);
    if (!ok || !std::isfinite(pct) || pct < 0 || pct > 100) {
        emit editRefused(tr("%1: a share is a number from 0 to 100 %").arg(id));
        return false;
    }
    const int plans = static_cast<int>(c.plans.size());
    const bool isPlan = index.row() < plans;
    const std::size_t k = static_cast<std::size_t>(isPlan ? index.row() : index.row() - plans);
    std::vector<double> shares;
    if (isPlan)
        for (const fleet::PlanShare& p : c.plans)
            shares.push_back(p.share);
    else
        for (const fleet::PowertrainShare& p : c.powertrains)
            shares.push_back(p.share);
    if (pct / 100 == shares[k])
        return false;
    shares = rescaledShares(shares, k, pct / 100);
    for (std::size_t i = 0; i < shares.size(); ++i)
        (isPlan ? c.plans[i].share : c.powertrains[i].share) = shares[i];
    const QString entry = data(this->index(index.row(), Entry)).toString();
    const QString why = doc_->editClass(
        class_, c,
        tr("Set share of %1 in %2 to %3 %").arg(entry, id, QLocale().toString(pct, 'g', 6)));
    if (!why.isEmpty()) {
        emit editRefused(why);
        return false;
    }
    return true;
}

} // namespace lpg::ui
