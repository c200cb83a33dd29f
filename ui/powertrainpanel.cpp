#include "powertrainpanel.h"

#include "plandocument.h"
#include "powertrainparameterdelegate.h"
#include "powertrainparametermodel.h"
#include "powertrainvariants.h"
#include "setpowertraincommand.h"
#include "units.h"

#include "machines/machine.h"
#include "profile/compute.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QStackedWidget>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>

namespace lpg::ui {

namespace {

QString supplyAndDrive(const pt::PowertrainConfig& c) {
    return QStringLiteral("%1 · %2").arg(PowertrainParameterModel::supplyText(c.supply),
                                         PowertrainParameterModel::driveText(c.drive));
}

} // namespace

PowertrainPanel::PowertrainPanel(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , model_(new PowertrainParameterModel(document, this))
    , stack_(new QStackedWidget(this))
    , emptyText_(new QLabel(this))
    , addDefault_(new QPushButton(tr("Add Default Powertrain"), this))
    , title_(new QLabel(this))
    , problems_(new QLabel(this))
    , list_(new QListWidget(this))
    , add_(new QPushButton(tr("Add…"), this))
    , duplicate_(new QPushButton(tr("Duplicate"), this))
    , rename_(new QPushButton(tr("Rename…"), this))
    , remove_(new QPushButton(tr("Remove"), this))
    , view_(new QTreeView(this))
    , removePowertrain_(new QPushButton(tr("Remove Powertrain"), this)) {
    setObjectName(QStringLiteral("PowertrainPanel"));

    // The page without a powertrain.
    auto* empty = new QWidget(this);
    emptyText_->setWordWrap(true);
    emptyText_->setTextFormat(Qt::RichText);
    addDefault_->setToolTip(tr("Compute the plan through the machine type's default hydraulic "
                               "supply and prime mover (undoable)"));
    connect(addDefault_, &QPushButton::clicked, this, &PowertrainPanel::addDefaultPowertrain);
    auto* emptyLayout = new QVBoxLayout(empty);
    emptyLayout->setContentsMargins(6, 6, 6, 6);
    emptyLayout->addWidget(emptyText_);
    auto* emptyButtons = new QHBoxLayout;
    emptyButtons->addWidget(addDefault_);
    emptyButtons->addStretch(1);
    emptyLayout->addLayout(emptyButtons);
    emptyLayout->addStretch(1);

    // The page with the variants and their parameters.
    auto* page = new QWidget(this);
    title_->setWordWrap(true);
    title_->setTextFormat(Qt::RichText);
    title_->setContentsMargins(4, 2, 4, 2);
    problems_->setWordWrap(true);
    problems_->setContentsMargins(4, 2, 4, 2);
    problems_->setStyleSheet(QStringLiteral("color: #b00020;"));
    problems_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    problems_->hide();

    list_->setObjectName(QStringLiteral("powertrainVariants"));
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    list_->setToolTip(tr("The variants computed on the same cycle; the first is the reference of "
                         "the savings. Double-click to rename."));
    const int rowHeight = list_->fontMetrics().height() + 4;
    list_->setMaximumHeight(5 * rowHeight + 6);
    list_->setMinimumHeight(3 * rowHeight + 6);
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row >= 0)
            model_->setVariant(row);
        updateHeader();
    });
    connect(list_, &QListWidget::itemDoubleClicked, this, &PowertrainPanel::renameInteractively);

    add_->setToolTip(tr("Add a variant with its own supply and drive to compare"));
    duplicate_->setToolTip(tr("Add a copy of the selected variant"));
    rename_->setToolTip(tr("Rename the selected variant"));
    remove_->setToolTip(tr("Remove the selected variant from the comparison"));
    removePowertrain_->setToolTip(
        tr("Compute the plan at the actuators only, without supply and prime mover (undoable)"));
    connect(add_, &QPushButton::clicked, this, &PowertrainPanel::addVariantInteractively);
    connect(duplicate_, &QPushButton::clicked, this, [this] {
        QString error;
        if (!duplicateVariant(currentVariant(), error))
            QMessageBox::warning(this, tr("Duplicate Variant"), error);
    });
    connect(rename_, &QPushButton::clicked, this, &PowertrainPanel::renameInteractively);
    connect(remove_, &QPushButton::clicked, this, [this] {
        QString error;
        if (!removeVariant(currentVariant(), error))
            QMessageBox::warning(this, tr("Remove Variant"), error);
    });
    connect(removePowertrain_, &QPushButton::clicked, this, &PowertrainPanel::removePowertrain);

    view_->setObjectName(QStringLiteral("powertrainParameterTree"));
    view_->setModel(model_);
    view_->setItemDelegate(new PowertrainParameterDelegate(view_));
    view_->setAlternatingRowColors(true);
    view_->setUniformRowHeights(true);
    view_->setIndentation(12);
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked | QAbstractItemView::AnyKeyPressed);
    view_->header()->setStretchLastSection(false);
    view_->header()->setSectionResizeMode(
        PowertrainParameterModel::column(PowertrainParameterModel::Column::Parameter),
        QHeaderView::Stretch);
    view_->header()->setSectionResizeMode(
        PowertrainParameterModel::column(PowertrainParameterModel::Column::Value),
        QHeaderView::ResizeToContents);
    view_->expandAll();
    connect(model_, &QAbstractItemModel::modelReset, view_, &QTreeView::expandAll);

    // The buttons beside the list: the dock stays narrow enough for a 1024 px window.
    auto* variants = new QGridLayout;
    variants->setContentsMargins(4, 0, 4, 0);
    variants->setHorizontalSpacing(4);
    variants->setVerticalSpacing(2);
    variants->addWidget(list_, 0, 0, 5, 1);
    int row = 0;
    for (QPushButton* b : {add_, duplicate_, rename_, remove_})
        variants->addWidget(b, row++, 1);
    variants->setRowStretch(4, 1);
    variants->setColumnStretch(0, 1);
    auto* bottom = new QHBoxLayout;
    bottom->setContentsMargins(4, 0, 4, 4);
    bottom->addWidget(removePowertrain_);
    bottom->addStretch(1);
    auto* variantsLabel = new QLabel(tr("<b>Variants</b>"), this);
    variantsLabel->setContentsMargins(4, 2, 4, 0);

    auto* pageLayout = new QVBoxLayout(page);
    pageLayout->setContentsMargins(0, 0, 0, 0);
    pageLayout->setSpacing(4);
    pageLayout->addWidget(title_);
    pageLayout->addWidget(problems_);
    pageLayout->addWidget(variantsLabel);
    pageLayout->addLayout(variants);
    pageLayout->addWidget(view_, 1);
    pageLayout->addLayout(bottom);

    // In a short dock (a 640 px window) the page scrolls rather than making the window taller.
    auto* scroll = new QScrollArea(this);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setWidget(page);
    stack_->addWidget(empty);
    stack_->addWidget(scroll);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(stack_);

    connect(model_, &PowertrainParameterModel::variantsChanged, this,
            &PowertrainPanel::variantsChanged);
    connect(document_, &PlanDocument::computationChanged, this, &PowertrainPanel::updateProblems);
    variantsChanged();
}

