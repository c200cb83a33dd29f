#include "checkmessagemodel.h"

#include "plandocument.h"
#include "units.h"

#include <QIcon>
#include <QPainter>
#include <QPixmap>

namespace lpg::ui {

QString severityDisplayName(Severity s) {
    return toQString(severityName(s));
}

QIcon severityDisplayIcon(Severity s) {
    // Drawn here rather than taken from the style, so every severity has an icon and they
    // look the same on light and dark palettes.
    static QIcon icons[4];
    QIcon& icon = icons[static_cast<int>(s)];
    if (!icon.isNull())
        return icon;
    for (int size : {16, 32}) {
        QPixmap pm(size, size);
        pm.fill(Qt::transparent);
        QPainter p(&pm);
        p.setRenderHint(QPainter::Antialiasing);
        const double u = size / 16.0;
        const QRectF disc(1 * u, 1 * u, 14 * u, 14 * u);
        QPen white(Qt::white, 2 * u, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
        switch (s) {
        case Severity::Error:
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0xd3, 0x2f, 0x2f));
            p.drawEllipse(disc);
            p.setPen(white);
            p.drawLine(QPointF(5 * u, 5 * u), QPointF(11 * u, 11 * u));
            p.drawLine(QPointF(11 * u, 5 * u), QPointF(5 * u, 11 * u));
            break;
        case Severity::Warning: {
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0xf0, 0xa2, 0x02));
            const QPointF tri[] = {{8 * u, 1 * u}, {15.5 * u, 14.5 * u}, {0.5 * u, 14.5 * u}};
            p.drawPolygon(tri, 3);
            QPen dark(QColor(0x3a, 0x2a, 0x00), 2 * u, Qt::SolidLine, Qt::RoundCap);
            p.setPen(dark);
            p.drawLine(QPointF(8 * u, 5.5 * u), QPointF(8 * u, 9.5 * u));
            p.drawPoint(QPointF(8 * u, 12.3 * u));
            break;
        }
        case Severity::Adjustment:
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0x1e, 0x78, 0xd7));
            p.drawEllipse(disc);
            p.setPen(white);
            p.setBrush(Qt::NoBrush);
            p.drawArc(QRectF(4.5 * u, 4.5 * u, 7 * u, 7 * u), 90 * 16, 270 * 16);
            p.drawLine(QPointF(8 * u, 4.5 * u), QPointF(10 * u, 3 * u));
            p.drawLine(QPointF(8 * u, 4.5 * u), QPointF(10 * u, 6 * u));
            break;
        case Severity::Info:
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0x78, 0x80, 0x8a));
            p.drawEllipse(disc);
            p.setPen(white);
            p.drawLine(QPointF(8 * u, 7 * u), QPointF(8 * u, 11.5 * u));
            p.drawPoint(QPointF(8 * u, 4.5 * u));
            break;
        }
        p.end();
        icon.addPixmap(pm);
    }
    return icon;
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
    case TimeRole:
        return m.time_s ? QVariant(*m.time_s) : QVariant();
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
