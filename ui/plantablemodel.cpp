#include "plantablemodel.h"

#include "checkmessagemodel.h"
#include "inserttaskscommand.h"
#include "plandocument.h"
#include "taskclipboard.h"
#include "taskdefaults.h"
#include "units.h"

#include <QApplication>
#include <QBrush>
#include <QColor>
#include <QFont>
#include <QMimeData>
#include <QPalette>
#include <QStyle>

#include <algorithm>
#include <cmath>

namespace lpg::ui {

namespace {

using Column = PlanTableModel::Column;

//! Background tint of a cell a message is about: the severity's hue blended into the
//! palette's base colour, so the text stays readable on light and dark palettes.
QColor severityTint(Severity s) {
    QColor hue;
    switch (s) {
    case Severity::Error:
        hue = QColor(0xe0, 0x40, 0x40);
        break;
    case Severity::Warning:
        hue = QColor(0xf0, 0xa0, 0x20);
        break;
    case Severity::Adjustment:
        hue = QColor(0x40, 0x80, 0xe0);
        break;
    case Severity::Info:
        return {};
    }
    const QColor base = QApplication::palette().color(QPalette::Base);
    const double f = base.lightness() < 128 ? 0.35 : 0.25;
    return QColor::fromRgbF(static_cast<float>(base.redF() + f * (hue.redF() - base.redF())),
                            static_cast<float>(base.greenF() + f * (hue.greenF() - base.greenF())),
                            static_cast<float>(base.blueF() + f * (hue.blueF() - base.blueF())));
}

//! The check panel's icons (drawn for every severity, the same on light and dark palettes).
QIcon severityIcon(Severity s) {
    return s == Severity::Info ? QIcon() : severityDisplayIcon(s);
}

std::optional<double> toOptionalNumber(const QVariant& value, bool& ok) {
    ok = true;
    if (!value.isValid() || value.isNull())
        return std::nullopt;
    if (value.typeId() == QMetaType::QString) {
        const QString s = value.toString().trimmed();
        if (s.isEmpty())
            return std::nullopt;
        const double v = s.toDouble(&ok);
        if (!ok || !std::isfinite(v)) {
            ok = false;
            return std::nullopt;
        }
        return v;
    }
    const double v = value.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        ok = false;
        return std::nullopt;
    }
    return v;
}

} // namespace

PlanTableModel::PlanTableModel(PlanDocument* document, QObject* parent)
    : QAbstractTableModel(parent)
    , document_(document) {
    connect(document_, &PlanDocument::planAboutToBeReset, this, [this] { beginResetModel(); });
    connect(document_, &PlanDocument::planReset, this, [this] { endResetModel(); });
    connect(document_, &PlanDocument::taskChanged, this,
            [this](int row) { emit dataChanged(index(row, 0), index(row, columnCount() - 1)); });
    connect(document_, &PlanDocument::tasksAboutToBeInserted, this,
            [this](int first, int last) { beginInsertRows({}, first, last); });
    connect(document_, &PlanDocument::tasksInserted, this, [this] {
        endInsertRows();
        allDataChanged(); // the task numbers below changed
    });
    connect(document_, &PlanDocument::tasksAboutToBeRemoved, this,
            [this](int first, int last) { beginRemoveRows({}, first, last); });
    connect(document_, &PlanDocument::tasksRemoved, this, [this] {
        endRemoveRows();
        allDataChanged();
    });
    connect(document_, &PlanDocument::taskAboutToBeMoved, this, [this](int from, int to) {
        // Qt's destination row is the row *before which* the item lands, in the old numbering.
        beginMoveRows({}, from, from, {}, to > from ? to + 1 : to);
    });
    connect(document_, &PlanDocument::taskMoved, this, [this] {
        endMoveRows();
        allDataChanged();
    });
    connect(document_, &PlanDocument::machineChanged, this, &PlanTableModel::allDataChanged);
    connect(document_, &PlanDocument::computationChanged, this, &PlanTableModel::allDataChanged);
}

void PlanTableModel::allDataChanged() {
    if (rowCount() > 0)
        emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

int PlanTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : document_->taskCount();
}

int PlanTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : column(Column::Count);
}