bool PowertrainPanel::showsEmptyState() const {
    return stack_->currentIndex() == 0;
}

QString PowertrainPanel::title() const {
    return showsEmptyState() ? emptyText_->text() : title_->text();
}

QString PowertrainPanel::problems() const {
    return problems_->isHidden() ? QString() : problems_->text();
}

int PowertrainPanel::currentVariant() const {
    return model_->variant();
}

void PowertrainPanel::setCurrentVariant(int index) {
    if (index >= 0 && index < list_->count())
        list_->setCurrentRow(index);
}

void PowertrainPanel::variantsChanged() {
    const PowertrainVariants& v = model_->variants();
    const Machine* machine = document_->machine();
    stack_->setCurrentIndex(v.hasPowertrain() ? 1 : 0);
    if (!v.hasPowertrain()) {
        QString preset;
        if (const auto it = document_->powertrainDefaults().find(v.referenceId());
            it != document_->powertrainDefaults().end())
            preset = supplyAndDrive(v.reference());
        emptyText_->setText(
            machine && !preset.isEmpty()
                ? tr("<b>No powertrain</b>: the plan is computed at the actuators.<br><br>Add "
                     "the machine type's default powertrain (%1) to compute the hydraulic "
                     "supply and the prime mover: fuel, battery or hydrogen per hour and per "
                     "shift, and variants to compare.")
                      .arg(preset.toHtmlEscaped())
                : tr("<b>No powertrain</b>: the plan is computed at the actuators. This machine "
                     "type has no default powertrain."));
        addDefault_->setEnabled(machine && !preset.isEmpty());
    }
    // The variant list, keeping the selection (or selecting the one an edit named).
    const QSignalBlocker block(list_);
    const int previous = model_->variant();
    list_->clear();
    for (int i = 0; i < v.count(); ++i) {
        const pt::PowertrainConfig& c = v.variant(i);
        QString text = toQString(c.id); // supply and drive in the header and the tooltip
        if (i == 0 && v.count() > 1)
            text += QLatin1Char(' ') + tr("(reference)");
        auto* item = new QListWidgetItem(text, list_);
        item->setData(Qt::UserRole, toQString(c.id));
        item->setToolTip(tr("Variant “%1”: %2").arg(toQString(c.id), supplyAndDrive(c)));
    }
    int select = previous;
    if (!pendingSelection_.empty()) {
        if (const int i = v.indexOf(pendingSelection_); i >= 0)
            select = i;
        pendingSelection_.clear();
    }
    select = std::clamp(select, 0, std::max(0, v.count() - 1));
    if (v.count() > 0)
        list_->setCurrentRow(select);
    model_->setVariant(select);
    const bool ok = v.ok();
    add_->setEnabled(ok);
    duplicate_->setEnabled(ok);
    rename_->setEnabled(ok);
    remove_->setEnabled(ok && v.isComparison() && v.count() > 1);
    removePowertrain_->setEnabled(v.hasPowertrain());
    updateHeader();
    updateProblems();
}

