#include "chartpanel.h"

#include "chartview.h"

#include "plandocument.h"
#include "preferences.h"
#include "units.h"

#include "io/csvwriter.h"
#include "profile/compute.h"
#include "profile/decimate.h"

#include <QAction>
#include <QApplication>
#include <QChart>
#include <QClipboard>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGraphicsLayout>
#include <QImage>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QMenu>
#include <QPainter>
#include <QScrollArea>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QSvgGenerator>
#include <QToolBar>
#include <QVBoxLayout>
#include <QValueAxis>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lpg::ui {

namespace {

constexpr int kMinChartHeight = 86;  // pixels; below that the stack scrolls
constexpr double kSeriesWidth = 1.6; // pen width of an actuator's series [px]
constexpr double kTotalWidth = 2.4;  // pen width of the totals [px]
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
constexpr std::size_t kDenseSamplesPerPixel = 16; // above: thin aliased pens (see refreshChart)

QString channelLabel(const std::string& label, const Machine* machine) {
    return machineText("Channel", label, machine);
}

//! A step of 1, 2 or 5 × 10ⁿ that divides `span` into at most about `ticks` intervals.
double niceStep(double span, double ticks) {
    const double raw = span / std::max(1.0, ticks);
    if (!(raw > 0) || !std::isfinite(raw))
        return 1;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw * (1 - 1e-9))
            return m * mag;
    return 10 * mag;
}

//! printf format for tick labels at this step ("%.0f", "%.2f").
QString tickFormat(double step) {
    const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
    return QStringLiteral("%.%1f").arg(decimals);
}

bool isDark(const QPalette& p) {
    return p.color(QPalette::Base).lightness() < 128;
}

//! The quantity an axis of this chart shows in this display unit.
QString quantityName(ChartPanel::ChartKind kind, ChartPanel::LoadQuantity load,
                     const QString& unit) {
    using K = ChartPanel::ChartKind;
    switch (kind) {
    case K::Position:
        if (unit == QStringLiteral("°"))
            return ChartPanel::tr("Joint angle");
        if (unit == QStringLiteral("m"))
            return ChartPanel::tr("Position");
        return ChartPanel::tr("Speed");
    case K::Velocity:
        if (unit == QStringLiteral("°/s"))
            return ChartPanel::tr("Joint velocity");
        if (unit == QStringLiteral("m/s"))
            return ChartPanel::tr("Velocity");
        return ChartPanel::tr("Rate");
    case K::Acceleration:
        return ChartPanel::tr("Acceleration");
    case K::Load:
        switch (load) {
        case ChartPanel::LoadQuantity::Force:
            return ChartPanel::tr("Force");
        case ChartPanel::LoadQuantity::Pressure:
            return ChartPanel::tr("Pressure");
        case ChartPanel::LoadQuantity::Torque:
            return ChartPanel::tr("Torque");
        }
        break;
    case K::Power:
        return ChartPanel::tr("Power");
    }
    return {};
}

ChannelRole loadRole(ChartPanel::LoadQuantity q) {
    switch (q) {
    case ChartPanel::LoadQuantity::Force:
        return ChannelRole::Force;
    case ChartPanel::LoadQuantity::Pressure:
        return ChannelRole::Pressure;
    case ChartPanel::LoadQuantity::Torque:
        return ChannelRole::Torque;
    }
    return ChannelRole::Force;
}

//! The channel never changes over the plan (a DOF the plan does not move, a zero demand).
bool isConstant(const Profile& p, std::size_t c) {
    const Eigen::ArrayXd& col = p.columns[c];
    const double first = col.size() > 0 ? col[0] : 0;
    for (Eigen::Index k = 1; k < col.size(); ++k) // stops at the first change
        if (col[k] != first)
            return false;
    return true;
}

std::span<const double> columnSpan(const Profile& p, std::size_t c) {
    const Eigen::ArrayXd& col = p.columns[c];
    return {col.data(), static_cast<std::size_t>(col.size())};
}

} // namespace

//! One series of a chart, as derived from the channel layout.
struct ChartPanel::SeriesDef {
    std::size_t channel = kNone; //!< profile column; kNone for a legend-only toggle entry
    std::string key;             //!< visibility key "<chart kind>/<channel name>"
    QString name;                //!< legend text
    QString unit;                //!< display unit ("°", "kN")
    double scale = 1;            //!< display value = SI value × scale
    std::string colourKey;       //!< actuator id; "" with `total` for the neutral colour
    bool total = false;          //!< a plan total: neutral colour, thicker
    bool dashed = false;         //!< recoverable power
    int axis = 0;                //!< 0 = left axis, 1 = right axis
    int follows = -1;   //!< shown only while that series is (a recoverable with its demand)
    int group = -1;     //!< shown only while that legend entry is on (the dashed series)
    bool legend = true; //!< has a legend entry
};

//! A chart on screen with its series.
struct ChartPanel::Slot {
    ChartKind kind = ChartKind::Position;
    QString units[2];
    QString titles[2]; //!< "Joint angle [°]", drawn above the axes (see paintTitles)
    std::vector<SeriesDef> defs;
    QChart* chart = nullptr;
    ChartView* view = nullptr;
    QValueAxis* x = nullptr;
    QValueAxis* y[2] = {nullptr, nullptr};
    std::vector<QLineSeries*> lines;
    std::vector<bool> constant; //!< the series does not change over the whole plan
    std::vector<std::pair<double, double>> extent;      //!< time extent of the points shown
    std::optional<std::pair<double, double>> manual[2]; //!< y ranges set by a rubber band
    bool last = false;                                  //!< the bottom chart (time axis title)
    int plotWidth = 0;       //!< the width the series were decimated for [px]
    int plotHeight = 0;      //!< the height the value ticks were chosen for [px]
    double titleHeight = 16; //!< the row of the axis titles and the legend [px]
    bool dense = false;      //!< many samples per pixel: thin pens, no antialiasing
    double lo[2] = {std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()}; //!< data range per axis (refresh)
    double hi[2] = {-std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity()};
};

ChartPanel::ChartPanel(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , toolBar_(new QToolBar(this))
    , loadBox_(new QComboBox(this))
    , scroll_(new QScrollArea(this))
    , stack_(new QWidget)
    , stackLayout_(new QVBoxLayout(stack_))
    , cursorLabel_(new QLabel(this)) {
    setObjectName(QStringLiteral("ChartPanel"));

    resetZoom_ = new QAction(tr("Reset &Zoom"), this);
    resetZoom_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    resetZoom_->setToolTip(tr("Show the whole plan in every chart (Ctrl+0, or double-click)"));
    connect(resetZoom_, &QAction::triggered, this, &ChartPanel::resetZoom);

    horizontalZoom_ = new QAction(tr("&Horizontal Zoom Only"), this);
    horizontalZoom_->setCheckable(true);
    horizontalZoom_->setChecked(true);
    horizontalZoom_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_H));
    horizontalZoom_->setToolTip(tr("Rubber band zooms only the time axis; the value axes keep "
                                   "fitting the data"));
    connect(horizontalZoom_, &QAction::toggled, this, [this](bool on) {
        if (on) {
            for (auto& s : slots_)
                s->manual[0] = s->manual[1] = std::nullopt;
            refreshData();
        }
    });

    accelerations_ = new QAction(tr("Show &Accelerations"), this);
    accelerations_->setCheckable(true);
    accelerations_->setToolTip(tr("A chart of the joint accelerations"));
    connect(accelerations_, &QAction::toggled, this, &ChartPanel::setAccelerationsVisible);

    exportImage_ = new QAction(tr("Export &Charts…"), this);
    exportImage_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    exportImage_->setToolTip(tr("Save the stacked charts as a PNG or SVG image"));
    connect(exportImage_, &QAction::triggered, this, &ChartPanel::exportImageInteractively);

    copyCsv_ = new QAction(tr("&Copy Visible Range as CSV"), this);
    copyCsv_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
    copyCsv_->setToolTip(tr("Copy every visible series in the zoomed time window, at full "
                            "resolution, as CSV"));
    connect(copyCsv_, &QAction::triggered, this, &ChartPanel::copyVisibleRangeCsv);

    clearSecond_ = new QAction(tr("Clear Second Cursor"), this);
    clearSecond_->setEnabled(false);
    connect(clearSecond_, &QAction::triggered, this, [this] { setSecondCursorTime(std::nullopt); });

    loadBox_->addItem(tr("Force"), static_cast<int>(LoadQuantity::Force));
    loadBox_->addItem(tr("Pressure"), static_cast<int>(LoadQuantity::Pressure));
    loadBox_->addItem(tr("Torque"), static_cast<int>(LoadQuantity::Torque));
    loadBox_->setToolTip(tr("What the load chart shows: cylinder and traction forces [kN], "
                            "cylinder pressures [bar] or joint torques [kNm]"));
    connect(loadBox_, &QComboBox::activated, this, [this](int i) {
        setLoadQuantity(static_cast<LoadQuantity>(loadBox_->itemData(i).toInt()));
    });

    // The toolbar's own (short) labels: the menus keep the full texts.
    resetZoom_->setIconText(tr("Reset Zoom", "chart toolbar button; short"));
    horizontalZoom_->setIconText(tr("Horizontal Zoom Only", "chart toolbar button; short"));
    accelerations_->setIconText(tr("Accelerations", "chart toolbar button; short"));
    copyCsv_->setIconText(tr("Copy Range as CSV", "chart toolbar button; short"));
    exportImage_->setIconText(tr("Export Charts…", "chart toolbar button; short"));
    toolBar_->setIconSize(QSize(16, 16));
    toolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    toolBar_->addAction(resetZoom_);
    toolBar_->addAction(horizontalZoom_);
    toolBar_->addSeparator();
    auto* loadLabel = new QLabel(tr("Load:"), this);
    loadLabel->setBuddy(loadBox_);
    loadLabel->setContentsMargins(4, 0, 4, 0);
    toolBar_->addWidget(loadLabel);
    toolBar_->addWidget(loadBox_);
    toolBar_->addAction(accelerations_);
    toolBar_->addSeparator();
    toolBar_->addAction(copyCsv_);
    toolBar_->addAction(exportImage_);

    stackLayout_->setContentsMargins(0, 0, 0, 0);
    stackLayout_->setSpacing(0);
    placeholder_ = new QLabel(stack_);
    placeholder_->setAlignment(Qt::AlignCenter);
    placeholder_->setWordWrap(true);
    placeholder_->setEnabled(false); // the placeholder colour
    stackLayout_->addWidget(placeholder_, 1);
    scroll_->setWidget(stack_);
    scroll_->setWidgetResizable(true);
    scroll_->setFrameShape(QFrame::NoFrame);
    scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

    cursorLabel_->setObjectName(QStringLiteral("chartCursor"));
    cursorLabel_->setWordWrap(true);
    cursorLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    cursorLabel_->setContentsMargins(6, 2, 6, 2);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(toolBar_);
    layout->addWidget(scroll_, 1);
    layout->addWidget(cursorLabel_);

    connect(document_, &PlanDocument::computationChanged, this, &ChartPanel::computationChanged);
    computationChanged();
}

