#include "machineparametermodel.h"

#include "plandocument.h"
#include "setmachinecommand.h"
#include "units.h"

#include "machines/machine.h"

#include <QBrush>
#include <QColor>
#include <QCoreApplication>
#include <QFont>

#include <algorithm>
#include <cmath>

namespace lpg::ui {

namespace {

using Column = MachineParameterModel::Column;

constexpr quintptr kGroupId = 0; //!< internalId of group rows; parameter rows: group + 1

//! Groups in the order an engineer reads a machine; groups not listed follow in spec order.
const char* const kGroupOrder[] = {"Geometry", "Masses", "Cylinders", "Upper carriage",
                                   "Swing",    "Drive",  "Limits",    "Default pose"};

QString rangeText(const ParamSpec& s) {
    auto bound = [](double v) { return formatNumber(v, 9); };
    const QString lo = std::isfinite(s.min) ? bound(s.min) : QStringLiteral("−∞");
    const QString hi = std::isfinite(s.max) ? bound(s.max) : QStringLiteral("∞");
    const bool loOpen = s.min_open || !std::isfinite(s.min);
    const bool hiOpen = s.max_open || !std::isfinite(s.max);
    return QStringLiteral("%1%2, %3%4")
        .arg(loOpen ? QStringLiteral("(") : QStringLiteral("["), lo, hi,
             hiOpen ? QStringLiteral(")") : QStringLiteral("]"));
}

} // namespace

MachineParameterModel::MachineParameterModel(PlanDocument* document, QObject* parent)
    : QAbstractItemModel(parent)
    , document_(document) {
    rebuild();
    connect(document_, &PlanDocument::machineChanged, this, &MachineParameterModel::machineChanged);
    connect(document_, &PlanDocument::computationChanged, this,
            &MachineParameterModel::machineChanged);
}

QString MachineParameterModel::labelText(const ParamSpec& spec, const Machine* machine) {
    return machineText("MachineParameter", spec.label, machine);
}

QString MachineParameterModel::groupText(const QString& group, const Machine* machine) {
    return machineText("MachineParameterGroup", group.toStdString(), machine);
}

QString MachineParameterModel::toolTipText(const ParamSpec& spec, const Machine* machine) {
    QStringList lines;
    lines << QStringLiteral("<b>%1</b>").arg(labelText(spec, machine).toHtmlEscaped());
    if (!spec.help.empty())
        lines << QCoreApplication::translate("MachineParameterHelp", std::string(spec.help).c_str())
                     .toHtmlEscaped();
    QStringList facts;
    if (!spec.symbol.empty())
        facts << tr("symbol %1").arg(toQString(spec.symbol));
    if (spec.type == ParamType::Number) {
        facts << (spec.unit.empty() ? tr("no unit") : tr("unit %1").arg(unitText(spec.unit)));
        facts << tr("valid %1").arg(rangeText(spec)) +
                     (spec.integer ? tr(", whole numbers") : QString());
    } else if (spec.type == ParamType::Choice) {
        QStringList choices;
        for (std::string_view c : spec.choices)
            choices << toQString(c);
        facts << tr("one of %1").arg(choices.join(QStringLiteral(", ")));
    }
    facts << tr("key %1").arg(toQString(spec.key));
    lines << facts.join(QStringLiteral(" · ")).toHtmlEscaped();
    return lines.join(QStringLiteral("<br>"));
}

void MachineParameterModel::rebuild() {
    groups_.clear();
    const Machine* m = document_->machine();
    layoutKey_ = m ? static_cast<const void*>(m->parameterSpecs().data()) : nullptr;
    if (!m)
        return;
    const auto specs = m->parameterSpecs();
    auto groupFor = [this](const QString& name) -> Group& {
        for (Group& g : groups_)
            if (g.name == name)
                return g;
        groups_.push_back({name, {}});
        return groups_.back();
    };
    for (const char* name : kGroupOrder)
        for (const ParamSpec& s : specs)
            if (s.group == name) {
                groupFor(QString::fromLatin1(name));
                break;
            }
    for (std::size_t i = 0; i < specs.size(); ++i)
        groupFor(toQString(specs[i].group)).params.push_back(static_cast<int>(i));
}

void MachineParameterModel::machineChanged() {
    const Machine* m = document_->machine();
    const void* key = m ? static_cast<const void*>(m->parameterSpecs().data()) : nullptr;
    if (key != layoutKey_) {
        beginResetModel();
        rebuild();
        endResetModel();
        return;
    }
    for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
        const QModelIndex gi = index(g, 0);
        const int n = rowCount(gi);
        if (n > 0)
            emit dataChanged(index(0, 0, gi), index(n - 1, columnCount() - 1, gi));
    }
}

