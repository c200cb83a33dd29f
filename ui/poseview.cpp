#include "poseview.h"

#include "plandocument.h"
#include "preferences.h"
#include "units.h"

#include "machines/machine.h"
#include "profile/compute.h"
#include "profile/profilequery.h"

#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace lpg::ui {

namespace {

constexpr int kBoundsSamples = 64; // poses sampled over the plan for a steady scale
constexpr int kTickMs = 33;        // playback frame interval (about 30 frames per second)

QRectF boundsOf(const std::vector<PoseShape>& shapes) {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const PoseShape& s : shapes) {
        const double pad = s.kind == ShapeKind::Wheel ? s.size : s.size / 2;
        for (const Point2& p : s.points) {
            x0 = std::min(x0, p.x - pad);
            x1 = std::max(x1, p.x + pad);
            y0 = std::min(y0, p.y - pad);
            y1 = std::max(y1, p.y + pad);
        }
    }
    if (!(x1 >= x0) || !(y1 >= y0))
        return {};
    return QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

QRectF unite(const QRectF& a, const QRectF& b) {
    if (a.isNull())
        return b;
    if (b.isNull())
        return a;
    return a.united(b);
}

//! model (metres, y up) → pixels in `area`, scaled to fit `bounds`, aspect ratio kept.
QTransform fitTransform(const QRectF& bounds, const QRectF& area) {
    if (bounds.isNull() || area.width() <= 0 || area.height() <= 0)
        return {};
    const double w = std::max(bounds.width(), 1e-6);
    const double h = std::max(bounds.height(), 1e-6);
    const double s = std::min(area.width() / w, area.height() / h);
    QTransform t;
    t.translate(area.center().x(), area.center().y());
    t.scale(s, -s);
    t.translate(-bounds.center().x(), -bounds.center().y());
    return t;
}

QPointF toQt(const Point2& p) {
    return {p.x, p.y};
}

} // namespace

//! The drawing surface.
class PoseCanvas : public QWidget {
public:
    explicit PoseCanvas(PoseView* view)
        : QWidget(view)
        , view_(view) {
        setMinimumSize(160, 120);
        setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
        setAttribute(Qt::WA_OpaquePaintEvent);
    }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        view_->paintCanvas(p, rect());
    }
    void resizeEvent(QResizeEvent*) override { view_->layoutAreas(rect()); }

private:
    PoseView* view_;
};

PoseView::PoseView(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , canvas_(new PoseCanvas(this))
    , play_(new QAction(tr("&Play"), this))
    , playButton_(new QToolButton(this))
    , speedBox_(new QComboBox(this))
    , slider_(new QSlider(Qt::Horizontal, this))
    , timeLabel_(new QLabel(this)) {
    setObjectName(QStringLiteral("PoseView"));
    play_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space));
    play_->setToolTip(tr("Play the visible time window in real time (Ctrl+Space)"));
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    connect(play_, &QAction::triggered, this, &PoseView::togglePlay);
    playButton_->setDefaultAction(play_);
    playButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);

    for (int f : {1, 2, 5})
        speedBox_->addItem(tr("%1×").arg(f), f);
    speedBox_->setToolTip(tr("Playback speed (× real time)"));
    connect(speedBox_, &QComboBox::activated, this,
            [this](int i) { setSpeed(speedBox_->itemData(i).toInt()); });
    setSpeed(preferences::playbackSpeed.get());

    slider_->setRange(0, 1000);
    slider_->setToolTip(tr("Time shown in the pose view"));
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        if (settingSlider_)
            return;
        const double t = planEnd() * v / 1000.0;
        setTime(t);
        emit timeChanged(time_);
    });
    timeLabel_->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("8888.88 s")));
    timeLabel_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

    auto* controls = new QHBoxLayout;
    controls->setContentsMargins(4, 2, 4, 2);
    controls->addWidget(playButton_);
    controls->addWidget(speedBox_);
    controls->addWidget(slider_, 1);
    controls->addWidget(timeLabel_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addLayout(controls);
    layout->addWidget(canvas_, 1);

    timer_.setInterval(kTickMs);
    connect(&timer_, &QTimer::timeout, this, &PoseView::tick);
    connect(document_, &PlanDocument::computationChanged, this, &PoseView::computationChanged);
    connect(document_, &PlanDocument::machineChanged, this, &PoseView::updateDrawing);
    computationChanged();
}