ChartPanel::~ChartPanel() {
    clearCharts();
}

// --- data -------------------------------------------------------------------------------------

double ChartPanel::planEnd() const {
    if (!computation_ || computation_->profile.size == 0)
        return 0;
    const Profile& p = computation_->profile;
    return static_cast<double>(p.size - 1) * p.dt;
}

void ChartPanel::computationChanged() {
    QElapsedTimer clock;
    clock.start();
    computation_ = document_->computation();
    const bool hasProfile =
        computation_ && computation_->profile.size > 0 && !computation_->profile.columns.empty();
    if (!hasProfile) {
        // Nothing to draw (the plan has errors): the charts stay, empty, with their zoom for
        // when the plan computes again, and say why.
        computation_.reset();
        taskWindows_.clear();
        refreshData();
        updateCursorLabel();
        updatePlaceholder();
        lastUpdateMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
        emit updated();
        return;
    }
    colours_ = ActuatorColours(computation_->profile.layout);
    buildTaskWindows();

    const double end = planEnd();
    if (!zoomed_ || view0_ >= end) {
        view0_ = 0;
        view1_ = end > 0 ? end : 1;
        zoomed_ = false;
    } else {
        view1_ = std::min(view1_, end);
    }
    cursor_ = std::clamp(cursor_, 0.0, std::max(end, 0.0));
    if (second_)
        second_ = std::clamp(*second_, 0.0, std::max(end, 0.0));
    rebuild();
    refreshData();
    updateCursorLabel();
    updatePlaceholder();
    lastUpdateMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    emit updated();
}

void ChartPanel::updatePlaceholder() {
    placeholder_->setVisible(slots_.empty());
    placeholder_->setText(document_->isComputing() && !computation_
                              ? tr("Computing…")
                              : tr("No charts: the plan has errors (see the plan check)."));
}

void ChartPanel::buildTaskWindows() {
    taskWindows_.clear();
    if (!computation_)
        return;
    const Schedule& s = computation_->schedule;
    taskWindows_.resize(s.tasks.size());
    for (const TaskInstance& i : s.instances)
        if (i.task >= 0 && static_cast<std::size_t>(i.task) < taskWindows_.size())
            taskWindows_[static_cast<std::size_t>(i.task)].emplace_back(i.start_s, i.end_s);
    for (auto& w : taskWindows_)
        std::sort(w.begin(), w.end());
}

std::vector<std::pair<ChartPanel::ChartKind, std::vector<ChartPanel::SeriesDef>>>
ChartPanel::chartDefinitions() const {
    std::vector<std::pair<ChartKind, std::vector<SeriesDef>>> charts;
    if (!computation_)
        return charts;
    const ChannelLayout& layout = computation_->profile.layout;
    const Summary& summary = computation_->summary;

    auto dofLabel = [&](const std::string& dof) {
        for (const ChannelSpec& s : layout.specs)
            if (s.role == ChannelRole::Position && s.dof == dof)
                return channelLabel(s.label, document_->machine());
        return toQString(dof);
    };
    auto actuatorLabel = [&](const std::string& id) {
        if (const ActuatorSummary* a = summary.findActuator(id); a && !a->label.empty())
            return channelLabel(a->label, document_->machine());
        return toQString(id);
    };
    auto series = [&](ChartKind kind, std::size_t c) {
        const ChannelSpec& spec = layout.specs[c];
        SeriesDef d;
        d.channel = c;
        d.key = std::to_string(static_cast<int>(kind)) + '/' + spec.name;
        d.unit = unitText(spec.unit);
        d.scale = spec.scale;
        return d;
    };
    // Charts of one role per channel, split by display unit: the unit with the most series on
    // the left axis, the next on the right (its legend entries say so), further units in a
    // chart of their own.
    auto byUnit = [&](ChartKind kind, std::vector<SeriesDef> defs) {
        std::vector<std::pair<QString, int>> units;
        for (const SeriesDef& d : defs) {
            auto it = std::find_if(units.begin(), units.end(),
                                   [&](const auto& u) { return u.first == d.unit; });
            if (it == units.end())
                units.emplace_back(d.unit, 1);
            else
                ++it->second;
        }
        std::stable_sort(units.begin(), units.end(),
                         [](const auto& a, const auto& b) { return a.second > b.second; });
        for (std::size_t u0 = 0; u0 < units.size(); u0 += 2) {
            std::vector<SeriesDef> chart;
            for (SeriesDef d : defs) {
                if (d.unit == units[u0].first) {
                    d.axis = 0;
                } else if (u0 + 1 < units.size() && d.unit == units[u0 + 1].first) {
                    d.axis = 1;
                    d.name = tr("%1 (right axis, %2)").arg(d.name, d.unit);
                } else {
                    continue;
                }
                chart.push_back(std::move(d));
            }
            charts.emplace_back(kind, std::move(chart));
        }
    };

    for (ChartKind kind : {ChartKind::Position, ChartKind::Velocity, ChartKind::Acceleration}) {
        if (kind == ChartKind::Acceleration && !showAccel_)
            continue;
        const ChannelRole role = kind == ChartKind::Position   ? ChannelRole::Position
                                 : kind == ChartKind::Velocity ? ChannelRole::Velocity
                                                               : ChannelRole::Acceleration;
        std::vector<SeriesDef> defs;
        for (std::size_t c = 0; c < layout.specs.size(); ++c) {
            const ChannelSpec& spec = layout.specs[c];
            if (spec.role != role)
                continue;
            SeriesDef d = series(kind, c);
            d.name = dofLabel(spec.dof);
            d.colourKey = colours_.actuatorOfDof(spec.dof);
            defs.push_back(std::move(d));
        }
        if (!defs.empty())
            byUnit(kind, std::move(defs));
    }

    {
        const ChannelRole role = loadRole(load_);
        std::vector<SeriesDef> defs;
        for (std::size_t c = 0; c < layout.specs.size(); ++c) {
            const ChannelSpec& spec = layout.specs[c];
            if (spec.role != role)
                continue;
            SeriesDef d = series(ChartKind::Load, c);
            d.name = channelLabel(spec.label, document_->machine());
            d.colourKey = spec.actuator;
            defs.push_back(std::move(d));
        }
        if (!defs.empty())
            byUnit(ChartKind::Load, std::move(defs));
    }

    if (!layout.demands.empty()) {
        std::vector<SeriesDef> defs;
        const QString firstUnit = unitText(layout.specs[layout.demands.front()].unit);
        auto add = [&](SeriesDef d) {
            d.axis = d.unit == firstUnit || d.channel == kNone ? 0 : 1;
            defs.push_back(std::move(d));
            return static_cast<int>(defs.size()) - 1;
        };
        std::vector<std::pair<std::string, int>> demandOf;
        for (std::size_t c : layout.demands) {
            SeriesDef d = series(ChartKind::Power, c);
            d.name = actuatorLabel(layout.specs[c].actuator);
            d.colourKey = layout.specs[c].actuator;
            demandOf.emplace_back(layout.specs[c].actuator, add(std::move(d)));
        }
        int total = -1;
        if (layout.hasTotals()) {
            SeriesDef d = series(ChartKind::Power, layout.total_demand);
            d.name = tr("Total");
            d.total = true;
            total = add(std::move(d));
        }
        if (!layout.recoverables.empty()) {
            SeriesDef toggle;
            toggle.key = std::to_string(static_cast<int>(ChartKind::Power)) + "/recoverable";
            toggle.name = tr("Recoverable");
            toggle.unit = firstUnit;
            toggle.total = true;
            toggle.dashed = true;
            const int group = add(std::move(toggle));
            for (std::size_t c : layout.recoverables) {
                SeriesDef d = series(ChartKind::Power, c);
                d.name = tr("%1 recoverable").arg(actuatorLabel(layout.specs[c].actuator));
                d.colourKey = layout.specs[c].actuator;
                d.dashed = true;
                d.legend = false;
                d.group = group;
                for (const auto& [id, index] : demandOf)
                    if (id == layout.specs[c].actuator)
                        d.follows = index;
                add(std::move(d));
            }
            if (layout.hasTotals()) {
                SeriesDef d = series(ChartKind::Power, layout.total_recoverable);
                d.name = tr("Total recoverable");
                d.total = true;
                d.dashed = true;
                d.legend = false;
                d.group = group;
                d.follows = total;
                add(std::move(d));
            }
        }
        charts.emplace_back(ChartKind::Power, std::move(defs));
    }
    return charts;
}

