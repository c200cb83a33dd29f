#pragma once

// The pose view: the machine drawn from Machine::poseDrawing() at one time of the computed
// profile — the state is the profile's DOF position columns and payload at that sample — as a
// side view with labelled pins and, for a machine that slews, a small top view. A play button
// animates the cycle (1×, 2×, 5× real time). The colours are the charts' (ActuatorColours).
// Nothing here knows a machine type: it draws the shapes the machine describes.

#include "actuatorcolours.h"

#include "machines/pose.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QTransform>
#include <QWidget>

#include <memory>
#include <vector>

class QAction;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace lpg {
struct Computation;
struct PoseState;
} // namespace lpg

namespace lpg::ui {

class PlanDocument;
class PoseCanvas;

class PoseView : public QWidget {
    Q_OBJECT

public:
    explicit PoseView(PlanDocument* document, QWidget* parent = nullptr);
    ~PoseView() override;

    //! The time shown [s] (the nearest sample of the profile is drawn).
    double time() const { return time_; }
    //! Time of the sample drawn [s].
    double sampleTime() const;
    //! The window playback loops over [s] (the charts' visible window).
    void setPlayRange(double t0, double t1);
    bool isPlaying() const { return timer_.isActive(); }
    //! Playback speed: 1, 2 or 5 × real time.
    void setSpeed(int factor);
    int speed() const { return speed_; }
    QAction* playAction() const { return play_; }

    //! The drawing shown (model coordinates, metres) and the transforms the canvas draws it
    //! with (model → canvas pixels), for tests and tools.
    const PoseDrawing& drawing() const { return drawing_; }
    QTransform sideTransform() const;
    QTransform topTransform() const;
    //! Where the last paint drew the tool point, in canvas coordinates.
    QPointF drawnTip() const { return drawnTip_; }
    QWidget* canvas() const;
    //! The DOF values shown, "Boom θ1 = 45°" …
    QStringList stateText() const;

public slots:
    void setTime(double t);
    void play();
    void pause();
    void togglePlay();

signals:
    //! The user (slider) or the playback moved the time.
    void timeChanged(double t);

private:
    friend class PoseCanvas;
    void computationChanged();
    void updateDrawing();
    //! Side and top bounds over the whole plan, so the scale stays put while it plays.
    void updateBounds();
    //! The machine's state at sample k (profilequery.h); every DOF at 0 without a profile.
    PoseState stateAt(std::size_t k) const;
    std::size_t sampleAt(double t) const;
    double planEnd() const;
    void tick();
    void updateControls();
    void paintCanvas(QPainter& p, const QRect& rect);
    void layoutAreas(const QRect& rect);
    //! "t = 12 s   Boom θ1 = 45°   …" (with `widest`, placeholder numbers for the layout).
    QString stateLine(bool widest) const;

    PlanDocument* document_;
    std::shared_ptr<const Computation> computation_;
    ActuatorColours colours_;
    PoseDrawing drawing_;
    QRectF sideBounds_, topBounds_;        //!< [m]
    QRectF sideArea_, topArea_, textArea_; //!< canvas pixels
    QPointF drawnTip_;
    double time_ = 0;
    double play0_ = 0, play1_ = 0;
    int speed_ = 1;
    QTimer timer_;
    QElapsedTimer clock_;

    PoseCanvas* canvas_;
    QAction* play_;
    QToolButton* playButton_;
    QComboBox* speedBox_;
    QSlider* slider_;
    QLabel* timeLabel_;
    bool settingSlider_ = false;
};

} // namespace lpg::ui