PoseView::~PoseView() = default;

QWidget* PoseView::canvas() const {
    return canvas_;
}

double PoseView::planEnd() const {
    return computation_ ? profileEnd(computation_->profile) : 0;
}

std::size_t PoseView::sampleAt(double t) const {
    return computation_ ? nearestSample(computation_->profile, t) : 0;
}

double PoseView::sampleTime() const {
    return computation_ ? lpg::sampleTime(computation_->profile, sampleAt(time_)) : 0;
}

PoseState PoseView::stateAt(std::size_t k) const {
    const Machine* m = document_->machine();
    if (!m)
        return {};
    if (!computation_)
        return {std::vector<double>(m->dofs().size(), 0.0), 0};
    return poseState(computation_->profile, *m, k);
}

void PoseView::computationChanged() {
    auto c = document_->computation();
    computation_ = c && c->profile.size > 0 && !c->profile.columns.empty() ? c : nullptr;
    if (computation_)
        colours_ = ActuatorColours(computation_->profile.layout);
    time_ = std::clamp(time_, 0.0, planEnd());
    if (play1_ <= play0_ || play1_ > planEnd()) {
        play0_ = 0;
        play1_ = planEnd();
    }
    updateBounds();
    updateDrawing();
}

void PoseView::updateBounds() {
    sideBounds_ = topBounds_ = QRectF();
    const Machine* m = document_->machine();
    if (!m)
        return;
    const std::size_t n = computation_ ? computation_->profile.size : 1;
    const int samples = computation_ ? kBoundsSamples : 1;
    for (int i = 0; i <= samples; ++i) {
        const std::size_t k =
            n > 1 ? static_cast<std::size_t>((n - 1) * static_cast<double>(i) / samples) : 0;
        const PoseState state = stateAt(k);
        const PoseDrawing d = m->poseDrawing(state.q, state.payload_kg);
        sideBounds_ = unite(sideBounds_, boundsOf(d.side));
        topBounds_ = unite(topBounds_, boundsOf(d.top));
    }
    // Room for the pin labels.
    const double pad = 0.04 * std::max(sideBounds_.width(), sideBounds_.height());
    sideBounds_.adjust(-pad, -pad, pad, pad);
    const double tpad = 0.04 * std::max(topBounds_.width(), topBounds_.height());
    topBounds_.adjust(-tpad, -tpad, tpad, tpad);
}

void PoseView::updateDrawing() {
    const Machine* m = document_->machine();
    drawing_ = PoseDrawing();
    if (m) {
        const PoseState state = stateAt(sampleAt(time_));
        drawing_ = m->poseDrawing(state.q, state.payload_kg);
        // A pose outside the sampled ones still fits.
        sideBounds_ = unite(sideBounds_, boundsOf(drawing_.side));
        topBounds_ = unite(topBounds_, boundsOf(drawing_.top));
    }
    layoutAreas(canvas_->rect());
    updateControls();
    canvas_->update();
}

void PoseView::setTime(double t) {
    t = std::clamp(t, 0.0, planEnd());
    if (t == time_ && !drawing_.side.empty())
        return;
    time_ = t;
    updateDrawing();
}

void PoseView::setPlayRange(double t0, double t1) {
    play0_ = std::max(0.0, t0);
    play1_ = std::min(planEnd(), t1);
}

void PoseView::setSpeed(int factor) {
    speed_ = factor == 2 || factor == 5 ? factor : 1;
    speedBox_->setCurrentIndex(speedBox_->findData(speed_));
    preferences::playbackSpeed.set(speed_);
}

void PoseView::play() {
    if (!computation_ || timer_.isActive())
        return;
    if (time_ < play0_ || time_ >= play1_)
        time_ = play0_;
    clock_.start();
    timer_.start();
    updateControls();
}

void PoseView::pause() {
    timer_.stop();
    updateControls();
}

void PoseView::togglePlay() {
    if (isPlaying())
        pause();
    else
        play();
}

