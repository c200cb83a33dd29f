#include "checkpanel.h"

#include "checkmessagemodel.h"
#include "plandocument.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTreeView>
#include <QVBoxLayout>

namespace lpg::ui {

CheckPanel::CheckPanel(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , model_(new CheckMessageModel(document, this))
    , view_(new QTreeView(this))
    , summary_(new QLabel(this))
    , showInfo_(new QCheckBox(tr("Show information messages"), this)) {
    view_->setObjectName(QStringLiteral("checkMessages"));
    view_->setModel(model_);
    view_->setRootIsDecorated(false);
    view_->setUniformRowHeights(true);
    view_->setAlternatingRowColors(true);
    view_->setWordWrap(false);
    view_->setMinimumHeight(3 * view_->fontMetrics().height()); // the dock may be short
    view_->header()->setStretchLastSection(true);
    view_->header()->setSectionResizeMode(
        CheckMessageModel::column(CheckMessageModel::Column::Severity),
        QHeaderView::ResizeToContents);
    view_->header()->setSectionResizeMode(
        CheckMessageModel::column(CheckMessageModel::Column::Task), QHeaderView::ResizeToContents);
    view_->header()->setSectionResizeMode(
        CheckMessageModel::column(CheckMessageModel::Column::Time), QHeaderView::ResizeToContents);
    showInfo_->setToolTip(tr("Also list facts such as derived ramps"));

    auto* top = new QHBoxLayout;
    top->setContentsMargins(4, 0, 4, 0);
    top->addWidget(summary_, 1);
    top->addWidget(showInfo_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addLayout(top);
    layout->addWidget(view_, 1);

    connect(showInfo_, &QCheckBox::toggled, model_, &CheckMessageModel::setShowInfo);
    connect(model_, &QAbstractItemModel::modelReset, this, &CheckPanel::updateSummary);
    connect(view_, &QTreeView::clicked, this, [this](const QModelIndex& index) {
        const int task = index.data(CheckMessageModel::TaskRole).toInt();
        if (task >= 0)
            emit taskSelected(task);
        const QVariant time = index.data(CheckMessageModel::TimeRole);
        if (time.isValid())
            emit timeSelected(time.toDouble());
    });
    connect(view_, &QTreeView::activated, this, [this](const QModelIndex& index) {
        const int task = index.data(CheckMessageModel::TaskRole).toInt();
        if (task >= 0)
            emit taskActivated(task);
        const QVariant time = index.data(CheckMessageModel::TimeRole);
        if (time.isValid())
            emit timeSelected(time.toDouble());
    });
    updateSummary();
}

void CheckPanel::updateSummary() {
    summary_->setText(model_->summaryText());
}

} // namespace lpg::ui