void ChartPanel::clearCharts() {
    for (auto& s : slots_)
        delete s->view; // owns the chart
    slots_.clear();
}

void ChartPanel::rebuild() {
    // Which load quantities this machine has; fall back to one it has.
    if (computation_) {
        const ChannelLayout& layout = computation_->profile.layout;
        auto has = [&](LoadQuantity q) {
            return std::any_of(layout.specs.begin(), layout.specs.end(),
                               [&](const ChannelSpec& s) { return s.role == loadRole(q); });
        };
        for (int i = 0; i < loadBox_->count(); ++i) {
            const auto q = static_cast<LoadQuantity>(loadBox_->itemData(i).toInt());
            if (auto* model = qobject_cast<QStandardItemModel*>(loadBox_->model()))
                model->item(i)->setEnabled(has(q));
        }
        if (!has(load_))
            for (LoadQuantity q :
                 {LoadQuantity::Force, LoadQuantity::Pressure, LoadQuantity::Torque})
                if (has(q)) {
                    load_ = q;
                    break;
                }
        loadBox_->setCurrentIndex(loadBox_->findData(static_cast<int>(load_)));
    }

    std::string signature = std::to_string(static_cast<int>(load_)) + (showAccel_ ? "a" : "-");
    if (computation_) {
        for (const ChannelSpec& s : computation_->profile.layout.specs) {
            signature += '|';
            signature += s.name;
        }
        for (const ActuatorSummary& a : computation_->summary.actuators) {
            signature += '|';
            signature += a.label;
        }
    }
    if (signature == signature_ && !slots_.empty()) {
        // Same charts; only the data changed. The "constant" defaults may have.
        for (auto& s : slots_) {
            for (std::size_t i = 0; i < s->defs.size(); ++i) {
                const SeriesDef& d = s->defs[i];
                s->constant[i] = d.channel != kNone && isConstant(computation_->profile, d.channel);
            }
            applyVisibility(*s);
        }
        return;
    }
    signature_ = signature;
    clearCharts();

    const auto defs = chartDefinitions();
    for (std::size_t ci = 0; ci < defs.size(); ++ci) {
        auto slot = std::make_unique<Slot>();
        Slot& s = *slot;
        s.defs = defs[ci].second;
        const ChartKind kind = defs[ci].first;
        s.kind = kind;
        for (const SeriesDef& d : s.defs)
            if (s.units[d.axis].isEmpty())
                s.units[d.axis] = d.unit;

        s.chart = new QChart;
        s.chart->setAnimationOptions(QChart::NoAnimation);
        s.chart->setBackgroundRoundness(0);
        s.chart->setMargins(QMargins(0, 0, 0, 0));
        s.chart->layout()->setContentsMargins(0, 0, 0, 0);
        s.chart->setLocalizeNumbers(true);
        QLocale locale;
        locale.setNumberOptions(QLocale::OmitGroupSeparator); // "1000", as everywhere in LPG
        s.chart->setLocale(locale);
        // QChartView takes its minimum size from the chart's (legend, axes, a plot area):
        // explicit here, so four charts fit a small window before the stack scrolls.
        s.chart->setMinimumSize(QSizeF(200, kMinChartHeight));
        QLegend* legend = s.chart->legend();
        legend->detachFromChart();
        legend->setAlignment(Qt::AlignTop);
        legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
        legend->setBackgroundVisible(false);
        legend->setShowToolTips(true);

        s.x = new QValueAxis;
        s.x->setTickType(QValueAxis::TicksDynamic);
        s.x->setTickAnchor(0);
        s.x->setMinorTickCount(0);
        s.chart->addAxis(s.x, Qt::AlignBottom);
        for (int a = 0; a < 2; ++a) {
            if (s.units[a].isEmpty())
                continue;
            s.y[a] = new QValueAxis;
            s.y[a]->setTickType(QValueAxis::TicksDynamic);
            s.y[a]->setTickAnchor(0);
            s.y[a]->setMinorTickCount(0);
            s.titles[a] = tr("%1 [%2]").arg(quantityName(kind, load_, s.units[a]), s.units[a]);
            if (a == 1)
                s.y[a]->setGridLineVisible(false);
            s.chart->addAxis(s.y[a], a == 0 ? Qt::AlignLeft : Qt::AlignRight);
        }
        for (std::size_t i = 0; i < s.defs.size(); ++i) {
            const SeriesDef& d = s.defs[i];
            auto* line = new QLineSeries;
            line->setName(d.name);
            s.chart->addSeries(line);
            line->attachAxis(s.x);
            line->attachAxis(s.y[d.axis] ? s.y[d.axis] : s.y[0]);
            s.lines.push_back(line);
            s.constant.push_back(d.channel != kNone &&
                                 isConstant(computation_->profile, d.channel));
            s.extent.emplace_back(0, 0);
        }
        const int index = static_cast<int>(ci);
        for (std::size_t i = 0; i < s.lines.size(); ++i) {
            const auto markers = legend->markers(s.lines[i]);
            for (QLegendMarker* m : markers)
                connect(m, &QLegendMarker::clicked, this,
                        [this, index, i] { toggleSeries(index, static_cast<int>(i)); });
        }
        s.view = new ChartView(this, index, s.chart, stack_);
        s.view->setMinimumHeight(kMinChartHeight);
        stackLayout_->addWidget(s.view, 1);
        slots_.push_back(std::move(slot));
    }
    if (!slots_.empty()) {
        // The bottom chart also holds the time axis labels and title: taller by that much,
        // so the plots are the same height (the layout shares out the rest equally).
        Slot& last = *slots_.back();
        last.last = true;
        const int extra = 2 * QFontMetrics(labelFont()).height() + 6;
        last.chart->setMinimumSize(QSizeF(200, kMinChartHeight + extra));
        last.view->setMinimumHeight(kMinChartHeight + extra);
    }
    applyPalette();
    for (auto& s : slots_)
        applyVisibility(*s);
    layoutCharts();
}

bool ChartPanel::userVisible(const Slot& s, std::size_t i) const {
    const SeriesDef& d = s.defs[i];
    // By default a series that never changes (a DOF the plan does not move, a zero demand)
    // starts hidden; its legend entry stays, dimmed, to show it.
    const bool byDefault = d.channel == kNone || !s.constant[i];
    if (!d.legend)
        return byDefault;
    for (const auto& [key, visible] : userVisibility_)
        if (key == d.key)
            return visible;
    return byDefault;
}