const TaskKind* PlanTableModel::taskKind(int row) const {
    const Machine* m = document_->machine();
    if (!m || row < 0 || row >= document_->taskCount())
        return nullptr;
    return m->findTaskKind(document_->task(row).name);
}

std::optional<DofKind> PlanTableModel::dofKind(int row) const {
    const TaskKind* k = taskKind(row);
    const Machine* m = document_->machine();
    if (!k || !m || k->dof < 0 || k->dof >= static_cast<int>(m->dofs().size()))
        return std::nullopt;
    return m->dofs()[static_cast<std::size_t>(k->dof)].kind;
}

QString PlanTableModel::rowUnit(int row, int derivative) const {
    const auto kind = dofKind(row);
    return kind ? dofUnitText(*kind, derivative) : QString();
}

std::optional<TaskField> PlanTableModel::fieldOf(Column c) {
    switch (c) {
    case Column::Task:
        return TaskField::Name;
    case Column::Start:
        return TaskField::Start;
    case Column::Duration:
        return TaskField::Duration;
    case Column::From:
        return TaskField::ValueIni;
    case Column::To:
        return TaskField::ValueFin;
    case Column::VelocityMax:
        return TaskField::VelocityMax;
    case Column::Ramp:
        return TaskField::Ramp;
    case Column::Load:
        return TaskField::Load;
    case Column::Repeats:
        return TaskField::Repeats;
    default:
        return std::nullopt;
    }
}

QString PlanTableModel::planKeyOf(Column c) {
    switch (c) {
    case Column::Task:
        return QStringLiteral("task");
    case Column::Start:
        return QStringLiteral("time_ini");
    case Column::Duration:
        return QStringLiteral("duration");
    case Column::From:
        return QStringLiteral("value_ini");
    case Column::To:
        return QStringLiteral("value_fin");
    case Column::VelocityMax:
        return QStringLiteral("velocity_max");
    case Column::Ramp:
        return QString::fromUtf8(kRampKey.data(), static_cast<qsizetype>(kRampKey.size()));
    case Column::Load:
        return QStringLiteral("load");
    case Column::Repeats:
        return QStringLiteral("task_repeats");
    default:
        return {};
    }
}

std::vector<const Message*> PlanTableModel::messagesOf(int row, const QString& key) const {
    std::vector<const Message*> out;
    const auto c = document_->computation();
    if (!c)
        return out;
    const std::string k = key.toStdString();
    for (const Message& m : c->messages.items())
        if (m.task == row && (key.isEmpty() || m.field == k))
            out.push_back(&m);
    return out;
}

QString PlanTableModel::statusToolTip(int row) const {
    QStringList lines;
    for (const Message* m : messagesOf(row))
        lines << QStringLiteral("%1: %2").arg(severityDisplayName(m->severity),
                                              QString::fromStdString(m->text));
    if (lines.isEmpty())
        return tr("No plan-check messages for this task.");
    return lines.join(QLatin1Char('\n'));
}

QVariant PlanTableModel::editData(int row, Column c) const {
    const Task& t = document_->task(row);
    auto opt = [](const std::optional<double>& v) { return v ? QVariant(*v) : QVariant(); };
    switch (c) {
    case Column::Task:
        return QString::fromStdString(t.name);
    case Column::Start:
        if (t.start == StartMode::Absolute)
            return t.time_ini_s;
        return toQString(startKeyword(t.start));
    case Column::Duration:
        return opt(t.duration_s);
    case Column::From:
        return opt(t.value_ini);
    case Column::To:
        return opt(t.value_fin);
    case Column::VelocityMax:
        return opt(t.velocity_max);
    case Column::Ramp:
        return opt(t.ramp);
    case Column::Load:
        return opt(t.load_kg);
    case Column::Repeats:
        return t.repeats;
    default:
        return displayData(row, c);
    }
}