void PowertrainPanel::updateHeader() {
    const PowertrainVariants& v = model_->variants();
    if (!v.hasPowertrain())
        return;
    if (!v.ok()) {
        title_->setText(tr("<b>Powertrain with errors</b><br>The plan is computed at the "
                           "actuators until they are fixed in the plan file, or the powertrain "
                           "is removed."));
        return;
    }
    const int i = std::clamp(model_->variant(), 0, v.count() - 1);
    const pt::PowertrainConfig& c = v.variant(i);
    QStringList facts;
    if (const Machine* m = document_->machine())
        facts << tr("from the default of the %1 (%2)")
                     .arg(QCoreApplication::translate("MachineType",
                                                      std::string(m->type().name).c_str()),
                          toQString(v.referenceId()));
    const int changed = v.changedCount(i);
    if (changed > 0)
        facts << tr("%n parameter(s) changed (bold)", nullptr, changed);
    if (c.ideal)
        facts << tr("ideal: no losses (an upper bound)");
    title_->setText(QStringLiteral("<b>%1</b> — %2<br>%3")
                        .arg(toQString(c.id).toHtmlEscaped(), supplyAndDrive(c).toHtmlEscaped(),
                             facts.join(QStringLiteral(" · ")).toHtmlEscaped()));
}

void PowertrainPanel::updateProblems() {
    const PowertrainVariants& v = model_->variants();
    QStringList lines;
    if (v.hasPowertrain() && !v.ok()) {
        for (const Message& m : v.messages().items())
            if (m.severity == Severity::Error)
                lines << QString::fromStdString(m.text);
    } else if (const auto c = document_->computation();
               c && document_->isComputationCurrent() && v.hasPowertrain()) {
        // The checks against the machine (an EH supply needs a DC bus …) run with the
        // computation; with errors the plan is computed at the actuator level.
        for (const Message& m : c->messages.items())
            if (m.severity == Severity::Error && m.code.rfind("powertrain.", 0) == 0)
                lines << QString::fromStdString(m.text);
    }
    problems_->setText(lines.join(QLatin1Char('\n')));
    problems_->setVisible(!lines.isEmpty());
}