QModelIndex MachineParameterModel::index(int row, int column, const QModelIndex& parent) const {
    if (row < 0 || column < 0 || column >= columnCount())
        return {};
    if (!parent.isValid())
        return row < static_cast<int>(groups_.size()) ? createIndex(row, column, kGroupId)
                                                      : QModelIndex();
    if (parent.internalId() != kGroupId || parent.row() >= static_cast<int>(groups_.size()))
        return {};
    const Group& g = groups_[static_cast<std::size_t>(parent.row())];
    if (row >= static_cast<int>(g.params.size()))
        return {};
    return createIndex(row, column, static_cast<quintptr>(parent.row()) + 1);
}

QModelIndex MachineParameterModel::parent(const QModelIndex& child) const {
    if (!child.isValid() || child.internalId() == kGroupId)
        return {};
    return createIndex(static_cast<int>(child.internalId() - 1), 0, kGroupId);
}

int MachineParameterModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid())
        return static_cast<int>(groups_.size());
    if (parent.internalId() != kGroupId || parent.column() != 0)
        return 0;
    return static_cast<int>(groups_[static_cast<std::size_t>(parent.row())].params.size());
}

int MachineParameterModel::columnCount(const QModelIndex&) const {
    return column(Column::Count);
}

int MachineParameterModel::parameterAt(const QModelIndex& index) const {
    if (!index.isValid() || index.internalId() == kGroupId)
        return -1;
    const auto g = static_cast<std::size_t>(index.internalId() - 1);
    if (g >= groups_.size() || index.row() >= static_cast<int>(groups_[g].params.size()))
        return -1;
    return groups_[g].params[static_cast<std::size_t>(index.row())];
}

const ParamSpec* MachineParameterModel::specAt(const QModelIndex& index) const {
    const int p = parameterAt(index);
    const Machine* m = document_->machine();
    if (p < 0 || !m)
        return nullptr;
    return &m->parameterSpecs()[static_cast<std::size_t>(p)];
}

QModelIndex MachineParameterModel::indexOfKey(const QString& key, Column c) const {
    const Machine* m = document_->machine();
    if (!m)
        return {};
    const int p = m->findParameter(key.toStdString());
    for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
        const auto& params = groups_[static_cast<std::size_t>(g)].params;
        const auto it = std::find(params.begin(), params.end(), p);
        if (it != params.end())
            return index(static_cast<int>(it - params.begin()), column(c), index(g, 0));
    }
    return {};
}

QString MachineParameterModel::valueText(const Machine& machine, int param) const {
    const ParamSpec& s = machine.parameterSpecs()[static_cast<std::size_t>(param)];
    const auto i = static_cast<std::size_t>(param);
    switch (s.type) {
    case ParamType::Number:
        return formatQuantity(machine.number(i), unitText(s.unit), 6);
    case ParamType::Choice:
        return QString::fromStdString(machine.choice(i));
    case ParamType::Boxes: {
        const std::vector<Box> boxes = machine.boxes(i);
        double mass = 0;
        for (const Box& b : boxes)
            mass += b.mass;
        return tr("%n block(s), %1", nullptr, static_cast<int>(boxes.size()))
            .arg(formatQuantity(mass, QStringLiteral("kg")));
    }
    }
    return {};
}

