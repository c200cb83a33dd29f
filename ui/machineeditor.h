#pragma once

// The machine dock: every parameter of the plan's machine (MachineParameterModel), the
// upper-carriage blocks as a small table, "Reset to Preset" and "Scale to Operating Mass…".
// Built from the machine's parameterSpecs(); nothing here knows a machine type.

#include <QWidget>

#include <vector>

class QLabel;
class QPushButton;
class QTableView;
class QTreeView;
class QVBoxLayout;

namespace lpg::ui {

class BoxTableModel;
class MachineParameterModel;
class PlanDocument;

class MachineEditor : public QWidget {
    Q_OBJECT

public:
    explicit MachineEditor(PlanDocument* document, QWidget* parent = nullptr);

    QTreeView* view() const { return view_; }
    MachineParameterModel* model() const { return model_; }
    const std::vector<BoxTableModel*>& boxModels() const { return boxModels_; }
    QPushButton* resetButton() const { return reset_; }
    QPushButton* scaleButton() const { return scale_; }

    //! Number of parameters that differ from the (scaled) preset.
    int changedParameterCount() const;

    //! Back to the unscaled preset without overrides (undoable).
    void resetToPreset();
    //! Asks for an operating mass and scales the preset to it (undoable).
    void scaleToOperatingMass();
    //! Scales without asking (model.md §5): the preset (or, for an inline machine, the
    //! machine) scaled to `mass` [kg]; parameter changes are replaced by the scaled values.
    bool scaleTo(double mass);

private:
    void machineChanged();
    void rebuildBoxTables();
    void updateHeader();

    PlanDocument* document_;
    MachineParameterModel* model_;
    QLabel* title_;
    QPushButton* reset_;
    QPushButton* scale_;
    QTreeView* view_;
    QWidget* boxArea_;
    QVBoxLayout* boxLayout_;
    std::vector<BoxTableModel*> boxModels_;
    const void* boxLayoutKey_ = nullptr; //!< parameterSpecs().data() the box tables belong to
};

} // namespace lpg::ui
