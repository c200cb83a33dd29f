#include "plansettingsdialog.h"

#include "quantityspinbox.h"
#include "units.h"

#include "machines/machine.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace lpg::ui {

PlanSettingsDialog::PlanSettingsDialog(PlanDocument* document, QWidget* parent)
    : QDialog(parent)
    , document_(document)
    , original_(document->plan().settings())
    , name_(new QLineEdit(this))
    , dt_(new QuantitySpinBox(this))
    , ramp_(new QuantitySpinBox(this))
    , repeats_(new QSpinBox(this))
    , dynamics_(new QComboBox(this))
    , duration_(new QLabel(this)) {
    setObjectName(QStringLiteral("PlanSettingsDialog"));
    setWindowTitle(tr("Plan Settings"));

    name_->setText(toQString(original_.name));
    name_->setToolTip(tr("Title of the plan, shown in the window and the reports (\"name\")"));

    dt_->setUnit(QStringLiteral("s"));
    dt_->setDecimals(4);
    dt_->setRange(1e-4, 1);
    dt_->setSingleStep(0.001);
    dt_->setEditValue(original_.sample_interval_s);
    dt_->setToolTip(tr("Sample interval Δt of the output grid, 0.0001 … 1 s "
                       "(\"sample_interval_s\")"));

    ramp_->setDecimals(3);
    ramp_->setRange(0.001, 0.5);
    ramp_->setSingleStep(0.05);
    ramp_->setEditValue(original_.default_ramp);
    ramp_->setToolTip(tr("Ramp fraction used when a task's own ramp cannot reach its target, "
                         "(0, 0.5] (\"default_ramp\")"));

    repeats_->setRange(1, 1'000'000);
    repeats_->setValue(original_.cycle_repeats);
    repeats_->setToolTip(tr("How many times the whole task list runs, 1 … 1 000 000 "
                            "(\"cycle_repeats\"): an 8-hour shift of a 31-s cycle is 929"));

    dynamics_->addItem(tr("Quasi-static (joint torques from gravity)"),
                       static_cast<int>(Dynamics::QuasiStatic));
    dynamics_->addItem(tr("Rigid body (two-link dynamics)"), static_cast<int>(Dynamics::RigidBody));
    dynamics_->setCurrentIndex(original_.dynamics == Dynamics::RigidBody ? 1 : 0);
    dynamics_->setToolTip(tr("How the joint torques are computed (\"dynamics\", model.md §4.2)"));

    auto* form = new QFormLayout;
    form->addRow(tr("&Name:"), name_);
    form->addRow(tr("Sample &interval Δt:"), dt_);
    form->addRow(tr("Default &ramp:"), ramp_);
    form->addRow(tr("&Cycle repeats:"), repeats_);
    form->addRow(QString(), duration_);
    form->addRow(tr("&Dynamics:"), dynamics_);

    auto* poseGroup = new QGroupBox(tr("Initial pose (t = 0)"), this);
    auto* poseForm = new QFormLayout(poseGroup);
    if (const Machine* m = document->machine()) {
        const auto dofs = m->dofs();
        for (std::size_t i = 0; i < dofs.size(); ++i) {
            const DofInfo& d = dofs[i];
            auto* box = new QuantitySpinBox(poseGroup);
            box->setUnit(dofUnitText(d.kind));
            box->setDecimals(d.kind == DofKind::Length ? 3 : 2);
            box->setRange(-1e6, 1e6);
            const std::string id(d.id);
            const auto it =
                std::find_if(original_.initial_pose.begin(), original_.initial_pose.end(),
                             [&](const PoseValue& p) { return p.dof == id; });
            const double value = it != original_.initial_pose.end()
                                     ? it->value
                                     : m->defaultPose(static_cast<int>(i));
            box->setEditValue(value);
            box->setToolTip(
                tr("Value of %1 (%2) at t = 0 (\"initial_pose\"); the machine's "
                   "default is %3")
                    .arg(machineText("Channel", d.label, m), toQString(d.symbol),
                         formatQuantity(m->defaultPose(static_cast<int>(i)), dofUnitText(d.kind))));
            poseForm->addRow(QStringLiteral("%1 %2:").arg(machineText("Channel", d.label, m),
                                                          toQString(d.symbol)),
                             box);
            pose_.push_back(box);
            poseShown_.push_back(value);
        }
    }

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(repeats_, &QSpinBox::valueChanged, this, &PlanSettingsDialog::updateDuration);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(poseGroup);
    layout->addWidget(buttons);
    // Wide enough for a plan's full name.
    name_->setMinimumWidth(name_->fontMetrics().horizontalAdvance(QLatin1Char('m')) * 36);
    updateDuration();
}

void PlanSettingsDialog::updateDuration() {
    // The plan's length at this many repeats, from the latest computation's cycle.
    const auto c = document_->computation();
    if (!c || !c->ok() || c->schedule.cycle_time_s <= 0) {
        duration_->clear();
        return;
    }
    const double cycle = c->schedule.cycle_time_s;
    const double total = cycle * repeats_->value();
    duration_->setText(tr("= %1 of operation (cycle %2)")
                           .arg(total >= 3600 ? formatQuantity(total / 3600, QStringLiteral("h"), 4)
                                              : formatQuantity(total, QStringLiteral("s"), 6),
                                formatQuantity(cycle, QStringLiteral("s"), 6)));
}

PlanSettings PlanSettingsDialog::settings() const {
    PlanSettings s = original_;
    s.name = name_->text().trimmed().toStdString();
    s.sample_interval_s = dt_->editValue();
    s.default_ramp = ramp_->editValue();
    s.cycle_repeats = repeats_->value();
    s.dynamics = static_cast<Dynamics>(dynamics_->currentData().toInt());
    if (const Machine* m = document_->machine()) {
        const auto dofs = m->dofs();
        for (std::size_t i = 0; i < dofs.size() && i < pose_.size(); ++i) {
            const double value = pose_[i]->editValue();
            if (value == poseShown_[i])
                continue; // unchanged: as the plan had it (set or the machine's default)
            const std::string id(dofs[i].id);
            auto it = std::find_if(s.initial_pose.begin(), s.initial_pose.end(),
                                   [&](const PoseValue& p) { return p.dof == id; });
            if (it != s.initial_pose.end())
                it->value = value;
            else
                s.initial_pose.push_back({id, value});
        }
    }
    return s;
}

} // namespace lpg::ui
