#pragma once

#include <QVariant>
#include <QWidget>

class QComboBox;

namespace lpg::ui {

class QuantitySpinBox;

//! Editor of a task's start (time_ini): append, simultaneous, or at an absolute time [s].
//! value() is "append", "simultan" or the time as a double — the plan table's edit role.
class StartEdit : public QWidget {
    Q_OBJECT

public:
    explicit StartEdit(QWidget* parent = nullptr);

    QVariant value() const;
    void setValue(const QVariant& value);

    //! Room for the mode and the time side by side, whichever mode is shown.
    QSize sizeHint() const override;

    QComboBox* modeBox() const { return mode_; }
    QuantitySpinBox* timeBox() const { return time_; }

signals:
    void editingFinished();

private:
    void updateTimeBox();
    QComboBox* mode_;
    QuantitySpinBox* time_;
};

} // namespace lpg::ui
