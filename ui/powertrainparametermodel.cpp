#include "powertrainparametermodel.h"

#include "plandocument.h"
#include "powertrainvariants.h"
#include "setpowertraincommand.h"
#include "units.h"

#include <QBrush>
#include <QColor>
#include <QCoreApplication>
#include <QFont>

#include <algorithm>
#include <cmath>

namespace lpg::ui {

namespace {

constexpr quintptr kGroupId = 0; //!< internalId of group rows; parameter rows: group + 1

//! Display names of the keywords of the choice parameters (the plan file keeps the keywords).
struct ChoiceName {
    const char* key;
    const char* keyword;
    const char* text;
};
constexpr ChoiceName kChoiceNames[] = {
    {"supply", "open_centre", QT_TRANSLATE_NOOP("PowertrainChoice", "Open centre")},
    {"supply", "load_sensing", QT_TRANSLATE_NOOP("PowertrainChoice", "Load sensing")},
    {"supply", "electro_hydraulic", QT_TRANSLATE_NOOP("PowertrainChoice", "Electro-hydraulic")},
    {"drive", "diesel", QT_TRANSLATE_NOOP("PowertrainChoice", "Diesel engine")},
    {"drive", "hvo", QT_TRANSLATE_NOOP("PowertrainChoice", "HVO engine")},
    {"drive", "h2_engine", QT_TRANSLATE_NOOP("PowertrainChoice", "Hydrogen engine")},
    {"drive", "diesel_electric", QT_TRANSLATE_NOOP("PowertrainChoice", "Diesel-electric")},
    {"drive", "battery", QT_TRANSLATE_NOOP("PowertrainChoice", "Battery")},
    {"drive", "grid", QT_TRANSLATE_NOOP("PowertrainChoice", "Grid (cable)")},
    {"drive", "fuel_cell", QT_TRANSLATE_NOOP("PowertrainChoice", "Fuel cell")},
    {"fuel", "diesel", QT_TRANSLATE_NOOP("PowertrainChoice", "Diesel")},
    {"fuel", "gas_oil", QT_TRANSLATE_NOOP("PowertrainChoice", "Gas oil")},
    {"fuel", "hvo", QT_TRANSLATE_NOOP("PowertrainChoice", "HVO")},
    {"fuel", "h2", QT_TRANSLATE_NOOP("PowertrainChoice", "Hydrogen")},
    {"engine.speed", "constant", QT_TRANSLATE_NOOP("PowertrainChoice", "Constant speed")},
    {"engine.speed", "droop", QT_TRANSLATE_NOOP("PowertrainChoice", "Droop")},
    {"pump.drive", "constant_speed", QT_TRANSLATE_NOOP("PowertrainChoice", "Constant speed")},
    {"pump.drive", "variable_speed", QT_TRANSLATE_NOOP("PowertrainChoice", "Variable speed")},
    {"battery.chemistry", "lfp", QT_TRANSLATE_NOOP("PowertrainChoice", "LFP")},
    {"battery.chemistry", "nmc", QT_TRANSLATE_NOOP("PowertrainChoice", "NMC")},
    {"battery.chemistry", "lead_acid", QT_TRANSLATE_NOOP("PowertrainChoice", "Lead-acid")},
};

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

const pt::PowertrainParam& paramOf(int i) {
    return pt::powertrainParams()[static_cast<std::size_t>(i)];
}

} // namespace

PowertrainParameterModel::PowertrainParameterModel(PlanDocument* document, QObject* parent)
    : QAbstractItemModel(parent)
    , document_(document)
    , variants_(std::make_unique<PowertrainVariants>(PowertrainVariants::of(*document))) {
    const auto params = pt::powertrainParams();
    for (std::size_t i = 0; i < params.size(); ++i) {
        const std::string_view group = params[i].spec.group;
        auto it = std::find_if(groups_.begin(), groups_.end(),
                               [group](const Group& g) { return g.name == group; });
        if (it == groups_.end())
            it = groups_.insert(groups_.end(), Group{group, {}});
        it->params.push_back(static_cast<int>(i));
    }
    shown_ = variants_->ok();
    for (auto signal : {&PlanDocument::powertrainChanged, &PlanDocument::machineChanged,
                        &PlanDocument::planReset})
        connect(document_, signal, this, &PowertrainParameterModel::refresh);
    connect(document_, &PlanDocument::computationChanged, this,
            &PowertrainParameterModel::emitAllChanged);
}

PowertrainParameterModel::~PowertrainParameterModel() = default;

QString PowertrainParameterModel::labelText(const pt::PowertrainParam& p) {
    return QCoreApplication::translate("PowertrainParameter", std::string(p.spec.label).c_str());
}

QString PowertrainParameterModel::groupText(std::string_view group) {
    return QCoreApplication::translate("PowertrainParameterGroup", std::string(group).c_str());
}

QString PowertrainParameterModel::autoText() {
    return tr("auto");
}

QString PowertrainParameterModel::choiceText(std::string_view key, std::string_view keyword) {
    for (const ChoiceName& c : kChoiceNames)
        if (key == c.key && keyword == c.keyword)
            return QCoreApplication::translate("PowertrainChoice", c.text);
    return toQString(keyword);
}

QString PowertrainParameterModel::supplyText(pt::Supply s) {
    return choiceText("supply", pt::supplyName(s));
}

QString PowertrainParameterModel::driveText(pt::Drive d) {
    return choiceText("drive", pt::driveName(d));
}

QString PowertrainParameterModel::toolTipText(const pt::PowertrainParam& p) {
    const ParamSpec& spec = p.spec;
    QStringList lines;
    lines << QStringLiteral("<b>%1</b>").arg(labelText(p).toHtmlEscaped());
    if (!spec.help.empty())
        lines << QCoreApplication::translate("PowertrainParameterHelp",
                                             std::string(spec.help).c_str())
                     .toHtmlEscaped();
    QStringList facts;
    if (!spec.symbol.empty())
        facts << tr("symbol %1").arg(toQString(spec.symbol));
    if (spec.type == ParamType::Number) {
        facts << (spec.unit.empty() ? tr("no unit") : tr("unit %1").arg(unitText(spec.unit)));
        facts << tr("valid %1").arg(rangeText(spec));
        if (PowertrainVariants::isAutoKey(spec.key))
            facts << tr("0 = auto");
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

void PowertrainParameterModel::setVariant(int index) {
    if (index == variant_)
        return;
    variant_ = index;
    emitAllChanged();
}

void PowertrainParameterModel::emitAllChanged() {
    if (!shown_)
        return;
    for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
        const QModelIndex gi = index(g, 0);
        emit dataChanged(index(0, 0, gi), index(rowCount(gi) - 1, columnCount() - 1, gi));
    }
}

bool PowertrainParameterModel::shown() const {
    return shown_ && variant_ >= 0 && variant_ < variants_->count();
}

void PowertrainParameterModel::refresh() {
    auto next = std::make_unique<PowertrainVariants>(PowertrainVariants::of(*document_));
    const bool show = next->ok();
    const int variant = std::clamp(variant_, 0, std::max(0, next->count() - 1));
    if (show != shown_) {
        beginResetModel();
        variants_ = std::move(next);
        variant_ = variant;
        shown_ = show;
        endResetModel();
    } else {
        variants_ = std::move(next);
        variant_ = variant;
        emitAllChanged();
    }
    emit variantsChanged();
}

QModelIndex PowertrainParameterModel::index(int row, int column, const QModelIndex& parent) const {
    if (row < 0 || column < 0 || column >= columnCount())
        return {};
    if (!parent.isValid())
        return row < rowCount() ? createIndex(row, column, kGroupId) : QModelIndex();
    if (parent.internalId() != kGroupId || parent.row() >= rowCount())
        return {};
    const Group& g = groups_[static_cast<std::size_t>(parent.row())];
    if (row >= static_cast<int>(g.params.size()))
        return {};
    return createIndex(row, column, static_cast<quintptr>(parent.row()) + 1);
}

QModelIndex PowertrainParameterModel::parent(const QModelIndex& child) const {
    if (!child.isValid() || child.internalId() == kGroupId)
        return {};
    return createIndex(static_cast<int>(child.internalId() - 1), 0, kGroupId);
}

int PowertrainParameterModel::rowCount(const QModelIndex& parent) const {
    if (!shown_)
        return 0;
    if (!parent.isValid())
        return static_cast<int>(groups_.size());
    if (parent.internalId() != kGroupId || parent.column() != 0)
        return 0;
    return static_cast<int>(groups_[static_cast<std::size_t>(parent.row())].params.size());
}

int PowertrainParameterModel::columnCount(const QModelIndex&) const {
    return column(Column::Count);
}

int PowertrainParameterModel::parameterAt(const QModelIndex& index) const {
    if (!shown_ || !index.isValid() || index.internalId() == kGroupId)
        return -1;
    const auto g = static_cast<std::size_t>(index.internalId() - 1);
    if (g >= groups_.size() || index.row() >= static_cast<int>(groups_[g].params.size()))
        return -1;
    return groups_[g].params[static_cast<std::size_t>(index.row())];
}

const pt::PowertrainParam* PowertrainParameterModel::paramAt(const QModelIndex& index) const {
    const int p = parameterAt(index);
    return p < 0 ? nullptr : &paramOf(p);
}

QModelIndex PowertrainParameterModel::indexOfKey(const QString& key, Column c) const {
    const int p = pt::findPowertrainParam(key.toStdString());
    if (!shown_ || p < 0)
        return {};
    for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
        const auto& params = groups_[static_cast<std::size_t>(g)].params;
        const auto it = std::find(params.begin(), params.end(), p);
        if (it != params.end())
            return index(static_cast<int>(it - params.begin()), column(c), index(g, 0));
    }
    return {};
}

QString PowertrainParameterModel::valueText(int param) const {
    const pt::PowertrainParam& p = paramOf(param);
    const json::Value v = PowertrainVariants::paramValue(p, variants_->variant(variant_));
    if (p.spec.type == ParamType::Choice)
        return choiceText(p.spec.key, v.toString());
    if (v.isString())
        return autoText();
    return formatQuantity(v.toNumber(), unitText(p.spec.unit), 6);
}

QStringList PowertrainParameterModel::messagesFor(int param, bool errorsOnly) const {
    QStringList out;
    const auto comp = document_->computation();
    if (!comp || !shown())
        return out;
    const std::string key(paramOf(param).spec.key);
    const std::string& id = variants_->variant(variant_).id;
    const std::string fields[] = {
        id + "." + key,
        variants_->isComparison() ? "compare[" + std::to_string(variant_ + 1) + "]." + key
                                  : "powertrain." + key,
    };
    for (const Message& m : comp->messages.items())
        if ((!errorsOnly || m.severity == Severity::Error) &&
            (m.field == fields[0] || m.field == fields[1]))
            out << QString::fromStdString(m.text);
    return out;
}

QVariant PowertrainParameterModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !shown())
        return {};
    if (index.internalId() == kGroupId) {
        if (index.row() >= static_cast<int>(groups_.size()))
            return {};
        if (index.column() == column(Column::Parameter) && role == Qt::DisplayRole)
            return groupText(groups_[static_cast<std::size_t>(index.row())].name);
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
    const pt::PowertrainParam& param = paramOf(p);
    const Column c = static_cast<Column>(index.column());
    switch (role) {
    case Qt::DisplayRole:
        return c == Column::Parameter ? labelText(param) : valueText(p);
    case Qt::EditRole: {
        if (c != Column::Value)
            return labelText(param);
        const json::Value v = PowertrainVariants::paramValue(param, variants_->variant(variant_));
        if (v.isString())
            return param.spec.type == ParamType::Choice ? QVariant(toQString(v.toString()))
                                                        : QVariant(0.0); // "auto"
        return v.toNumber();
    }
    case Qt::ToolTipRole: {
        QString tip = toolTipText(param);
        for (const QString& m : messagesFor(p, false))
            tip += QStringLiteral("<br><b>%1</b>").arg(m.toHtmlEscaped());
        return tip;
    }
    case ParameterIndexRole:
        return p;
    case Qt::TextAlignmentRole:
        if (c == Column::Value)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    case Qt::BackgroundRole:
        if (c == Column::Value && !messagesFor(p, true).isEmpty())
            return QBrush(QColor(0xf6, 0xc8, 0xc8));
        return {};
    case Qt::FontRole: {
        // Parameters that differ from the machine type's default powertrain are bold.
        if (c != Column::Value || !variants_->isChanged(variant_, p))
            return {};
        QFont f;
        f.setBold(true);
        return f;
    }
    default:
        return {};
    }
}

