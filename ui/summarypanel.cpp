#include "summarypanel.h"

#include "actuatorsummarymodel.h"
#include "ledgermodel.h"
#include "plandocument.h"
#include "units.h"

#include "profile/summaryfields.h"

#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QSortFilterProxyModel>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

namespace lpg::ui {

namespace {

constexpr int kFigureRows = 5; // the key figures in two columns of label pairs

QTableView* makeTable(QWidget* parent, QAbstractItemModel* model, int sortRole) {
    auto* view = new QTableView(parent);
    view->setModel(model);
    view->setSortingEnabled(true);
    view->setSelectionBehavior(QAbstractItemView::SelectRows);
    view->setSelectionMode(QAbstractItemView::SingleSelection);
    view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view->setAlternatingRowColors(true);
    view->setWordWrap(false);
    view->setMinimumHeight(3 * view->fontMetrics().height()); // the dock may be short
    view->verticalHeader()->hide();
    view->verticalHeader()->setDefaultSectionSize(view->fontMetrics().height() + 6);
    view->horizontalHeader()->setDefaultAlignment(Qt::AlignCenter);
    view->horizontalHeader()->setHighlightSections(false);
    view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view->horizontalHeader()->setStretchLastSection(true);
    if (auto* proxy = qobject_cast<QSortFilterProxyModel*>(model))
        proxy->setSortRole(sortRole);
    return view;
}

} // namespace

SummaryPanel::SummaryPanel(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , ledger_(new LedgerModel(document, this))
    , ledgerProxy_(new QSortFilterProxyModel(this))
    , actuators_(new ActuatorSummaryModel(document, this))
    , actuatorProxy_(new QSortFilterProxyModel(this))
    , tabs_(new QTabWidget(this))
    , overview_(new QWidget(this)) {
    setObjectName(QStringLiteral("SummaryPanel"));
    ledgerProxy_->setSourceModel(ledger_);
    actuatorProxy_->setSourceModel(actuators_);
    ledgerView_ = makeTable(this, ledgerProxy_, LedgerModel::SortRole);
    ledgerView_->setObjectName(QStringLiteral("ledger"));
    actuatorView_ = makeTable(this, actuatorProxy_, ActuatorSummaryModel::SortRole);
    actuatorView_->setObjectName(QStringLiteral("actuatorSummary"));
    ledgerView_->sortByColumn(0, Qt::AscendingOrder);
    actuatorView_->sortByColumn(-1, Qt::AscendingOrder); // the machine's order until clicked

    auto* grid = new QGridLayout;
    grid->setContentsMargins(6, 4, 6, 4);
    grid->setHorizontalSpacing(10);
    grid->setVerticalSpacing(2);
    for (int i = 0; i < 2 * kFigureRows; ++i) {
        auto* name = new QLabel(overview_);
        auto* value = new QLabel(overview_);
        value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        value->setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
        // Columns: name, value, gap, name, value, stretch.
        const int column = i < kFigureRows ? 0 : 3;
        grid->addWidget(name, i % kFigureRows, column);
        grid->addWidget(value, i % kFigureRows, column + 1);
        figureLabels_.emplace_back(name, value);
    }
    grid->setColumnMinimumWidth(2, 3 * fontMetrics().horizontalAdvance(QLatin1Char('m')));
    grid->setColumnStretch(5, 1); // the two columns of figures stay together on the left
    grid->setRowStretch(kFigureRows, 1);
    overview_->setLayout(grid);

    // The figures scroll, so the dock can be as short as the plan check beside it.
    figures_ = new QScrollArea(this);
    figures_->setWidget(overview_);
    figures_->setWidgetResizable(true);
    figures_->setFrameShape(QFrame::NoFrame);
    figures_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    figures_->setMinimumHeight(3 * fontMetrics().height());
    tabs_->addTab(figures_, tr("Plan"));
    tabs_->addTab(actuatorView_, tr("Actuators"));
    tabs_->addTab(ledgerView_, tr("Energy Ledger (task × actuator)"));
    tabs_->setDocumentMode(true);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tabs_);

    connect(ledgerView_, &QTableView::clicked, this, [this](const QModelIndex& index) {
        const int task = index.data(LedgerModel::TaskRole).toInt();
        if (index.isValid())
            emit taskActivated(task);
    });
    connect(document_, &PlanDocument::computationChanged, this, &SummaryPanel::refresh);
    refresh();
}

void SummaryPanel::refresh() {
    const auto c = document_->computation();
    QStringList names, values;
    const QString s = QStringLiteral("s");
    if (!c || !c->evaluated) {
        names << tr("Summary:");
        values << (c ? tr("not computed — the plan has errors (see the plan check)")
                     : tr("computing…"));
    } else {
        const Summary& m = c->summary;
        namespace f = summaryfield;
        // A figure in its unit of the summary table, or in another unit.
        auto show = [&](const PlanSummaryField& field, int digits) {
            return formatQuantity(field.display(m), toQString(field.unit.symbol), digits);
        };
        auto showIn = [&](const PlanSummaryField& field, const SummaryUnit& unit, int digits) {
            return formatQuantity(unit.fromSI(field.si(m)), toQString(unit.symbol), digits);
        };
        names << tr("Cycle time:") << tr("Cycles:") << tr("Plan duration:")
              << tr("Peak total demand:") << tr("Mean total demand:") << tr("Energy per cycle:")
              << tr("Energy per operating hour:") << tr("Energy demand (plan):")
              << tr("Recoverable energy (plan):");
        values << show(f::kCycleTime, 5) << QString::number(m.cycles) << show(f::kDuration, 6)
               << tr("%1 at %2").arg(show(f::kPeakTotalDemand, 4), show(f::kPeakTotalDemandTime, 5))
               << show(f::kMeanPower, 4) << show(f::kEnergyPerCycle, 4)
               << show(f::kEnergyPerHour, 4)
               << tr("%1 (%2)").arg(showIn(f::kEnergyDemand, kUnitKilojoule, 4),
                                    show(f::kEnergyDemand, 4))
               << tr("%1 (%2)").arg(showIn(f::kEnergyRecoverable, kUnitKilojoule, 4),
                                    show(f::kEnergyRecoverable, 4));
    }
    for (std::size_t i = 0; i < figureLabels_.size(); ++i) {
        const bool used = static_cast<qsizetype>(i) < names.size();
        figureLabels_[i].first->setText(used ? names[static_cast<qsizetype>(i)] : QString());
        figureLabels_[i].second->setText(used ? values[static_cast<qsizetype>(i)] : QString());
    }
}

QStringList SummaryPanel::figures() const {
    QStringList out;
    for (const auto& [name, value] : figureLabels_)
        if (!name->text().isEmpty())
            out << name->text() + QLatin1Char(' ') + value->text();
    return out;
}

} // namespace lpg::ui