void PowertrainPanel::pushKeys(json::Value powertrain, json::Value compare, const QString& text) {
    const Plan& plan = document_->plan();
    if (powertrain == plan.powertrain && compare == plan.compare)
        return;
    document_->undoStack()->push(
        new SetPowertrainCommand(document_, std::move(powertrain), std::move(compare), text));
}

void PowertrainPanel::addDefaultPowertrain() {
    if (model_->variants().hasPowertrain())
        return;
    PowertrainVariants::Keys k = PowertrainVariants::defaultPowertrain();
    pushKeys(std::move(k.powertrain), std::move(k.compare), tr("Add the default powertrain"));
}

void PowertrainPanel::removePowertrain() {
    if (!model_->variants().hasPowertrain())
        return;
    pushKeys(json::Value(), json::Value(), tr("Remove the powertrain"));
}

bool PowertrainPanel::addVariant(pt::Supply supply, pt::Drive drive, const QString& id,
                                 QString& error) {
    const PowertrainVariants& v = model_->variants();
    if (!v.ok()) {
        error = tr("The plan has no powertrain to add a variant to.");
        return false;
    }
    error = v.idProblem(-1, id);
    if (!error.isEmpty())
        return false;
    PowertrainVariants::Keys k = v.withVariantAdded(id.toStdString(), supply, drive);
    pendingSelection_ = id.toStdString();
    pushKeys(std::move(k.powertrain), std::move(k.compare), tr("Add the variant %1").arg(id));
    return true;
}

bool PowertrainPanel::duplicateVariant(int index, QString& error) {
    const PowertrainVariants& v = model_->variants();
    if (!v.ok() || index < 0 || index >= v.count()) {
        error = tr("Select the variant to duplicate.");
        return false;
    }
    const std::string id = v.uniqueId(v.variant(index).id);
    PowertrainVariants::Keys k = v.withVariantDuplicated(index, id);
    pendingSelection_ = id;
    pushKeys(std::move(k.powertrain), std::move(k.compare),
             tr("Duplicate the variant %1").arg(toQString(v.variant(index).id)));
    return true;
}

bool PowertrainPanel::renameVariant(int index, const QString& id, QString& error) {
    const PowertrainVariants& v = model_->variants();
    if (!v.ok() || index < 0 || index >= v.count()) {
        error = tr("Select the variant to rename.");
        return false;
    }
    error = v.idProblem(index, id);
    if (!error.isEmpty())
        return false;
    const QString old = toQString(v.variant(index).id);
    PowertrainVariants::Keys k = v.withVariantRenamed(index, id.toStdString());
    pendingSelection_ = id.toStdString();
    pushKeys(std::move(k.powertrain), std::move(k.compare),
             tr("Rename the variant %1 to %2").arg(old, id));
    return true;
}

bool PowertrainPanel::removeVariant(int index, QString& error) {
    const PowertrainVariants& v = model_->variants();
    if (!v.ok() || index < 0 || index >= v.count()) {
        error = tr("Select the variant to remove.");
        return false;
    }
    if (v.count() < 2) {
        error = tr("The only variant cannot be removed: use Remove Powertrain to compute the "
                   "plan at the actuators.");
        return false;
    }
    PowertrainVariants::Keys k = v.withVariantRemoved(index);
    pendingSelection_ = v.variant(index > 0 ? index - 1 : 1).id;
    pushKeys(std::move(k.powertrain), std::move(k.compare),
             tr("Remove the variant %1").arg(toQString(v.variant(index).id)));
    return true;
}

