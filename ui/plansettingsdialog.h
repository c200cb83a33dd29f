#pragma once

// Edit → Plan Settings…: the plan-wide fields of the plan file — name, sample interval Δt,
// default ramp, cycle repeats, dynamics (quasi-static or rigid body) and the initial pose of
// every joint — with their units and valid ranges. OK pushes one undoable command.

#include "plandocument.h"

#include <QDialog>

#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace lpg::ui {

class QuantitySpinBox;

class PlanSettingsDialog : public QDialog {
    Q_OBJECT

public:
    explicit PlanSettingsDialog(PlanDocument* document, QWidget* parent = nullptr);

    //! The settings as edited (initial pose: the joints the plan set, and those changed here).
    PlanSettings settings() const;

    QLineEdit* nameEdit() const { return name_; }
    QuantitySpinBox* sampleIntervalBox() const { return dt_; }
    QuantitySpinBox* defaultRampBox() const { return ramp_; }
    QSpinBox* cycleRepeatsBox() const { return repeats_; }
    QComboBox* dynamicsBox() const { return dynamics_; }
    //! One spin box per joint of the machine, in its order.
    const std::vector<QuantitySpinBox*>& poseBoxes() const { return pose_; }

private:
    void updateDuration();

    PlanDocument* document_;
    PlanSettings original_;
    QLineEdit* name_;
    QuantitySpinBox* dt_;
    QuantitySpinBox* ramp_;
    QSpinBox* repeats_;
    QComboBox* dynamics_;
    QLabel* duration_;
    std::vector<QuantitySpinBox*> pose_;
    std::vector<double> poseShown_; //!< the value each pose box started with
};

} // namespace lpg::ui