QVariant PowertrainParameterModel::headerData(int section, Qt::Orientation orientation,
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

Qt::ItemFlags PowertrainParameterModel::flags(const QModelIndex& index) const {
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (parameterAt(index) >= 0 && index.column() == column(Column::Value))
        f |= Qt::ItemIsEditable;
    return f;
}

bool PowertrainParameterModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable) || !shown())
        return false;
    const int p = parameterAt(index);
    const pt::PowertrainParam& param = paramOf(p);
    json::Value v;
    if (param.spec.type == ParamType::Choice) {
        v = json::Value(value.toString().toStdString());
    } else {
        bool ok = false;
        const double x = value.toDouble(&ok);
        if (!ok || !std::isfinite(x))
            return false;
        v = x == 0 && PowertrainVariants::isAutoKey(param.spec.key) ? json::Value("auto")
                                                                    : json::Value(x);
    }
    pt::PowertrainConfig check = variants_->variant(variant_);
    if (!PowertrainVariants::setParamValue(param, check, v))
        return false;
    PowertrainVariants::Keys keys = variants_->withParameter(variant_, p, v);
    const PowertrainVariants::Keys& now = variants_->keys();
    if (keys.powertrain == now.powertrain && keys.compare == now.compare)
        return true;
    document_->undoStack()->push(new SetPowertrainCommand(
        document_, std::move(keys.powertrain), std::move(keys.compare),
        tr("Change %1 of %2").arg(labelText(param), toQString(variants_->variant(variant_).id)),
        QString::number(variant_) + QLatin1Char('/') + toQString(param.spec.key)));
    return true;
}

} // namespace lpg::ui