QVariant PlanTableModel::displayData(int row, Column c) const {
    const Task& t = document_->task(row);
    const TaskKind* kind = taskKind(row);
    const bool holds = kind && kind->dof < 0; // wait: no joint values
    const auto comp = document_->computation();
    const ScheduledTask* scheduled = nullptr;
    if (comp && comp->ok() && comp->schedule.tasks.size() == document_->plan().tasks.size())
        scheduled = &comp->schedule.tasks[static_cast<std::size_t>(row)];
    auto value = [&](const std::optional<double>& v, int derivative) -> QVariant {
        if (holds)
            return QStringLiteral("–");
        if (!v)
            return kind && kind->values_optional && derivative == 0 ? tr("auto") : QString();
        return formatQuantity(*v, rowUnit(row, derivative));
    };
    switch (c) {
    case Column::Task:
        return kind ? taskKindLabel(*kind) : QString::fromStdString(t.name);
    case Column::Start:
        switch (t.start) {
        case StartMode::Append:
            return tr("append");
        case StartMode::Simultaneous:
            return tr("simultaneous");
        case StartMode::Absolute:
            return tr("at %1").arg(formatQuantity(t.time_ini_s, QStringLiteral("s")));
        }
        return {};
    case Column::Duration:
        return t.duration_s ? QVariant(formatNumber(*t.duration_s)) : QVariant(QString());
    case Column::From:
        return value(t.value_ini, 0);
    case Column::To:
        return value(t.value_fin, 0);
    case Column::VelocityMax:
        return value(t.velocity_max, 1);
    case Column::Ramp:
        if (holds)
            return QStringLiteral("–");
        if (t.ramp)
            return formatNumber(*t.ramp, 4);
        if (scheduled && scheduled->dof >= 0)
            return tr("auto (%1)").arg(formatNumber(scheduled->motion.profile.rampFraction(), 3));
        return tr("auto");
    case Column::Load:
        return t.load_kg ? QVariant(formatNumber(*t.load_kg)) : QVariant(tr("keep"));
    case Column::Repeats:
        return t.repeats == 1 ? QStringLiteral("1") : QStringLiteral("×%1").arg(t.repeats);
    case Column::EffectiveStart:
        return scheduled ? QVariant(formatNumber(scheduled->first_start_s)) : QVariant(QString());
    case Column::EffectiveEnd:
        return scheduled ? QVariant(formatNumber(scheduled->last_end_s)) : QVariant(QString());
    case Column::Status: {
        Severity worst = Severity::Info;
        for (const Message* m : messagesOf(row))
            worst = std::max(worst, m->severity);
        if (!comp)
            return QString();
        return worst == Severity::Info ? QStringLiteral("✓") : severityDisplayName(worst);
    }
    case Column::Count:
        break;
    }
    return {};
}

QVariant PlanTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= columnCount())
        return {};
    const int row = index.row();
    const Column c = columnAt(index.column());
    switch (role) {
    case Qt::DisplayRole:
        return displayData(row, c);
    case Qt::EditRole:
        return editData(row, c);
    case Qt::TextAlignmentRole:
        if (c == Column::Task || c == Column::Start || c == Column::Status)
            return QVariant::fromValue(Qt::AlignLeft | Qt::AlignVCenter);

        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::DecorationRole:
        if (c == Column::Status) {
            Severity worst = Severity::Info;
            for (const Message* m : messagesOf(row))
                worst = std::max(worst, m->severity);
            return severityIcon(worst);
        }
        return {};
    case Qt::ForegroundRole: {
        const Task& t = document_->task(row);
        const bool derived = (c == Column::Ramp && !t.ramp) || (c == Column::Load && !t.load_kg) ||
                             c == Column::EffectiveStart || c == Column::EffectiveEnd;
        if (derived)
            return QApplication::palette().brush(QPalette::Disabled, QPalette::Text);
        return {};
    }
    case Qt::BackgroundRole: {
        const QString key = planKeyOf(c);
        if (key.isEmpty())
            return {};
        Severity worst = Severity::Info;
        for (const Message* m : messagesOf(row, key))
            worst = std::max(worst, m->severity);
        const QColor tint = severityTint(worst);
        return tint.isValid() ? QVariant(QBrush(tint)) : QVariant();
    }
    case Qt::ToolTipRole: {
        if (c == Column::Status)
            return statusToolTip(row);
        QStringList lines;
        if (c == Column::Task) {
            const TaskKind* kind = taskKind(row);
            lines << (kind ? QStringLiteral("%1 — %2").arg(
                                 QString::fromStdString(document_->task(row).name),
                                 toQString(kind->help))
                           : tr("\"%1\" is not a task of this machine")
                                 .arg(QString::fromStdString(document_->task(row).name)));
        }
        const QString key = planKeyOf(c);
        if (!key.isEmpty())
            for (const Message* m : messagesOf(row, key))
                lines << QStringLiteral("%1: %2").arg(severityDisplayName(m->severity),
                                                      QString::fromStdString(m->text));
        if (c == Column::Load && !document_->task(row).load_kg)
            lines << tr("No load given: the payload stays as the previous task left it.");
        if (c == Column::Ramp && !document_->task(row).ramp)
            lines << tr("No ramp given: derived from duration, distance and velocity.");
        return lines.isEmpty() ? QVariant() : QVariant(lines.join(QLatin1Char('\n')));
    }
    default:
        return {};
    }
}