void PowertrainPanel::addVariantInteractively() {
    const PowertrainVariants v = model_->variants(); // a copy: the dialog outlives no edit
    if (!v.ok())
        return;
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Add Variant"));
    auto* supply = new QComboBox(&dialog);
    for (pt::Supply s : pt::allSupplies())
        supply->addItem(PowertrainParameterModel::supplyText(s), static_cast<int>(s));
    auto* drive = new QComboBox(&dialog);
    for (pt::Drive d : pt::allDrives())
        drive->addItem(PowertrainParameterModel::driveText(d), static_cast<int>(d));
    const pt::PowertrainConfig& current = v.variant(std::clamp(currentVariant(), 0, v.count() - 1));
    supply->setCurrentIndex(supply->findData(static_cast<int>(current.supply)));
    drive->setCurrentIndex(drive->findData(static_cast<int>(current.drive)));
    auto* name = new QLineEdit(&dialog);
    auto* note = new QLabel(&dialog);
    note->setWordWrap(true);
    note->setStyleSheet(QStringLiteral("color: #b00020;"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    auto* form = new QFormLayout(&dialog);
    form->addRow(tr("Hydraulic supply:"), supply);
    form->addRow(tr("Prime mover:"), drive);
    form->addRow(tr("Name:"), name);
    form->addRow(note);
    form->addRow(buttons);
    bool nameEdited = false;
    auto selected = [supply, drive] {
        return std::pair{static_cast<pt::Supply>(supply->currentData().toInt()),
                         static_cast<pt::Drive>(drive->currentData().toInt())};
    };
    auto update = [&] {
        const auto [s, d] = selected();
        if (!nameEdited) {
            const QSignalBlocker block(name);
            name->setText(toQString(
                v.uniqueId(std::string(pt::supplyName(s)) + ":" + std::string(pt::driveName(d)))));
        }
        QStringList problems;
        if (const QString p = v.idProblem(-1, name->text()); !p.isEmpty())
            problems << p;
        // The model's own checks of the combination on this machine (an EH supply needs a
        // DC bus …).
        if (const Machine* m = document_->machine()) {
            pt::PowertrainConfig c = v.variant(0);
            c.supply = s;
            c.drive = d;
            Messages checks;
            pt::checkPowertrain(c, m->actuators(), checks, name->text().toStdString());
            for (const Message& msg : checks.items())
                if (msg.severity == Severity::Error && msg.field.ends_with(".supply"))
                    problems << QString::fromStdString(msg.text);
        }
        note->setText(problems.join(QLatin1Char('\n')));
        note->setVisible(!problems.isEmpty());
        buttons->button(QDialogButtonBox::Ok)->setEnabled(problems.isEmpty());
    };
    connect(supply, &QComboBox::currentIndexChanged, &dialog, update);
    connect(drive, &QComboBox::currentIndexChanged, &dialog, update);
    connect(name, &QLineEdit::textEdited, &dialog, [&] {
        nameEdited = true;
        update();
    });
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    update();
    if (dialog.exec() != QDialog::Accepted)
        return;
    const auto [s, d] = selected();
    QString error;
    if (!addVariant(s, d, name->text(), error))
        QMessageBox::warning(this, tr("Add Variant"), error);
}

void PowertrainPanel::renameInteractively() {
    const PowertrainVariants v = model_->variants();
    const int i = currentVariant();
    if (!v.ok() || i < 0 || i >= v.count())
        return;
    bool ok = false;
    const QString id = QInputDialog::getText(this, tr("Rename Variant"), tr("Name of the variant:"),
                                             QLineEdit::Normal, toQString(v.variant(i).id), &ok);
    if (!ok || id == toQString(v.variant(i).id))
        return;
    QString error;
    if (!renameVariant(i, id, error))
        QMessageBox::warning(this, tr("Rename Variant"), error);
}

} // namespace lpg::ui