bool ChartPanel::effectiveVisible(const Slot& s, std::size_t i) const {
    const SeriesDef& d = s.defs[i];
    if (!userVisible(s, i))
        return false;
    if (d.follows >= 0 && !effectiveVisible(s, static_cast<std::size_t>(d.follows)))
        return false;
    if (d.group >= 0 && !userVisible(s, static_cast<std::size_t>(d.group)))
        return false;
    return true;
}

void ChartPanel::applyVisibility(Slot& s) {
    const QColor text = palette().color(QPalette::WindowText);
    QColor dim = text;
    dim.setAlphaF(0.35f);
    for (std::size_t i = 0; i < s.lines.size(); ++i) {
        const SeriesDef& d = s.defs[i];
        const bool on = effectiveVisible(s, i);
        s.lines[i]->setVisible(on || d.channel == kNone);
        // The legend shows the user's choice (a recoverable entry stays lit while its
        // demand is off), dimmed when off.
        const bool lit = userVisible(s, i);
        for (QLegendMarker* m : s.chart->legend()->markers(s.lines[i])) {
            m->setVisible(d.legend);
            m->setLabelBrush(lit ? text : dim);
            QPen pen = s.lines[i]->pen();
            QColor c = pen.color();
            c.setAlphaF(lit ? 1.0f : 0.3f);
            pen.setColor(c);
            m->setPen(pen);
            m->setBrush(c);
        }
    }
}

void ChartPanel::applyPalette() {
    const QPalette pal = palette();
    const QColor base = pal.color(QPalette::Base);
    const QColor text = pal.color(QPalette::WindowText);
    QColor grid = text;
    grid.setAlphaF(isDark(pal) ? 0.18f : 0.14f);
    QColor axisLine = text;
    axisLine.setAlphaF(0.45f);
    const QFont labelFont = this->labelFont();
    for (auto& sp : slots_) {
        Slot& s = *sp;
        s.chart->setBackgroundBrush(base);
        s.chart->setBackgroundPen(Qt::NoPen);
        s.chart->setPlotAreaBackgroundVisible(false);
        s.view->setBackgroundBrush(base);
        s.chart->legend()->setLabelColor(text);
        s.chart->legend()->setFont(labelFont);
        for (QValueAxis* axis : {s.x, s.y[0], s.y[1]}) {
            if (!axis)
                continue;
            axis->setLabelsColor(text);
            axis->setLabelsFont(labelFont);
            axis->setTitleBrush(text);
            axis->setTitleFont(labelFont);
            axis->setLinePenColor(axisLine);
            axis->setGridLineColor(grid);
        }
        applyPens(s);
    }
}

void ChartPanel::applyPens(Slot& s) {
    const QPalette pal = palette();
    for (std::size_t i = 0; i < s.lines.size(); ++i) {
        const SeriesDef& d = s.defs[i];
        QPen pen(d.total ? ActuatorColours::totalColour(pal) : colours_.colour(d.colourKey, pal));
        // Dense: the raster engine's fast path (1 px, aliased) instead of stroking each of the
        // thousands of vertical min/max strokes.
        pen.setWidthF(s.dense ? (d.total ? 2.0 : 1.0) : (d.total ? kTotalWidth : kSeriesWidth));
        pen.setCapStyle(Qt::FlatCap);
        if (d.dashed && s.dense) {
            // Dashes along thousands of vertical strokes cost 40 ms a paint and read as a
            // smear: a light solid band instead (the legend marker shows which style).
            QColor light = pen.color();
            light.setAlphaF(0.45f);
            pen.setColor(light);
        } else if (d.dashed) {
            pen.setDashPattern({4, 3});
        }
        s.lines[i]->setPen(pen);
    }
    applyVisibility(s);
}

void ChartPanel::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::StyleChange) {
        applyPalette();
        repaintOverlays();
    } else if (event->type() == QEvent::FontChange) {
        applyPalette();
        layoutCharts();
    }
}

// --- layout -----------------------------------------------------------------------------------

QFont ChartPanel::labelFont() const {
    QFont f = font();
    f.setPointSizeF(std::max(7.0, f.pointSizeF() - 1));
    return f;
}

QFont ChartPanel::titleFont() const {
    QFont f = labelFont();
    f.setBold(true);
    return f;
}

void ChartPanel::layoutChart(Slot& s, QSizeF size, bool last) {
    const QFontMetrics fm(labelFont());
    const QFontMetrics tfm(titleFont());
    const bool anyRight =
        std::any_of(slots_.begin(), slots_.end(), [](const auto& sp) { return sp->y[1]; });
    // Room for the tick labels, the same in every chart so the plot areas line up on the
    // shared time axis. The axis titles are drawn above the plot, beside the legend, so a
    // short chart keeps them readable.
    const double side = fm.horizontalAdvance(QStringLiteral("−8888.8")) + 10;
    const double left = side;
    const double right = anyRight ? side : fm.horizontalAdvance(QStringLiteral("8888")) / 2.0 + 8;
    const double width = std::max(40.0, size.width() - left - right);
    const double title0 = tfm.horizontalAdvance(s.titles[0]) + 14;
    const double title1 = s.titles[1].isEmpty() ? 0 : tfm.horizontalAdvance(s.titles[1]) + 14;
    const double legendLeft = std::max(left, 6 + title0);
    const double legendWidth = std::max(40.0, size.width() - 6 - title1 - legendLeft);

    // The legend on top, in as many rows as its entries need.
    double rowWidth = 0;
    int rows = 1;
    for (std::size_t i = 0; i < s.defs.size(); ++i) {
        if (!s.defs[i].legend)
            continue;
        const double w = fm.horizontalAdvance(s.defs[i].name) + fm.height() * 2.2 + 10;
        if (rowWidth > 0 && rowWidth + w > legendWidth) {
            ++rows;
            rowWidth = 0;
        }
        rowWidth += w;
    }
    const double legendHeight = rows * (fm.height() + 4) + 2;
    // Tick labels and the time axis title on the bottom chart only: the axis is shared.
    const double bottom = last ? 2 * fm.height() + 12 : 6;
    const double top = legendHeight + 3;
    s.titleHeight = fm.height() + 4;
    s.chart->legend()->setGeometry(QRectF(legendLeft, 0, legendWidth, legendHeight));
    s.chart->legend()->update();
    s.chart->setPlotArea(QRectF(left, top, width, std::max(20.0, size.height() - top - bottom)));
    s.x->setLabelsVisible(last);
    s.x->setTitleText(last ? tr("Time [s]") : QString());
    s.chart->layout()->activate();
}

void ChartPanel::paintTitles(const Slot& s, QPainter* painter, double width) const {
    painter->save();
    painter->setFont(titleFont());
    painter->setPen(palette().color(QPalette::WindowText));
    const QFontMetrics fm(titleFont());
    painter->drawText(QRectF(6, 0, width, s.titleHeight), Qt::AlignLeft | Qt::AlignVCenter,
                      s.titles[0]);
    if (!s.titles[1].isEmpty() && s.y[1] && s.y[1]->isVisible())
        painter->drawText(QRectF(0, 0, width - 6, s.titleHeight), Qt::AlignRight | Qt::AlignVCenter,
                          s.titles[1]);
    painter->restore();
}

void ChartPanel::layoutCharts() {
    for (auto& s : slots_) {
        layoutChart(*s, s->view->viewport()->size(), s->last);
        refreshChart(*s);
    }
}

void ChartPanel::viewResized(int chart) {
    if (chart < 0 || chart >= chartCount())
        return;
    Slot& s = *slots_[static_cast<std::size_t>(chart)];
    layoutChart(s, s.view->viewport()->size(), s.last);
    // The width sets the decimation, the height the value ticks.
    if (static_cast<int>(s.chart->plotArea().width()) != s.plotWidth ||
        static_cast<int>(s.chart->plotArea().height()) != s.plotHeight)
        refreshChart(s);
}

// --- series data ------------------------------------------------------------------------------

void ChartPanel::refreshData() {
    std::vector<Slot*> all;
    for (auto& s : slots_)
        all.push_back(s.get());
    refreshCharts(all);
    repaintOverlays();
}

void ChartPanel::refreshChart(Slot& s) {
    refreshCharts({&s});
}