QVariant PlanTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal) {
        if (role == Qt::DisplayRole)
            return section + 1; // the task number, as in the plan check's messages
        if (role == Qt::ToolTipRole)
            return tr("Task %1").arg(section + 1);
        if (role == Qt::TextAlignmentRole)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    }
    if (section < 0 || section >= columnCount())
        return {};
    const Column c = columnAt(section);
    if (role == Qt::DisplayRole) {
        switch (c) {
        case Column::Task:
            return tr("Task");
        case Column::Start:
            return tr("Start");
        case Column::Duration:
            return tr("Duration\n[s]");
        case Column::From:
            return tr("From");
        case Column::To:
            return tr("To");
        case Column::VelocityMax:
            return tr("v max");
        case Column::Ramp:
            return tr("Ramp");
        case Column::Load:
            return tr("Load\n[kg]");
        case Column::Repeats:
            return tr("Repeats");
        case Column::EffectiveStart:
            return tr("Starts\n[s]");
        case Column::EffectiveEnd:
            return tr("Ends\n[s]");
        case Column::Status:
            return tr("Check");
        case Column::Count:
            break;
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (c) {
        case Column::Task:
            return tr("Operational function of the machine");
        case Column::Start:
            return tr("time_ini: \"append\" starts when all earlier tasks have ended, "
                      "\"simultaneous\" together with the previous task, or at a time [s] "
                      "within the cycle");
        case Column::Duration:
            return tr("Set duration D [s]; LPG extends it when the motion needs longer");
        case Column::From:
            return tr("value_ini: start value of the joint [° for joints, m for travel]");
        case Column::To:
            return tr("value_fin: end value of the joint [° for joints, m for travel]");
        case Column::VelocityMax:
            return tr("Set peak speed [°/s for joints, m/s for travel]");
        case Column::Ramp:
            return tr("\"ramp %\": fraction r of D for each ramp, 0 < r ≤ 0.5 [–]; auto = "
                      "derived from D, distance and speed");
        case Column::Load:
            return tr("Payload from the task's start on [kg]; keep = unchanged");
        case Column::Repeats:
            return tr("task_repeats: copies of the task in a row");
        case Column::EffectiveStart:
            return tr("Scheduled start of the first copy in the first cycle [s] (computed)");
        case Column::EffectiveEnd:
            return tr("Scheduled end of the last copy in the first cycle [s] (computed)");
        case Column::Status:
            return tr("Plan check: hover a row's icon for its messages");
        case Column::Count:
            break;
        }
    }
    return {};
}

Qt::ItemFlags PlanTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid())
        return Qt::ItemIsDropEnabled;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    const Column c = columnAt(index.column());
    if (!fieldOf(c))
        return f;
    const TaskKind* kind = taskKind(index.row());
    const bool holds = kind && kind->dof < 0;
    if (holds &&
        (c == Column::From || c == Column::To || c == Column::VelocityMax || c == Column::Ramp))
        return f; // a wait task has no joint values
    return f | Qt::ItemIsEditable;
}