void PoseView::tick() {
    const double elapsed = clock_.restart() / 1000.0;
    if (!computation_ || play1_ <= play0_) {
        pause();
        return;
    }
    double t = time_ + elapsed * speed_;
    if (t > play1_)
        t = play0_ + std::fmod(t - play0_, play1_ - play0_);
    time_ = t;
    updateDrawing();
    emit timeChanged(time_);
}

void PoseView::updateControls() {
    const bool playing = timer_.isActive();
    play_->setText(playing ? tr("&Pause") : tr("&Play"));
    play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    play_->setEnabled(computation_ != nullptr);
    const double end = planEnd();
    settingSlider_ = true;
    slider_->setValue(end > 0 ? static_cast<int>(std::round(time_ / end * 1000)) : 0);
    settingSlider_ = false;
    timeLabel_->setText(formatQuantity(sampleTime(), QStringLiteral("s"), 6));
}

QStringList PoseView::stateText() const {
    QStringList lines;
    const Machine* m = document_->machine();
    if (!m || !computation_)
        return lines;
    const Profile& p = computation_->profile;
    const std::size_t k = sampleAt(time_);
    for (const DofInfo& d : m->dofs()) {
        const int c = positionChannel(p.layout, d.id);
        if (c < 0)
            continue;
        const ChannelSpec& s = p.layout.specs[static_cast<std::size_t>(c)];
        // Rounded to what a reader of the pose can see (0.01°, 1 mm, 0.1 rpm): the tail of a
        // ramp is not "1.9e-06°".
        const double step = d.kind == DofKind::Length  ? 1e-3
                            : d.kind == DofKind::Angle ? 1e-2
                                                       : 1e-1;
        const double value = displayValue(p, static_cast<std::size_t>(c), k);
        lines << tr("%1 %2 = %3")
                     .arg(machineText("Channel", s.label, document_->machine()),
                          toQString(d.symbol),
                          formatQuantity(std::round(value / step) * step + 0.0, unitText(s.unit),
                                         6));
    }
    const ChannelSpec& ps = p.layout.specs[p.layout.payload];
    lines << tr("Payload %1")
                 .arg(formatQuantity(displayValue(p, p.layout.payload, k), unitText(ps.unit), 4));
    return lines;
}

// --- drawing ----------------------------------------------------------------------------------

QString PoseView::stateLine(bool widest) const {
    // One item per value, unbreakable (no-break spaces), wrapped between items. `widest`
    // stands in the longest numbers, so the layout does not jump while the values change.
    QStringList items;
    const QString nbsp(QChar(0x00A0));
    const QString t = widest ? QStringLiteral("88888.88 s")
                             : formatQuantity(sampleTime(), QStringLiteral("s"), 6);
    items << tr("t = %1").arg(t);
    const QStringList state = stateText();
    for (const QString& line : state) {
        QString item = line;
        if (widest) {
            const qsizetype eq = item.indexOf(QLatin1Char('='));
            if (eq >= 0)
                item = item.left(eq + 1) + QStringLiteral(" −8888.8 kg");
        }
        items << item.replace(QLatin1Char(' '), nbsp);
    }
    return items.join(QStringLiteral("   "));
}

void PoseView::layoutAreas(const QRect& rect) {
    const QRectF r = QRectF(rect).adjusted(6, 4, -6, -6);
    QFont small = font();
    small.setPointSizeF(std::max(7.0, small.pointSizeF() - 1));
    const QFontMetricsF fm(small);
    const QString widest = stateLine(true);
    auto textHeight = [&](double width) {
        return fm.boundingRect(QRectF(0, 0, width, 1e4), Qt::TextWordWrap, widest).height() + 2;
    };
    const bool top = drawing_.has_top && !topBounds_.isNull();
    // Wide: the side view on the left, the values and the top view in a column at the right.
    if (top && r.width() > 1.25 * r.height()) {
        const double w = std::min(r.width() * 0.32, r.height() * 0.75);
        const double th = textHeight(w);
        if (th + w + 8 <= r.height()) {
            textArea_ = QRectF(r.right() - w, r.top(), w, th);
            topArea_ = QRectF(r.right() - w, r.bottom() - w, w, w);
            sideArea_ = QRectF(r.left(), r.top(), r.width() - w - 10, r.height());
            return;
        }
    }
    // Otherwise the values across the top, the side view under them, the top view in the
    // lower right corner.
    const double th = textHeight(r.width());
    textArea_ = QRectF(r.left(), r.top(), r.width(), th);
    const QRectF below(r.left(), r.top() + th + 4, r.width(), std::max(20.0, r.height() - th - 4));
    if (!top) {
        sideArea_ = below;
        topArea_ = QRectF();
        return;
    }
    if (below.width() > 1.25 * below.height()) {
        const double w = std::min(below.width() * 0.32, below.height());
        sideArea_ = QRectF(below.left(), below.top(), below.width() - w - 8, below.height());
        topArea_ = QRectF(below.right() - w, below.bottom() - w, w, w);
    } else {
        const double h = std::min(below.height() * 0.36, below.width());
        sideArea_ = QRectF(below.left(), below.top(), below.width(), below.height() - h - 6);
        topArea_ = QRectF(below.right() - h, below.bottom() - h, h, h);
    }
}