void ChartPanel::refreshCharts(const std::vector<Slot*>& charts) {
    // One job per visible series: decimation of the visible window to the plot width, run in
    // parallel (it only reads the immutable profile); series and axes are set afterwards on
    // this thread, axes first while the series are empty — Qt Charts recomputes a series'
    // geometry on every axis change, and that costs as much as the new data.
    struct Job {
        Slot* slot;
        std::size_t series;
        std::size_t columns;
        QList<QPointF> points;
        double lo = std::numeric_limits<double>::infinity();
        double hi = -std::numeric_limits<double>::infinity();
    };
    std::vector<Job> jobs;
    SampleRange range;
    if (computation_) {
        const Profile& p = computation_->profile;
        range = sampleRange(view0_, view1_, p.dt, p.size);
    }
    for (Slot* sp : charts) {
        Slot& s = *sp;
        s.plotWidth = static_cast<int>(s.chart->plotArea().width());
        s.plotHeight = static_cast<int>(s.chart->plotArea().height());
        const auto columns = static_cast<std::size_t>(std::max(50, s.plotWidth));
        for (std::size_t i = 0; i < s.lines.size(); ++i) {
            s.extent[i] = {0, 0};
            if (computation_ && s.defs[i].channel != kNone && effectiveVisible(s, i))
                jobs.push_back({&s, i, columns, {}});
        }
    }
    if (computation_) {
        const Profile& p = computation_->profile;
        const std::span<const double> time = columnSpan(p, p.layout.time);
        auto run = [&](Job& j) {
            const SeriesDef& d = j.slot->defs[j.series];
            const std::span<const double> values = columnSpan(p, d.channel);
            std::vector<std::size_t> kept;
            decimateMinMax(values, range, j.columns, kept);
            j.points.resize(static_cast<qsizetype>(kept.size()));
            for (std::size_t k = 0; k < kept.size(); ++k) {
                const double v = values[kept[k]] * d.scale;
                j.points[static_cast<qsizetype>(k)] = QPointF(time[kept[k]], v);
                j.lo = std::min(j.lo, v);
                j.hi = std::max(j.hi, v);
            }
        };
        if (range.size() * jobs.size() > 200000)
            QtConcurrent::blockingMap(jobs, run);
        else
            std::for_each(jobs.begin(), jobs.end(), run);
    }
    for (const Job& j : jobs) {
        const int axis = j.slot->defs[j.series].axis;
        j.slot->lo[axis] = std::min(j.slot->lo[axis], j.lo);
        j.slot->hi[axis] = std::max(j.slot->hi[axis], j.hi);
    }
    for (Slot* sp : charts) {
        Slot& s = *sp;
        const Ranges r = chartRanges(s, range.size());
        const bool axesChange =
            r.x != std::make_pair(s.x->min(), s.x->max()) ||
            (s.y[0] && r.y[0] != std::make_pair(s.y[0]->min(), s.y[0]->max())) ||
            (s.y[1] && r.y[1] != std::make_pair(s.y[1]->min(), s.y[1]->max()));
        for (std::size_t i = 0; i < s.lines.size(); ++i) {
            const bool shown = std::any_of(jobs.begin(), jobs.end(), [&](const Job& j) {
                return j.slot == &s && j.series == i;
            });
            if ((axesChange || !shown) && s.lines[i]->count() > 0)
                s.lines[i]->clear();
        }
        applyRanges(s, r);
    }
    for (Job& j : jobs) {
        j.slot->lines[j.series]->replace(j.points);
        if (!j.points.isEmpty())
            j.slot->extent[j.series] = {j.points.front().x(), j.points.back().x()};
    }
}

ChartPanel::Ranges ChartPanel::chartRanges(Slot& s, std::size_t samples) {
    Ranges r;
    const QRectF plot = s.chart->plotArea();
    r.x = {view0_, view1_};
    r.xStep = niceStep(std::max(view1_ - view0_, 1e-9), std::max(2.0, plot.width() / 90));
    // Decimated from many samples per pixel the lines are vertical strokes in every column:
    // antialiased, wide pens cost many times the time and show nothing more.
    r.dense =
        samples > kDenseSamplesPerPixel * static_cast<std::size_t>(std::max(50.0, plot.width()));
    for (int a = 0; a < 2; ++a) {
        const double lo = s.lo[a];
        const double hi = s.hi[a];
        s.lo[a] = std::numeric_limits<double>::infinity();
        s.hi[a] = -std::numeric_limits<double>::infinity();
        double y0 = 0, y1 = 1;
        if (s.manual[a]) {
            std::tie(y0, y1) = *s.manual[a];
        } else if (lo <= hi) {
            // The data with a little room above and below (a value at 0 stays off the axis).
            const double pad = std::max(0.04 * (hi - lo), 1e-9 * std::max(1.0, std::abs(hi)));
            y0 = lo - pad;
            y1 = hi + pad;
            if (hi - lo < 1e-9 * std::max(1.0, std::abs(hi))) { // flat
                y0 = lo - std::max(1.0, std::abs(lo) * 0.1);
                y1 = hi + std::max(1.0, std::abs(hi) * 0.1);
            }
        }
        // Ticks at multiples of a 1-2-5 step at least 1.7 label heights apart (Qt Charts
        // mislabels dynamic ticks whose labels would overlap).
        const double minSpacing = 1.7 * QFontMetricsF(labelFont()).height();
        const double step = niceStep(y1 - y0, std::max(1.0, plot.height() / minSpacing));
        r.y[a] = {y0, y1};
        r.yStep[a] = step;
    }
    return r;
}

void ChartPanel::applyRanges(Slot& s, const Ranges& r) {
    if (r.dense != s.dense) {
        s.dense = r.dense;
        applyPens(s);
    }
    s.view->setRenderHint(QPainter::Antialiasing, !r.dense);
    s.x->setRange(r.x.first, r.x.second);
    s.x->setTickInterval(r.xStep);
    s.x->setLabelFormat(tickFormat(r.xStep));
    for (int a = 0; a < 2; ++a) {
        QValueAxis* axis = s.y[a];
        if (!axis)
            continue;
        axis->setRange(r.y[a].first, r.y[a].second);
        axis->setTickInterval(r.yStep[a]);
        axis->setLabelFormat(tickFormat(r.yStep[a]));
        const bool anyVisible = [&] {
            for (std::size_t i = 0; i < s.defs.size(); ++i)
                if (s.defs[i].axis == a && s.defs[i].channel != kNone && effectiveVisible(s, i))
                    return true;
            return a == 0;
        }();
        axis->setVisible(anyVisible);
    }
}

// --- time window ------------------------------------------------------------------------------

void ChartPanel::setTimeRange(double t0, double t1) {
    const double end = planEnd();
    if (end <= 0)
        return;
    if (t1 < t0)
        std::swap(t0, t1);
    const double dt = computation_ ? computation_->profile.dt : 0.01;
    const double minSpan = std::min(end, std::max(4 * dt, 1e-3));
    if (t1 - t0 < minSpan) {
        const double mid = 0.5 * (t0 + t1);
        t0 = mid - 0.5 * minSpan;
        t1 = mid + 0.5 * minSpan;
    }
    const double span = std::min(t1 - t0, end);
    if (t0 < 0) {
        t0 = 0;
        t1 = span;
    }
    if (t1 > end) {
        t1 = end;
        t0 = end - span;
    }
    if (t0 == view0_ && t1 == view1_)
        return;
    view0_ = t0;
    view1_ = t1;
    zoomed_ = t0 > 0 || t1 < end;
    refreshData();
    emit timeRangeChanged(view0_, view1_);
}

void ChartPanel::resetZoom() {
    for (auto& s : slots_)
        s->manual[0] = s->manual[1] = std::nullopt;
    const double end = planEnd();
    view0_ = 0;
    view1_ = end > 0 ? end : 1;
    zoomed_ = false;
    refreshData();
    emit timeRangeChanged(view0_, view1_);
}

void ChartPanel::setHorizontalZoomOnly(bool on) {
    horizontalZoom_->setChecked(on);
}

bool ChartPanel::horizontalZoomOnly() const {
    return horizontalZoom_->isChecked();
}

void ChartPanel::zoomTime(double t, double factor) {
    const double span = view1_ - view0_;
    const double t0 = t - (t - view0_) * factor;
    setTimeRange(t0, t0 + span * factor);
}

void ChartPanel::setLoadQuantity(LoadQuantity q) {
    if (q == load_)
        return;
    load_ = q;
    loadBox_->setCurrentIndex(loadBox_->findData(static_cast<int>(q)));
    rebuild();
    refreshData();
}

void ChartPanel::setAccelerationsVisible(bool on) {
    if (on == showAccel_)
        return;
    showAccel_ = on;
    accelerations_->setChecked(on);
    rebuild();
    refreshData();
}

// --- cursors ----------------------------------------------------------------------------------

