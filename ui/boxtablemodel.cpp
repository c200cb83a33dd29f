#include "boxtablemodel.h"

#include "plandocument.h"
#include "setmachinecommand.h"
#include "units.h"

#include "machines/machine.h"

#include <cmath>

namespace lpg::ui {

BoxTableModel::BoxTableModel(PlanDocument* document, int parameter, QObject* parent)
    : QAbstractTableModel(parent)
    , document_(document)
    , parameter_(parameter) {
    rows_ = currentCount();
    connect(document_, &PlanDocument::machineChanged, this, &BoxTableModel::machineChanged);
}

int BoxTableModel::currentCount() const {
    const Machine* m = document_->machine();
    if (!m || parameter_ < 0 || parameter_ >= static_cast<int>(m->parameterSpecs().size()) ||
        m->parameterSpecs()[static_cast<std::size_t>(parameter_)].type != ParamType::Boxes)
        return 0;
    return static_cast<int>(m->boxes(static_cast<std::size_t>(parameter_)).size());
}

void BoxTableModel::machineChanged() {
    const int n = currentCount();
    if (n != rows_) {
        beginResetModel();
        rows_ = n;
        endResetModel();
    } else if (rows_ > 0) {
        emit dataChanged(index(0, 0), index(rows_ - 1, columnCount() - 1));
    }
}

int BoxTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : rows_;
}

int BoxTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : column(Column::Count);
}

QVariant BoxTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rows_ || index.row() >= currentCount())
        return {};
    const Box b = document_->machine()->boxes(
        static_cast<std::size_t>(parameter_))[static_cast<std::size_t>(index.row())];
    const auto c = static_cast<Column>(index.column());
    auto number = [&](double v) -> QVariant {
        if (role == Qt::EditRole)
            return v;
        return formatQuantity(v, c == Column::Mass ? QStringLiteral("kg") : QStringLiteral("m"));
    };
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        switch (c) {
        case Column::Name:
            return QString::fromStdString(b.name);
        case Column::Mass:
            return number(b.mass);
        case Column::Length:
            return number(b.length);
        case Column::Width:
            return number(b.width);
        case Column::Offset:
            return number(b.d);
        case Column::Count:
            break;
        }
    }
    if (role == Qt::TextAlignmentRole && c != Column::Name)
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant BoxTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation == Qt::Vertical)
        return role == Qt::DisplayRole ? QVariant(section + 1) : QVariant();
    if (role == Qt::DisplayRole) {
        switch (static_cast<Column>(section)) {
        case Column::Name:
            return tr("Block");
        case Column::Mass:
            return tr("Mass\n[kg]");
        case Column::Length:
            return tr("Length\n[m]");
        case Column::Width:
            return tr("Width\n[m]");
        case Column::Offset:
            return tr("d\n[m]");
        case Column::Count:
            break;
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (static_cast<Column>(section)) {
        case Column::Name:
            return tr("Name of the block (upper frame, counterweight …)");
        case Column::Mass:
            return tr("Mass of the block [kg], ≥ 0");
        case Column::Length:
            return tr("Extent along the boom direction [m], ≥ 0");
        case Column::Width:
            return tr("Extent across [m], ≥ 0");
        case Column::Offset:
            return tr("Signed distance of the block's centre from the slew axis [m]; negative = "
                      "behind the axis");
        case Column::Count:
            break;
        }
    }
    return {};
}

Qt::ItemFlags BoxTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid())
        return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable;
}

bool BoxTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || role != Qt::EditRole || index.row() >= currentCount())
        return false;
    const Machine* m = document_->machine();
    const auto p = static_cast<std::size_t>(parameter_);
    std::vector<Box> boxes = m->boxes(p);
    Box& b = boxes[static_cast<std::size_t>(index.row())];
    const auto c = static_cast<Column>(index.column());
    if (c == Column::Name) {
        const std::string name = value.toString().trimmed().toStdString();
        if (name.empty())
            return false;
        b.name = name;
    } else {
        bool ok = false;
        const double v = value.toDouble(&ok);
        if (!ok || !std::isfinite(v) || (c != Column::Offset && v < 0))
            return false;
        (c == Column::Mass     ? b.mass
         : c == Column::Length ? b.length
         : c == Column::Width  ? b.width
                               : b.d) = v;
    }
    if (boxes == m->boxes(p))
        return true;
    std::unique_ptr<Machine> edited = m->clone();
    edited->setBoxes(p, std::move(boxes));
    document_->undoStack()->push(new SetMachineCommand(
        document_,
        withMachine(document_->machineRef(), std::shared_ptr<const Machine>(std::move(edited))),
        tr("Change block %1").arg(index.row() + 1),
        QStringLiteral("boxes/%1/%2/%3").arg(parameter_).arg(index.row()).arg(index.column())));
    return true;
}

void BoxTableModel::addBox() {
    const Machine* m = document_->machine();
    if (!m || parameter_ < 0 || parameter_ >= static_cast<int>(m->parameterSpecs().size()) ||
        m->parameterSpecs()[static_cast<std::size_t>(parameter_)].type != ParamType::Boxes)
        return;
    const auto p = static_cast<std::size_t>(parameter_);
    std::vector<Box> boxes = m->boxes(p);
    boxes.push_back({tr("block %1").arg(boxes.size() + 1).toStdString(), 1000, 1, 1, 0});
    std::unique_ptr<Machine> edited = m->clone();
    edited->setBoxes(p, std::move(boxes));
    document_->undoStack()->push(new SetMachineCommand(
        document_,
        withMachine(document_->machineRef(), std::shared_ptr<const Machine>(std::move(edited))),
        tr("Add upper-carriage block")));
}

void BoxTableModel::removeBox(int row) {
    const Machine* m = document_->machine();
    if (!m || row < 0 || row >= currentCount())
        return;
    const auto p = static_cast<std::size_t>(parameter_);
    std::vector<Box> boxes = m->boxes(p);
    boxes.erase(boxes.begin() + row);
    std::unique_ptr<Machine> edited = m->clone();
    edited->setBoxes(p, std::move(boxes));
    document_->undoStack()->push(new SetMachineCommand(
        document_,
        withMachine(document_->machineRef(), std::shared_ptr<const Machine>(std::move(edited))),
        tr("Remove upper-carriage block %1").arg(row + 1)));
}

} // namespace lpg::ui