QTransform PoseView::sideTransform() const {
    return fitTransform(sideBounds_, sideArea_);
}

QTransform PoseView::topTransform() const {
    return fitTransform(topBounds_, topArea_.adjusted(4, 18, -4, -4));
}

void PoseView::paintCanvas(QPainter& p, const QRect& rect) {
    const QPalette pal = palette();
    p.fillRect(rect, pal.color(QPalette::Base));
    p.setRenderHint(QPainter::Antialiasing);
    const QColor text = pal.color(QPalette::WindowText);
    QFont small = font();
    small.setPointSizeF(std::max(7.0, small.pointSizeF() - 1));
    p.setFont(small);
    if (!computation_ || drawing_.side.empty()) {
        p.setPen(pal.color(QPalette::PlaceholderText));
        p.drawText(rect, Qt::AlignCenter | Qt::TextWordWrap,
                   document_->isComputing() ? tr("Computing…")
                                            : tr("No pose: the plan has errors (see the plan "
                                                 "check)."));
        return;
    }

    auto colourOf = [&](const PoseShape& s) {
        return s.actuator.empty() ? text : colours_.colour(s.actuator, pal);
    };
    auto drawShapes = [&](const std::vector<PoseShape>& shapes, const QTransform& t, bool labels) {
        const double scale = std::sqrt(std::abs(t.determinant()));
        // Bodies and the ground first, then links, cylinders, payload, pins on top.
        const ShapeKind order[] = {ShapeKind::Ground,   ShapeKind::Body,    ShapeKind::Wheel,
                                   ShapeKind::Axis,     ShapeKind::Payload, ShapeKind::Link,
                                   ShapeKind::Cylinder, ShapeKind::Pin};
        for (ShapeKind kind : order)
            for (const PoseShape& s : shapes) {
                if (s.kind != kind || s.points.empty())
                    continue;
                QPolygonF poly;
                for (const Point2& pt : s.points)
                    poly << t.map(toQt(pt));
                const QColor c = colourOf(s);
                switch (kind) {
                case ShapeKind::Ground: {
                    QColor g = text;
                    g.setAlphaF(0.55f);
                    p.setPen(QPen(g, 2));
                    p.drawPolyline(poly);
                    break;
                }
                case ShapeKind::Body: {
                    QColor fill = c;
                    fill.setAlphaF(0.22f);
                    p.setPen(QPen(c, 1.5));
                    p.setBrush(fill);
                    p.drawPolygon(poly);
                    p.setBrush(Qt::NoBrush);
                    break;
                }
                case ShapeKind::Wheel: {
                    const double r = std::max(2.0, s.size * scale);
                    QColor fill = c;
                    fill.setAlphaF(0.3f);
                    p.setPen(QPen(c, 1.5));
                    p.setBrush(fill);
                    p.drawEllipse(poly.front(), r, r);
                    p.setBrush(Qt::NoBrush);
                    break;
                }
                case ShapeKind::Axis:
                    p.setPen(QPen(c, 1.2, Qt::DashDotLine));
                    p.drawPolyline(poly);
                    break;
                case ShapeKind::Payload: {
                    QColor fill(0x9c, 0x6b, 0x3f); // material: brown on light and dark
                    p.setPen(QPen(fill.darker(130), 1));
                    p.setBrush(fill);
                    p.drawPolygon(poly);
                    p.setBrush(Qt::NoBrush);
                    break;
                }
                case ShapeKind::Link: {
                    QPen pen(c, std::max(2.0, s.size * scale), Qt::SolidLine, Qt::RoundCap,
                             Qt::RoundJoin);
                    p.setPen(pen);
                    p.drawPolyline(poly);
                    break;
                }
                case ShapeKind::Cylinder: {
                    if (poly.size() < 2)
                        break;
                    // Barrel from the base pin over 60 % of the length, the rod to the rod end.
                    const QPointF a = poly[0];
                    const QPointF b = poly[1];
                    const QPointF m = a + 0.6 * (b - a);
                    const double w = std::max(3.0, s.size * scale);
                    p.setPen(QPen(c, std::max(1.5, w * 0.4), Qt::SolidLine, Qt::RoundCap));
                    p.drawLine(a, b);
                    p.setPen(QPen(c, w, Qt::SolidLine, Qt::FlatCap));
                    p.drawLine(a, m);
                    break;
                }
                case ShapeKind::Pin: {
                    p.setPen(QPen(text, 1.2));
                    p.setBrush(pal.color(QPalette::Base));
                    p.drawEllipse(poly.front(), 3.5, 3.5);
                    p.setBrush(Qt::NoBrush);
                    if (labels && !s.label.empty()) {
                        p.setPen(text);
                        p.drawText(poly.front() + QPointF(5, -5), toQString(s.label));
                    }
                    break;
                }
                }
            }
    };

    const QTransform side = sideTransform();
    drawShapes(drawing_.side, side, true);
    // The tool point, in the highlight colour.
    drawnTip_ = side.map(toQt(drawing_.tip));
    p.setPen(QPen(pal.color(QPalette::Highlight), 2));
    p.drawLine(drawnTip_ - QPointF(6, 0), drawnTip_ + QPointF(6, 0));
    p.drawLine(drawnTip_ - QPointF(0, 6), drawnTip_ + QPointF(0, 6));

    if (!topArea_.isNull()) {
        QColor frame = text;
        frame.setAlphaF(0.3f);
        p.setPen(QPen(frame, 1));
        p.setBrush(Qt::NoBrush);
        p.drawRect(topArea_);
        p.setPen(text);
        p.drawText(topArea_.adjusted(4, 2, -4, 0), Qt::AlignLeft | Qt::AlignTop, tr("Top view"));
        p.save();
        p.setClipRect(topArea_);
        const QTransform top = topTransform();
        drawShapes(drawing_.top, top, false);
        // The heading of the first link against "forward" (+x), as drawn: a sign or offset
        // error in the swing convention shows here at a glance.
        const auto link =
            std::find_if(drawing_.top.begin(), drawing_.top.end(), [](const PoseShape& s) {
                return s.kind == ShapeKind::Link && s.points.size() >= 2;
            });
        if (link != drawing_.top.end()) {
            const Point2 a = link->points.front();
            const Point2 b = link->points.back();
            const double heading = std::atan2(b.y - a.y, b.x - a.x) * 180 / M_PI;
            const QPointF centre = top.map(QPointF(0, 0));
            const double r =
                std::max(12.0, 0.45 * QLineF(top.map(toQt(a)), top.map(toQt(b))).length());
            QColor ref = text;
            ref.setAlphaF(0.5f);
            p.setPen(QPen(ref, 1, Qt::DashLine));
            p.drawLine(centre, centre + QPointF(1.3 * r, 0));
            p.setPen(QPen(pal.color(QPalette::Highlight), 1.5));
            p.drawArc(QRectF(centre - QPointF(r, r), QSizeF(2 * r, 2 * r)), 0,
                      static_cast<int>(std::lround(heading * 16)));
            p.setPen(text);
            const double mid = heading / 2 * M_PI / 180;
            p.drawText(centre + QPointF((r + 6) * std::cos(mid), -(r + 6) * std::sin(mid) - 2),
                       formatQuantity(heading, QStringLiteral("°"), 3));
        }
        p.restore();
    }

    // Time and the DOF values.
    p.setPen(text);
    p.setFont(small);
    p.drawText(textArea_, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, stateLine(false));
}

} // namespace lpg::ui