std::size_t ChartPanel::sampleAt(double t) const {
    if (!computation_)
        return 0;
    const Profile& p = computation_->profile;
    const double k = std::round(t / p.dt);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(p.size - 1)));
}

void ChartPanel::setCursorTime(double t) {
    t = std::clamp(t, 0.0, std::max(0.0, planEnd()));
    if (t == cursor_)
        return;
    cursor_ = t;
    repaintOverlays();
    updateCursorLabel();
    emit cursorTimeChanged(t);
}

void ChartPanel::showTime(double t) {
    setCursorTime(t);
    if (cursor_ < view0_ || cursor_ > view1_) {
        const double span = view1_ - view0_;
        setTimeRange(cursor_ - span / 2, cursor_ + span / 2);
    }
}

void ChartPanel::setSecondCursorTime(std::optional<double> t) {
    if (t)
        t = std::clamp(*t, 0.0, std::max(0.0, planEnd()));
    second_ = t;
    clearSecond_->setEnabled(second_.has_value());
    repaintOverlays();
    updateCursorLabel();
}

std::vector<std::pair<QString, double>> ChartPanel::intervalEnergies() const {
    std::vector<std::pair<QString, double>> out;
    if (!computation_ || !second_)
        return out;
    const Profile& p = computation_->profile;
    const std::size_t ka = sampleAt(std::min(cursor_, *second_));
    const std::size_t kb = sampleAt(std::max(cursor_, *second_));
    for (std::size_t c : p.layout.demands) {
        const std::string& id = p.layout.specs[c].actuator;
        const ActuatorSummary* a = computation_->summary.findActuator(id);
        const QString name =
            a && !a->label.empty() ? channelLabel(a->label, document_->machine()) : toQString(id);
        out.emplace_back(name, trapezoid(columnSpan(p, c), ka, kb, p.dt));
    }
    if (p.layout.hasTotals())
        out.emplace_back(tr("Total"),
                         trapezoid(columnSpan(p, p.layout.total_demand), ka, kb, p.dt));
    return out;
}

QString ChartPanel::cursorText() const {
    if (!computation_)
        return tr("No profile: the plan has errors or is still being computed.");
    const Profile& p = computation_->profile;
    const double ta = static_cast<double>(sampleAt(cursor_)) * p.dt;
    if (!second_)
        return tr("Cursor %1 — click a chart to move it, Shift+click for a second cursor "
                  "(Δt and energies)")
            .arg(formatQuantity(ta, QStringLiteral("s"), 6));
    const double tb = static_cast<double>(sampleAt(*second_)) * p.dt;
    QStringList energies;
    for (const auto& [name, joules] : intervalEnergies())
        energies << tr("%1 %2").arg(name, formatQuantity(joules / 1e3, QStringLiteral("kJ"), 4));
    return tr("Cursor %1 · second cursor %2 · Δt %3 · energy demand: %4")
        .arg(formatQuantity(ta, QStringLiteral("s"), 6), formatQuantity(tb, QStringLiteral("s"), 6),
             formatQuantity(std::abs(tb - ta), QStringLiteral("s"), 6),
             energies.join(QStringLiteral(", ")));
}

void ChartPanel::updateCursorLabel() {
    cursorLabel_->setText(cursorText());
}

QStringList ChartPanel::readout(int chart, double t) const {
    QStringList lines;
    if (!computation_ || chart < 0 || chart >= chartCount())
        return lines;
    const Slot& s = *slots_[static_cast<std::size_t>(chart)];
    const Profile& p = computation_->profile;
    const std::size_t k = sampleAt(t);
    for (std::size_t i = 0; i < s.defs.size(); ++i) {
        const SeriesDef& d = s.defs[i];
        if (d.channel == kNone || !effectiveVisible(s, i))
            continue;
        const double v = p.columns[d.channel][static_cast<Eigen::Index>(k)] * d.scale;
        lines << tr("%1: %2").arg(d.name, formatQuantity(v, d.unit, 4));
    }
    return lines;
}

// --- task windows -----------------------------------------------------------------------------

void ChartPanel::setHighlightedTasks(const QList<int>& tasks) {
    if (tasks == highlighted_)
        return;
    highlighted_ = tasks;
    repaintOverlays();
}

QList<int> ChartPanel::tasksAt(double t) const {
    QList<int> tasks;
    if (!computation_)
        return tasks;
    for (std::size_t task = 0; task < taskWindows_.size(); ++task) {
        const auto& w = taskWindows_[task];
        // The last window starting at or before t.
        auto it = std::upper_bound(w.begin(), w.end(),
                                   std::make_pair(t, std::numeric_limits<double>::infinity()));
        if (it == w.begin())
            continue;
        --it;
        if (t >= it->first && (t < it->second || (t == it->second && t >= planEnd())))
            tasks << static_cast<int>(task);
    }
    return tasks;
}

// --- painting ---------------------------------------------------------------------------------

double ChartPanel::timeAt(int chart, double x) const {
    const QRectF plot = plotArea(chart);
    if (plot.width() <= 0)
        return view0_;
    return view0_ + (x - plot.left()) / plot.width() * (view1_ - view0_);
}

double ChartPanel::xAt(int chart, double t) const {
    const QRectF plot = plotArea(chart);
    return plot.left() + (t - view0_) / std::max(view1_ - view0_, 1e-12) * plot.width();
}

void ChartPanel::repaintOverlays() {
    for (auto& s : slots_)
        s->view->viewport()->update();
}

void ChartPanel::paintOverlay(int chart, QPainter* painter, bool interactive) {
    if (chart < 0 || chart >= chartCount())
        return;
    const QPalette pal = palette();
    const QRectF plot = plotArea(chart);
    const Slot& slot = *slots_[static_cast<std::size_t>(chart)];
    paintTitles(slot, painter, slot.chart->size().width());
    if (!interactive)
        return;
    painter->save();
    if (!computation_) {
        painter->setPen(pal.color(QPalette::PlaceholderText));
        painter->drawText(plot, Qt::AlignCenter | Qt::TextWordWrap,
                          document_->isComputing() ? tr("Computing…")
                                                   : tr("No profile: the plan has errors (see "
                                                        "the plan check)."));
        painter->restore();
        return;
    }
    painter->setClipRect(plot.adjusted(0, 0, 1, 1));
    painter->setRenderHint(QPainter::Antialiasing, false);

    // Task windows of the selected tasks: every copy and cycle in view, at least 1 px wide.
    QColor shade = pal.color(QPalette::Highlight);
    shade.setAlpha(isDark(pal) ? 80 : 55);
    for (int task : highlighted_) {
        if (task < 0 || task >= static_cast<int>(taskWindows_.size()))
            continue;
        const auto& w = taskWindows_[static_cast<std::size_t>(task)];
        auto it = std::lower_bound(
            w.begin(), w.end(), std::make_pair(view0_, -std::numeric_limits<double>::infinity()));
        if (it != w.begin())
            --it;
        double lastRight = -std::numeric_limits<double>::infinity();
        for (; it != w.end() && it->first <= view1_; ++it) {
            const double x0 = std::max(plot.left(), xAt(chart, it->first));
            const double x1 = std::max(x0 + 1, std::min(plot.right(), xAt(chart, it->second)));
            if (x1 <= lastRight)
                continue; // many copies within one pixel column
            painter->fillRect(QRectF(std::max(x0, lastRight), plot.top(),
                                     x1 - std::max(x0, lastRight), plot.height()),
                              shade);
            lastRight = x1;
        }
    }

    const QColor text = pal.color(QPalette::WindowText);
    auto vline = [&](double t, Qt::PenStyle style, double width) {
        const double x = xAt(chart, t);
        if (x < plot.left() - 1 || x > plot.right() + 1)
            return;
        QPen pen(text, width, style);
        painter->setPen(pen);
        painter->drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    };
    if (second_) {
        QColor band = text;
        band.setAlpha(22);
        const double xa =
            std::clamp(xAt(chart, std::min(cursor_, *second_)), plot.left(), plot.right());
        const double xb =
            std::clamp(xAt(chart, std::max(cursor_, *second_)), plot.left(), plot.right());
        painter->fillRect(QRectF(xa, plot.top(), xb - xa, plot.height()), band);
        vline(*second_, Qt::DashLine, 1.2);
    }
    vline(cursor_, Qt::SolidLine, 1.2);

    if (interactive && hover_) {
        vline(*hover_, Qt::DotLine, 1.0);
        // Readout of every visible series of this chart at the hovered sample, in as many
        // columns as the plot height needs; the time in the top chart's box.
        const Slot& s = *slots_[static_cast<std::size_t>(chart)];
        const Profile& p = computation_->profile;
        const std::size_t k = sampleAt(*hover_);
        QStringList lines;
        std::vector<QColor> colours;
        if (chart == 0) {
            lines << tr("t = %1").arg(
                formatQuantity(static_cast<double>(k) * p.dt, QStringLiteral("s"), 6));
            colours.push_back(QColor());
        }
        for (std::size_t i = 0; i < s.defs.size(); ++i) {
            const SeriesDef& d = s.defs[i];
            if (d.channel == kNone || !effectiveVisible(s, i))
                continue;
            const double v = p.columns[d.channel][static_cast<Eigen::Index>(k)] * d.scale;
            lines << tr("%1: %2").arg(d.name, formatQuantity(v, d.unit, 4));
            colours.push_back(d.total ? text : colours_.colour(d.colourKey, pal));
        }
        if (!lines.isEmpty()) {
            const QFont f = labelFont();
            painter->setFont(f);
            const QFontMetricsF fm(f);
            const double lineH = fm.height();
            const int perColumn = std::max(1, static_cast<int>((plot.height() - 6) / lineH));
            const int columns = (static_cast<int>(lines.size()) + perColumn - 1) / perColumn;
            const int rows = std::min(perColumn, static_cast<int>(lines.size()));
            double colW = 0;
            for (const QString& l : lines)
                colW = std::max(colW, fm.horizontalAdvance(l));
            colW += 17 + 8;
            const double w = colW * columns + 2;
            const double h = lineH * rows + 5;
            const double x = xAt(chart, *hover_);
            double bx = x + 10;
            if (bx + w > plot.right())
                bx = x - 10 - w;
            bx = std::max(bx, plot.left() + 2);
            const double by = plot.top() + 2;
            painter->setClipping(false);
            QColor bg = pal.color(QPalette::Base);
            bg.setAlpha(228);
            painter->setPen(QPen(pal.color(QPalette::Mid), 1));
            painter->setBrush(bg);
            painter->drawRect(QRectF(bx, by, w, h));
            for (int i = 0; i < lines.size(); ++i) {
                const double cx = bx + 1 + colW * (i / perColumn);
                const double ly = by + 2.5 + lineH * (i % perColumn);
                const QColor c = colours[static_cast<std::size_t>(i)];
                if (c.isValid())
                    painter->fillRect(QRectF(cx + 4, ly + lineH / 2 - 1.5, 9, 3), c);
                painter->setPen(text);
                painter->drawText(QRectF(cx + (c.isValid() ? 17 : 4), ly, colW, lineH),
                                  Qt::AlignLeft | Qt::AlignVCenter, lines[i]);
            }
        }
    }
    painter->restore();
}

