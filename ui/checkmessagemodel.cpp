#include "checkmessagemodel.h"

#include "plandocument.h"
#include "units.h"

#include <QApplication>
#include <QIcon>
#include <QStyle>

namespace lpg::ui {

QString severityDisplayName(Severity s) {
    switch (s) {
    case Severity::Error:
        return CheckMessageModel::tr("error");
    case Severity::Warning:
        return CheckMessageModel::tr("warning");
    case Severity::Adjustment:
        return CheckMessageModel::tr("adjusted");
    case Severity::Info:
        return CheckMessageModel::tr("info");
    }
    return {};
}

QIcon severityDisplayIcon(Severity s) {
    QStyle* style = QApplication::style();
    switch (s) {
    case Severity::Error:
        return style->standardIcon(QStyle::SP_MessageBoxCritical);
    case Severity::Warning:
        return style->standardIcon(QStyle::SP_MessageBoxWarning);
    case Severity::Adjustment:
        return style->standardIcon(QStyle::SP_MessageBoxInformation);
    case Severity::Info:
        break;
    }
    return {};
}

CheckMessageModel::CheckMessageModel(PlanDocument* document, QObject* parent)
    : QAbstractTableModel(parent)
    , document_(document) {
    connect(document_, &PlanDocument::computationChanged, this, &CheckMessageModel::refresh);
    refresh();
}

void CheckMessageModel::setShowInfo(bool show) {
    if (show == showInfo_)
        return;
    showInfo_ = show;
    refresh();
}

void CheckMessageModel::refresh() {
    beginResetModel();
    computation_ = document_->computation();
    rows_.clear();
    if (computation_)
        for (const Message& m : computation_->messages.items())
            if (showInfo_ || m.severity != Severity::Info)
                rows_.push_back(&m);
    endResetModel();
}

int CheckMessageModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int CheckMessageModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : column(Column::Count);
}

QVariant CheckMessageModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const Message& m = *rows_[static_cast<std::size_t>(index.row())];
    const auto c = static_cast<Column>(index.column());
    switch (role) {
    case Qt::DisplayRole:
        switch (c) {
        case Column::Severity:
            return severityDisplayName(m.severity);
        case Column::Task:
            return m.task >= 0 ? QVariant(m.task + 1) : QVariant(tr("plan"));
        case Column::Time:
            return m.time_s ? QVariant(formatQuantity(*m.time_s, QStringLiteral("s")))
                            : QVariant(QString());
        case Column::Text:
            return QString::fromStdString(m.text);
        case Column::Count:
            break;
        }
        return {};
    case Qt::DecorationRole:
        return c == Column::Severity ? QVariant(severityDisplayIcon(m.severity)) : QVariant();
    case Qt::ToolTipRole:
        return c == Column::Text ? QVariant(QString::fromStdString(m.text)) : QVariant();
    case TaskRole:
        return m.task;
    case SeverityRole:
        return static_cast<int>(m.severity);
    default:
        return {};
    }
}

QVariant CheckMessageModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (static_cast<Column>(section)) {
    case Column::Severity:
        return tr("Kind");
    case Column::Task:
        return tr("Task");
    case Column::Time:
        return tr("Time");
    case Column::Text:
        return tr("Message");
    case Column::Count:
        break;
    }
    return {};
}

QString CheckMessageModel::summaryText() const {
    if (!computation_)
        return tr("Computing…");
    const Messages& m = computation_->messages;
    return tr("%1 adjusted, %2 warning(s), %3 error(s)")
        .arg(m.count(Severity::Adjustment))
        .arg(m.count(Severity::Warning))
        .arg(m.count(Severity::Error));
}

} // namespace lpg::ui
