#include "startedit.h"

#include "quantityspinbox.h"
#include "units.h"

#include "plan/plan.h"

#include <QComboBox>
#include <QHBoxLayout>

#include <algorithm>

namespace lpg::ui {

namespace {
enum Mode { Append = 0, Simultaneous = 1, Absolute = 2 };
}

StartEdit::StartEdit(QWidget* parent)
    : QWidget(parent)
    , mode_(new QComboBox(this))
    , time_(new QuantitySpinBox(this)) {
    setAutoFillBackground(true);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    mode_->addItem(tr("append"), toQString(startKeyword(StartMode::Append)));
    mode_->addItem(tr("simultaneous"), toQString(startKeyword(StartMode::Simultaneous)));
    mode_->addItem(tr("at time"), QString());
    mode_->setToolTip(tr("append: after all earlier tasks; simultaneous: with the previous "
                         "task; at time: at a fixed time within the cycle"));
    time_->setUnit(QStringLiteral("s"));
    time_->setRange(0, 1e7);
    time_->setDecimals(3);
    layout->addWidget(mode_, 1);
    layout->addWidget(time_, 1);
    setFocusProxy(mode_);
    connect(mode_, &QComboBox::currentIndexChanged, this, [this] {
        updateTimeBox();
        if (mode_->currentIndex() == Absolute)
            time_->setFocus();
    });
    updateTimeBox();
}

void StartEdit::updateTimeBox() {
    time_->setVisible(mode_->currentIndex() == Absolute);
}

QSize StartEdit::sizeHint() const {
    const QSize m = mode_->sizeHint();
    const QSize t = time_->sizeHint();
    return {m.width() + t.width() + layout()->spacing(), std::max(m.height(), t.height())};
}

QVariant StartEdit::value() const {
    switch (mode_->currentIndex()) {
    case Append:
        return toQString(startKeyword(StartMode::Append));
    case Simultaneous:
        return toQString(startKeyword(StartMode::Simultaneous));
    default:
        return time_->value();
    }
}

void StartEdit::setValue(const QVariant& value) {
    const std::optional<StartMode> mode = value.typeId() == QMetaType::QString
                                              ? startModeOf(value.toString().toStdString())
                                              : std::nullopt;
    if (mode == StartMode::Append) {
        mode_->setCurrentIndex(Append);
    } else if (mode == StartMode::Simultaneous) {
        mode_->setCurrentIndex(Simultaneous);
    } else {
        mode_->setCurrentIndex(Absolute);
        time_->setValue(value.toDouble());
    }
    updateTimeBox();
}

} // namespace lpg::ui