// --- mouse ------------------------------------------------------------------------------------

QRectF ChartPanel::plotArea(int chart) const {
    if (chart < 0 || chart >= chartCount())
        return {};
    return slots_[static_cast<std::size_t>(chart)]->chart->plotArea();
}

void ChartPanel::mouseHover(int chart, QPointF pos) {
    const QRectF plot = plotArea(chart);
    if (!computation_ || pos.x() < plot.left() || pos.x() > plot.right()) {
        mouseLeft();
        return;
    }
    const double t = std::clamp(timeAt(chart, pos.x()), view0_, view1_);
    hover_ = t;
    hoverChart_ = chart;
    repaintOverlays();
    emit hoverTimeChanged(t);
}

void ChartPanel::mouseLeft() {
    if (!hover_)
        return;
    hover_.reset();
    hoverChart_ = -1;
    repaintOverlays();
    emit hoverLeft();
}

void ChartPanel::mouseClicked(int chart, QPointF pos, Qt::KeyboardModifiers modifiers) {
    if (!computation_)
        return;
    const double t = std::clamp(timeAt(chart, pos.x()), view0_, view1_);
    if (modifiers & Qt::ShiftModifier) {
        setSecondCursorTime(t);
        return;
    }
    setCursorTime(t);
    const QList<int> tasks = tasksAt(t);
    if (!tasks.isEmpty())
        emit tasksClicked(tasks);
}

void ChartPanel::rubberBand(int chart, QRectF rect) {
    if (!computation_ || rect.width() < 3)
        return;
    Slot& s = *slots_[static_cast<std::size_t>(chart)];
    const double t0 = timeAt(chart, rect.left());
    const double t1 = timeAt(chart, rect.right());
    if (!horizontalZoomOnly() && rect.height() >= 3) {
        const QRectF plot = plotArea(chart);
        for (int a = 0; a < 2; ++a) {
            if (!s.y[a])
                continue;
            const double lo = s.y[a]->min(), hi = s.y[a]->max();
            auto valueAt = [&](double y) {
                return hi - (y - plot.top()) / plot.height() * (hi - lo);
            };
            s.manual[a] = std::make_pair(valueAt(rect.bottom()), valueAt(rect.top()));
        }
    }
    setTimeRange(t0, t1);
    refreshChart(s);
}

void ChartPanel::panPixels(int chart, double dx) {
    const QRectF plot = plotArea(chart);
    if (plot.width() <= 0)
        return;
    const double shift = -dx / plot.width() * (view1_ - view0_);
    setTimeRange(view0_ + shift, view1_ + shift);
}

void ChartPanel::wheel(int chart, QPointF pos, double steps) {
    zoomTime(std::clamp(timeAt(chart, pos.x()), view0_, view1_), std::pow(0.8, steps));
}

void ChartPanel::stepCursor(int direction, bool large) {
    if (!computation_)
        return;
    const double step = large ? (view1_ - view0_) / 50 : computation_->profile.dt;
    showTime(cursor_ + direction * step);
}

void ChartPanel::contextMenu(int chart, QPointF pos, QPoint globalPos) {
    QMenu menu(this);
    const double t = std::clamp(timeAt(chart, pos.x()), view0_, view1_);
    menu.addAction(tr("Move Cursor Here"), this, [this, t] { setCursorTime(t); });
    menu.addAction(tr("Set Second Cursor Here"), this, [this, t] { setSecondCursorTime(t); });
    menu.addAction(clearSecond_);
    menu.addSeparator();
    menu.addAction(resetZoom_);
    menu.addAction(horizontalZoom_);
    menu.addSeparator();
    menu.addAction(copyCsv_);
    menu.addAction(exportImage_);
    menu.exec(globalPos);
}

// --- export -----------------------------------------------------------------------------------

QSize ChartPanel::minimumExportSize() const {
    const int extra = 2 * QFontMetrics(labelFont()).height() + 6;
    return {400, std::max(1, chartCount()) * kMinChartHeight + extra};
}

void ChartPanel::render(QPainter* painter, const QRectF& target) {
    if (slots_.empty())
        return;
    // A second panel of the same document and settings, laid out at the target size off
    // screen, renders the image: the charts on screen keep their size, and Qt Charts lays
    // out axes and series together (a chart resized in place would not, before the next
    // event loop turn).
    ChartPanel copy(document_);
    copy.exportCopy_ = true;
    copy.setAttribute(Qt::WA_DontShowOnScreen);
    copy.setPalette(palette());
    copy.setFont(font());
    copy.toolBar_->hide();
    copy.cursorLabel_->hide();
    copy.scroll_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    copy.load_ = load_;
    copy.showAccel_ = showAccel_;
    copy.userVisibility_ = userVisibility_;
    copy.highlighted_ = highlighted_;
    copy.rebuild();
    for (std::size_t i = 0; i < slots_.size() && i < copy.slots_.size(); ++i)
        for (int a = 0; a < 2; ++a)
            copy.slots_[i]->manual[a] = slots_[i]->manual[a];
    copy.view0_ = view0_;
    copy.view1_ = view1_;
    copy.zoomed_ = zoomed_;
    const QSize size = target.size().toSize().expandedTo(minimumExportSize());
    copy.resize(size);
    copy.show();
    copy.layout()->activate();
    copy.stackLayout_->activate();
    for (auto& s : copy.slots_)
        copy.layoutChart(*s, s->view->viewport()->size(), s->last);
    copy.refreshData();
    painter->save();
    painter->translate(target.topLeft());
    painter->scale(target.width() / size.width(), target.height() / size.height());
    painter->fillRect(QRect(QPoint(0, 0), size), palette().color(QPalette::Base));
    copy.stack_->render(painter, QPoint(0, 0), QRegion(), QWidget::DrawChildren);
    painter->restore();
}