QVariant MachineParameterModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid())
        return {};
    const Machine* m = document_->machine();
    if (!m)
        return {};
    if (index.internalId() == kGroupId) {
        if (index.row() >= static_cast<int>(groups_.size()))
            return {};
        if (index.column() == column(Column::Parameter) && role == Qt::DisplayRole)
            return groupText(groups_[static_cast<std::size_t>(index.row())].name,
                             document_->machine());
        if (role == Qt::FontRole) {
            QFont f;
            f.setBold(true);
            return f;
        }
        return {};
    }
    const int p = parameterAt(index);
    if (p < 0)
        return {};
    const ParamSpec& s = m->parameterSpecs()[static_cast<std::size_t>(p)];
    const Column c = static_cast<Column>(index.column());
    switch (role) {
    case Qt::DisplayRole:
        switch (c) {
        case Column::Parameter:
            return labelText(s, document_->machine());
        case Column::Value:
            return valueText(*m, p);
        case Column::Count:
            break;
        }
        return {};
    case Qt::EditRole:
        if (c != Column::Value)
            return data(index, Qt::DisplayRole);
        if (s.type == ParamType::Number)
            return m->number(static_cast<std::size_t>(p));
        if (s.type == ParamType::Choice)
            return QString::fromStdString(m->choice(static_cast<std::size_t>(p)));
        return valueText(*m, p);
    case Qt::ToolTipRole: {
        QString tip = toolTipText(s, document_->machine());
        if (const auto comp = document_->computation()) {
            const std::string field = "machine." + std::string(s.key);
            for (const Message& msg : comp->messages.items())
                if (msg.field == field)
                    tip += QStringLiteral("<br><b>%1</b>")
                               .arg(QString::fromStdString(msg.text).toHtmlEscaped());
        }
        return tip;
    }
    case ParameterIndexRole:
        return p;
    case Qt::TextAlignmentRole:
        if (c == Column::Value)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    case Qt::BackgroundRole: {
        if (c != Column::Value)
            return {};
        if (const auto comp = document_->computation()) {
            const std::string field = "machine." + std::string(s.key);
            for (const Message& msg : comp->messages.items())
                if (msg.field == field && msg.severity == Severity::Error)
                    return QBrush(QColor(0xf6, 0xc8, 0xc8));
        }
        return {};
    }
    case Qt::FontRole: {
        // Parameters that differ from the preset are shown in bold.
        const Machine* base = document_->machineRef().base.get();
        if (!base || c != Column::Value || &base->type() != &m->type())
            return {};
        const auto i = static_cast<std::size_t>(p);
        bool changed = false;
        switch (s.type) {
        case ParamType::Number:
            changed = base->number(i) != m->number(i);
            break;
        case ParamType::Choice:
            changed = base->choice(i) != m->choice(i);
            break;
        case ParamType::Boxes:
            changed = base->boxes(i) != m->boxes(i);
            break;
        }
        if (!changed)
            return {};
        QFont f;
        f.setBold(true);
        return f;
    }
    default:
        return {};
    }
}

QVariant MachineParameterModel::headerData(int section, Qt::Orientation orientation,
                                           int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (static_cast<Column>(section)) {
    case Column::Parameter:
        return tr("Parameter");
    case Column::Value:
        return tr("Value");
    case Column::Count:
        break;
    }
    return {};
}

Qt::ItemFlags MachineParameterModel::flags(const QModelIndex& index) const {
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    const ParamSpec* s = specAt(index);
    if (s && index.column() == column(Column::Value) && s->type != ParamType::Boxes)
        f |= Qt::ItemIsEditable; // blocks are edited in their own table
    return f;
}

bool MachineParameterModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable))
        return false;
    const Machine* m = document_->machine();
    const int p = parameterAt(index);
    if (!m || p < 0)
        return false;
    const ParamSpec& s = m->parameterSpecs()[static_cast<std::size_t>(p)];
    const auto i = static_cast<std::size_t>(p);
    std::unique_ptr<Machine> edited = m->clone();
    if (s.type == ParamType::Number) {
        bool ok = false;
        const double v = value.toDouble(&ok);
        if (!ok || !std::isfinite(v))
            return false;
        if (v == m->number(i))
            return true;
        edited->setNumber(i, v);
    } else {
        const std::string v = value.toString().toStdString();
        if (std::find(s.choices.begin(), s.choices.end(), v) == s.choices.end())
            return false;
        if (v == m->choice(i))
            return true;
        edited->setChoice(i, v);
    }
    document_->undoStack()->push(new SetMachineCommand(
        document_,
        withMachine(document_->machineRef(), std::shared_ptr<const Machine>(std::move(edited))),
        tr("Change %1").arg(labelText(s, document_->machine())), toQString(s.key)));
    return true;
}

} // namespace lpg::ui
