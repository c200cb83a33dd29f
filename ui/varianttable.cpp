#include "varianttable.h"

#include "plandocument.h"
#include "units.h"
#include "varianttablemodel.h"

#include "profile/compute.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QScrollBar>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace lpg::ui {

namespace {

//! Numbers by value, text by the locale; figures that do not apply (invalid) last either way.
class VariantSortProxy : public QSortFilterProxyModel {
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

protected:
    bool lessThan(const QModelIndex& left, const QModelIndex& right) const override {
        const QVariant a = left.data(sortRole());
        const QVariant b = right.data(sortRole());
        const bool ascending = sortOrder() == Qt::AscendingOrder;
        if (!a.isValid() || !b.isValid()) {
            if (a.isValid() == b.isValid())
                return left.row() < right.row();
            return ascending ? a.isValid() : b.isValid();
        }
        if (a.userType() == QMetaType::Double && b.userType() == QMetaType::Double)
            return a.toDouble() < b.toDouble();
        return QString::localeAwareCompare(a.toString(), b.toString()) < 0;
    }
};

} // namespace

VariantTable::VariantTable(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , model_(new VariantTableModel(document, this))
    , proxy_(new VariantSortProxy(this))
    , caption_(new QLabel(this))
    , view_(new QTableView(this))
    , copy_(new QAction(tr("&Copy Variant Rows"), this)) {
    setObjectName(QStringLiteral("VariantTable"));
    proxy_->setSourceModel(model_);
    proxy_->setSortRole(VariantTableModel::SortRole);
    caption_->setWordWrap(true);
    caption_->setContentsMargins(6, 2, 6, 2);
    caption_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    view_->setObjectName(QStringLiteral("variantTable"));
    view_->setModel(proxy_);
    view_->setSortingEnabled(true);
    view_->sortByColumn(-1, Qt::AscendingOrder); // the plan's order (the reference first)
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view_->setAlternatingRowColors(true);
    view_->setWordWrap(false);
    view_->setMinimumHeight(3 * view_->fontMetrics().height());
    view_->verticalHeader()->hide();
    view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 6);
    view_->horizontalHeader()->setDefaultAlignment(Qt::AlignCenter);
    view_->horizontalHeader()->setHighlightSections(false);
    view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view_->horizontalHeader()->setStretchLastSection(true);
    view_->setContextMenuPolicy(Qt::CustomContextMenu);

    copy_->setShortcut(QKeySequence::Copy);
    copy_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    copy_->setToolTip(tr("Copy the selected variants (all when none is selected) as "
                         "spreadsheet rows with a header"));
    connect(copy_, &QAction::triggered, this, &VariantTable::copySelectedRows);
    view_->addAction(copy_);
    connect(view_, &QWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
        QMenu menu(this);
        menu.addAction(copy_);
        menu.exec(view_->viewport()->mapToGlobal(pos));
    });

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(caption_);
    layout->addWidget(view_, 1);

    connect(model_, &QAbstractItemModel::modelReset, this, &VariantTable::refresh);
    refresh();
}

QString VariantTable::caption() const {
    return caption_->text();
}

int VariantTable::comfortableHeight() const {
    const int rows = std::max(3, model_->rowCount());
    return caption_->sizeHint().height() + view_->horizontalHeader()->sizeHint().height() +
           rows * view_->verticalHeader()->defaultSectionSize() +
           view_->horizontalScrollBar()->sizeHint().height() + 2 * view_->frameWidth() + 8;
}

void VariantTable::refresh() {
    const int rows = model_->rowCount();
    view_->setVisible(rows > 0);
    copy_->setEnabled(rows > 0);
    if (rows == 0) {
        caption_->setText(document_->plan().powertrain.isNull() &&
                                  document_->plan().compare.isNull()
                              ? tr("No powertrain: the plan is computed at the actuators. Add "
                                   "one in the Powertrain panel to compare fuel, battery and "
                                   "hydrogen here.")
                              : tr("The powertrain was not computed: see the Plan Check."));
        return;
    }
    const pt::VariantResult& first = *model_->result(0);
    caption_->setText(
        tr("%n variant(s) · per hour of work and per shift of %1 (work share %2) · savings "
           "against “%3”",
           nullptr, rows)
            .arg(formatQuantity(first.config.shift.hours, QStringLiteral("h")),
                 formatQuantity(100 * first.config.shift.work_share, QStringLiteral("%")),
                 toQString(first.config.id)));
}

QString VariantTable::selectedRowsText() const {
    std::vector<int> rows;
    if (const QItemSelectionModel* s = view_->selectionModel())
        for (const QModelIndex& i : s->selectedRows())
            rows.push_back(i.row());
    if (rows.empty())
        for (int r = 0; r < proxy_->rowCount(); ++r)
            rows.push_back(r);
    std::sort(rows.begin(), rows.end());
    if (rows.empty())
        return {};
    const int columns = model_->columnCount();
    auto cell = [](QString s) {
        return s.replace(QLatin1Char('\t'), QLatin1Char(' '))
            .replace(QLatin1Char('\n'), QLatin1Char(' '));
    };
    QStringList lines;
    QStringList header;
    for (int c = 0; c < columns; ++c)
        header << cell(model_->headerText(static_cast<VariantTableModel::Column>(c)));
    lines << header.join(QLatin1Char('\t'));
    for (int r : rows) {
        QStringList fields;
        for (int c = 0; c < columns; ++c) {
            const QModelIndex i = proxy_->index(r, c);
            const QVariant v = i.data(VariantTableModel::ValueRole);
            if (v.isValid() && !std::isfinite(v.toDouble()))
                fields << QString(); // does not apply: an empty cell, not "–"
            else
                fields << cell(i.data().toString());
        }
        lines << fields.join(QLatin1Char('\t'));
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

void VariantTable::copySelectedRows() {
    const QString text = selectedRowsText();
    if (text.isEmpty()) {
        emit statusMessage(tr("Nothing to copy: no powertrain variants were computed."));
        return;
    }
    QApplication::clipboard()->setText(text);
    emit statusMessage(tr("Copied %n variant row(s) as tab-separated text", nullptr,
                          static_cast<int>(text.count(QLatin1Char('\n'))) - 1));
}

} // namespace lpg::ui