bool ChartPanel::exportImage(const QString& path, QSize size, QString& error) {
    if (slots_.empty()) {
        error = tr("There are no charts to export: the plan has no computed profile.");
        return false;
    }
    size = size.expandedTo(QSize(200, 150));
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QStringLiteral("svg")) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size);
        svg.setResolution(96); // CSS pixels: a viewer shows it at `size`
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setTitle(tr("LPG charts — %1").arg(document_->displayName()));
        svg.setDescription(tr("Load profile of %1, %2 to %3")
                               .arg(document_->displayName(),
                                    formatQuantity(view0_, QStringLiteral("s")),
                                    formatQuantity(view1_, QStringLiteral("s"))));
        QPainter painter;
        if (!painter.begin(&svg)) {
            error = tr("Could not write %1.").arg(path);
            return false;
        }
        render(&painter, QRectF(QPointF(0, 0), QSizeF(size)));
        painter.end();
    } else {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(palette().color(QPalette::Base));
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setRenderHint(QPainter::TextAntialiasing);
        render(&painter, QRectF(QPointF(0, 0), QSizeF(size)));
        painter.end();
        if (!image.save(path, "PNG")) {
            error = tr("Could not write %1.").arg(path);
            return false;
        }
    }
    if (QFileInfo(path).size() <= 0) {
        error = tr("Could not write %1.").arg(path);
        return false;
    }
    return true;
}

void ChartPanel::exportImageInteractively() {
    if (slots_.empty()) {
        emit statusMessage(tr("There are no charts to export."));
        return;
    }
    const QString png = tr("PNG image (*.png)");
    const QString svg = tr("SVG drawing (*.svg)");
    QString selected = png;
    const QString dir = preferences::lastDirectory.get();
    QString path = QFileDialog::getSaveFileName(this, tr("Export Charts"),
                                                dir.isEmpty() ? QStringLiteral("charts.png")
                                                              : dir + QStringLiteral("/charts.png"),
                                                png + QStringLiteral(";;") + svg, &selected);
    if (path.isEmpty())
        return;
    const QString wanted = selected == svg ? QStringLiteral("svg") : QStringLiteral("png");
    if (QFileInfo(path).suffix().toLower() != wanted)
        path += QLatin1Char('.') + wanted;

    QDialog dialog(this);
    dialog.setWindowTitle(tr("Image Size"));
    auto* form = new QFormLayout(&dialog);
    auto* width = new QSpinBox(&dialog);
    auto* height = new QSpinBox(&dialog);
    const QSize last = preferences::chartExportSize.get();
    for (QSpinBox* box : {width, height}) {
        box->setRange(200, 10000);
        box->setSuffix(tr(" px"));
    }
    width->setValue(last.width());
    height->setValue(last.height());
    form->addRow(tr("&Width:"), width);
    form->addRow(tr("&Height:"), height);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const QSize size(width->value(), height->value());
    preferences::chartExportSize.set(size);
    preferences::lastDirectory.set(QFileInfo(path).absolutePath());
    QString error;
    if (!exportImage(path, size, error)) {
        emit statusMessage(error);
        return;
    }
    emit statusMessage(tr("Exported the charts to %1").arg(path));
}

QString ChartPanel::visibleRangeCsv(bool germanFormat) const {
    if (!computation_)
        return {};
    const Profile& p = computation_->profile;
    const io::CsvFormat format = germanFormat ? io::CsvFormat::german() : io::CsvFormat();
    std::vector<std::size_t> channels = {p.layout.time};
    for (const auto& s : slots_)
        for (std::size_t i = 0; i < s->defs.size(); ++i) {
            const std::size_t c = s->defs[i].channel;
            if (c != kNone && effectiveVisible(*s, i) &&
                std::find(channels.begin(), channels.end(), c) == channels.end())
                channels.push_back(c);
        }
    ChannelLayout sub;
    sub.time = 0;
    for (std::size_t c : channels)
        sub.specs.push_back(p.layout.specs[c]);
    std::string out = io::csvHeader(sub, format.separator);
    out += "\r\n";
    const std::size_t k0 = static_cast<std::size_t>(
        std::clamp(std::ceil(view0_ / p.dt - 1e-9), 0.0, static_cast<double>(p.size - 1)));
    const std::size_t k1 = static_cast<std::size_t>(
        std::clamp(std::floor(view1_ / p.dt + 1e-9), 0.0, static_cast<double>(p.size - 1)));
    for (std::size_t k = k0; k <= k1; ++k) {
        for (std::size_t j = 0; j < channels.size(); ++j) {
            const std::size_t c = channels[j];
            if (j > 0)
                out += format.separator;
            io::appendCsvNumber(
                out, p.columns[c][static_cast<Eigen::Index>(k)] * p.layout.specs[c].scale,
                format.decimal);
            if (j == 0) {
                out += format.separator;
                if (!p.active.runs.empty())
                    out += p.active.sets[p.active.setAt(k)];
            }
        }
        out += "\r\n";
    }
    return QString::fromStdString(out);
}

void ChartPanel::copyVisibleRangeCsv() {
    const QString csv = visibleRangeCsv(preferences::germanCsv.get());
    if (csv.isEmpty()) {
        emit statusMessage(tr("Nothing to copy: the plan has no computed profile."));
        return;
    }
    QApplication::clipboard()->setText(csv);
    emit statusMessage(tr("Copied %1 to %2 (%3 rows) as CSV")
                           .arg(formatQuantity(view0_, QStringLiteral("s")),
                                formatQuantity(view1_, QStringLiteral("s")))
                           .arg(csv.count(QLatin1Char('\n')) - 1));
}

// --- introspection ----------------------------------------------------------------------------

int ChartPanel::chartCount() const {
    return static_cast<int>(slots_.size());
}

ChartPanel::ChartKind ChartPanel::chartKind(int chart) const {
    return slots_.at(static_cast<std::size_t>(chart))->kind;
}

QString ChartPanel::chartTitle(int chart) const {
    return slots_.at(static_cast<std::size_t>(chart))->titles[0];
}

int ChartPanel::seriesCount(int chart) const {
    return static_cast<int>(slots_.at(static_cast<std::size_t>(chart))->defs.size());
}

QString ChartPanel::seriesName(int chart, int series) const {
    return slots_.at(static_cast<std::size_t>(chart))
        ->defs.at(static_cast<std::size_t>(series))
        .name;
}

QString ChartPanel::seriesChannel(int chart, int series) const {
    const SeriesDef& d =
        slots_.at(static_cast<std::size_t>(chart))->defs.at(static_cast<std::size_t>(series));
    if (d.channel == kNone || !computation_)
        return {};
    return toQString(computation_->profile.layout.specs[d.channel].name);
}

bool ChartPanel::isSeriesVisible(int chart, int series) const {
    const Slot& s = *slots_.at(static_cast<std::size_t>(chart));
    return effectiveVisible(s, static_cast<std::size_t>(series)) &&
           s.lines.at(static_cast<std::size_t>(series))->isVisible();
}

int ChartPanel::seriesPointCount(int chart, int series) const {
    return static_cast<int>(slots_.at(static_cast<std::size_t>(chart))
                                ->lines.at(static_cast<std::size_t>(series))
                                ->count());
}

std::pair<double, double> ChartPanel::seriesTimeExtent(int chart, int series) const {
    return slots_.at(static_cast<std::size_t>(chart))->extent.at(static_cast<std::size_t>(series));
}

std::pair<double, double> ChartPanel::axisTimeRange(int chart) const {
    const Slot& s = *slots_.at(static_cast<std::size_t>(chart));
    return {s.x->min(), s.x->max()};
}

std::pair<double, double> ChartPanel::axisValueRange(int chart) const {
    const Slot& s = *slots_.at(static_cast<std::size_t>(chart));
    return s.y[0] ? std::make_pair(s.y[0]->min(), s.y[0]->max()) : std::make_pair(0.0, 0.0);
}

void ChartPanel::toggleSeries(int chart, int series) {
    if (chart < 0 || chart >= chartCount())
        return;
    Slot& s = *slots_[static_cast<std::size_t>(chart)];
    if (series < 0 || series >= static_cast<int>(s.defs.size()) ||
        !s.defs[static_cast<std::size_t>(series)].legend)
        return;
    const SeriesDef& d = s.defs[static_cast<std::size_t>(series)];
    // The legend shows the user's choice; flip it.
    const bool current = userVisible(s, static_cast<std::size_t>(series));
    auto it = std::find_if(userVisibility_.begin(), userVisibility_.end(),
                           [&](const auto& e) { return e.first == d.key; });
    if (it != userVisibility_.end())
        it->second = !current;
    else
        userVisibility_.emplace_back(d.key, !current);
    applyVisibility(s);
    refreshChart(s);
    repaintOverlays();
}

QWidget* ChartPanel::chartWidget(int chart) const {
    if (chart < 0 || chart >= chartCount())
        return nullptr;
    return slots_[static_cast<std::size_t>(chart)]->view;
}

} // namespace lpg::ui