bool PlanTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || role != Qt::EditRole || index.row() >= rowCount())
        return false;
    const Column c = columnAt(index.column());
    const auto field = fieldOf(c);
    if (!field || !(flags(index) & Qt::ItemIsEditable))
        return false;
    const int row = index.row();
    Task t = document_->task(row);
    bool ok = true;
    switch (c) {
    case Column::Task: {
        const std::string name = value.toString().trimmed().toStdString();
        if (name.empty())
            return false;
        const Machine* m = document_->machine();
        const TaskKind* oldKind = m ? m->findTaskKind(t.name) : nullptr;
        const TaskKind* newKind = m ? m->findTaskKind(name) : nullptr;
        if (oldKind && oldKind == newKind)
            return true; // the same function: keep the name as written (an alias stays)
        t.name = name;
        if (newKind && newKind->dof < 0) {
            // A wait has no joint values: drop them, or the plan check would reject them.
            t.value_ini.reset();
            t.value_fin.reset();
            t.velocity_max.reset();
            t.ramp.reset();
        }
        break;
    }
    case Column::Start: {
        const std::optional<StartMode> mode =
            value.typeId() == QMetaType::QString
                ? startModeOf(value.toString().trimmed().toStdString())
                : std::nullopt;
        if (mode) {
            t.start = *mode;
        } else {
            const auto v = toOptionalNumber(value, ok);
            if (!ok || !v)
                return false;
            t.start = StartMode::Absolute;
            t.time_ini_s = *v;
        }
        break;
    }
    case Column::Repeats: {
        const int n = value.toInt(&ok);
        if (!ok || n < 1)
            return false;
        t.repeats = n;
        break;
    }
    default: {
        const auto v = toOptionalNumber(value, ok);
        if (!ok)
            return false;
        switch (c) {
        case Column::Duration:
            t.duration_s = v;
            break;
        case Column::From:
            t.value_ini = v;
            break;
        case Column::To:
            t.value_fin = v;
            break;
        case Column::VelocityMax:
            t.velocity_max = v;
            break;
        case Column::Ramp:
            t.ramp = v;
            break;
        case Column::Load:
            t.load_kg = v;
            break;
        default:
            return false;
        }
    }
    }
    document_->undoStack()->push(new SetTaskCommand(document_, row, std::move(t), *field));
    return true;
}

QStringList PlanTableModel::mimeTypes() const {
    return {QString::fromLatin1(kTaskKindMimeType), QString::fromLatin1(kTasksMimeType)};
}

Qt::DropActions PlanTableModel::supportedDropActions() const {
    return Qt::CopyAction;
}

bool PlanTableModel::canDropMimeData(const QMimeData* data, Qt::DropAction action, int row,
                                     int column, const QModelIndex& parent) const {
    Q_UNUSED(row)
    Q_UNUSED(column)
    Q_UNUSED(parent)
    if (!data || action != Qt::CopyAction)
        return false;
    if (data->hasFormat(QString::fromLatin1(kTaskKindMimeType))) {
        const Machine* m = document_->machine();
        const QByteArray name = data->data(QString::fromLatin1(kTaskKindMimeType));
        return m && m->findTaskKind(
                        std::string_view(name.constData(), static_cast<std::size_t>(name.size())));
    }
    return data->hasFormat(QString::fromLatin1(kTasksMimeType));
}

bool PlanTableModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                                  const QModelIndex& parent) {
    if (!canDropMimeData(data, action, row, column, parent))
        return false;
    // Dropped on a cell: insert after that task; between rows: there; below the table: at the end.
    if (row < 0)
        row = parent.isValid() ? parent.row() + 1 : rowCount();
    if (data->hasFormat(QString::fromLatin1(kTaskKindMimeType))) {
        const QByteArray name = data->data(QString::fromLatin1(kTaskKindMimeType));
        const TaskKind* kind = document_->machine()->findTaskKind(
            std::string_view(name.constData(), static_cast<std::size_t>(name.size())));
        std::vector<Task> tasks{defaultTask(*document_, *kind, row)};
        document_->undoStack()->push(new InsertTasksCommand(
            document_, row, std::move(tasks), tr("Add %1").arg(taskKindLabel(*kind))));
        return true;
    }
    ParsedTasks parsed = tasksFromMimeData(data, document_->machine());
    if (!parsed.ok())
        return false;
    const int n = static_cast<int>(parsed.tasks.size());
    document_->undoStack()->push(new InsertTasksCommand(document_, row, std::move(parsed.tasks),
                                                        tr("Insert %n task(s)", nullptr, n)));
    return true;
}

} // namespace lpg::ui
