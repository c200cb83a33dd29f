#include "chartpanel.h"

#include "chartexport.h"
#include "chartoverlay.h"

#include "plandocument.h"
#include "preferences.h"
#include "units.h"

#include "profile/compute.h"
#include "profile/decimate.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QLabel>
#include <QMenu>
#include <QPainter>
#include <QScrollArea>
#include <QStandardItemModel>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <span>

namespace lpg::ui {

namespace {

std::span<const double> columnSpan(const Profile& p, std::size_t c) {
    const Eigen::ArrayXd& col = p.columns[c];
    return {col.data(), static_cast<std::size_t>(col.size())};
}

} // namespace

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
    horizontalZoom_->setChecked(window_.horizontalOnly());
    horizontalZoom_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_H));
    horizontalZoom_->setToolTip(tr("Rubber band zooms only the time axis; the value axes keep "
                                   "fitting the data"));
    connect(horizontalZoom_, &QAction::toggled, this, [this](bool on) {
        window_.setHorizontalOnly(on);
        if (on) {
            charts_->clearManual();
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

    ChartHost& host = *this;
    charts_ = std::make_unique<ChartStack>(host, this, stack_, stackLayout_, window_, colours_);
    connect(document_, &PlanDocument::computationChanged, this, &ChartPanel::computationChanged);
    computationChanged();
}

ChartPanel::~ChartPanel() {
    charts_->clear();
}

// --- data -------------------------------------------------------------------------------------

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
        charts_->setProfile(nullptr);
        window_.clearPlan();
        taskWindows_ = TaskWindows();
        refreshData();
        updateCursorLabel();
        updatePlaceholder();
        lastUpdateMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
        emit updated();
        return;
    }
    const Profile& p = computation_->profile;
    charts_->setProfile(&p);
    colours_ = ActuatorColours(p.layout);
    window_.setPlan(p.dt, p.size);
    taskWindows_ = TaskWindows(computation_->schedule, window_.planEnd());
    rebuild();
    refreshData();
    updateCursorLabel();
    updatePlaceholder();
    lastUpdateMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    emit updated();
}

void ChartPanel::updatePlaceholder() {
    placeholder_->setVisible(charts_->empty());
    placeholder_->setText(document_->isComputing() && !computation_
                              ? tr("Computing…")
                              : tr("No charts: the plan has errors (see the plan check)."));
}

void ChartPanel::rebuild() {
    // Which load quantities this machine has; fall back to one it has.
    if (computation_) {
        const ChannelLayout& layout = computation_->profile.layout;
        for (int i = 0; i < loadBox_->count(); ++i) {
            const auto q = static_cast<LoadQuantity>(loadBox_->itemData(i).toInt());
            if (auto* model = qobject_cast<QStandardItemModel*>(loadBox_->model()))
                model->item(i)->setEnabled(ChartLayout::hasLoad(layout, q));
        }
        load_ = ChartLayout::availableLoad(layout, load_);
        loadBox_->setCurrentIndex(loadBox_->findData(static_cast<int>(load_)));
    }

    // The powertrain charts show the first variant's channels (powertrain.md §6.2).
    const std::string variant = computation_ && !computation_->powertrain.empty()
                                    ? computation_->powertrain.front().config.id
                                    : std::string();
    const std::string signature = ChartLayout::signature(
        computation_ ? &computation_->profile.layout : nullptr,
        computation_ ? &computation_->summary : nullptr, load_, showAccel_, variant);
    if (signature == signature_ && !charts_->empty()) {
        // Same charts; only the data changed. The "constant" defaults may have.
        charts_->updateConstants();
        return;
    }
    signature_ = signature;
    charts_->clear();
    if (!computation_)
        return;
    charts_->build(ChartLayout::charts(computation_->profile.layout, computation_->summary,
                                       document_->machine(), colours_, load_, showAccel_, variant));
}

void ChartPanel::refreshData() {
    charts_->refresh();
    charts_->update();
}

void ChartPanel::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (!charts_)
        return;
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::StyleChange) {
        charts_->applyPalette();
        charts_->update();
    } else if (event->type() == QEvent::FontChange) {
        charts_->applyPalette();
        charts_->layoutAll();
    }
}

// --- time window ------------------------------------------------------------------------------

void ChartPanel::windowChanged() {
    refreshData();
    emit timeRangeChanged(window_.start(), window_.end());
}

void ChartPanel::setTimeRange(double t0, double t1) {
    if (window_.setRange(t0, t1))
        windowChanged();
}

void ChartPanel::resetZoom() {
    charts_->clearManual();
    window_.reset();
    windowChanged();
}

void ChartPanel::setHorizontalZoomOnly(bool on) {
    horizontalZoom_->setChecked(on);
}

void ChartPanel::zoomTime(double t, double factor) {
    if (window_.zoom(t, factor))
        windowChanged();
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

void ChartPanel::setCursorTime(double t) {
    if (!window_.setCursor(t))
        return;
    charts_->update();
    updateCursorLabel();
    emit cursorTimeChanged(window_.cursor());
}

void ChartPanel::showTime(double t) {
    setCursorTime(t);
    if (window_.reveal(window_.cursor()))
        windowChanged();
}

void ChartPanel::setSecondCursorTime(std::optional<double> t) {
    window_.setSecond(t);
    clearSecond_->setEnabled(window_.second().has_value());
    charts_->update();
    updateCursorLabel();
}

std::vector<std::pair<QString, double>> ChartPanel::intervalEnergies() const {
    std::vector<std::pair<QString, double>> out;
    const auto samples = window_.cursorSamples();
    if (!computation_ || !samples)
        return out;
    const Profile& p = computation_->profile;
    const auto [ka, kb] = *samples;
    for (std::size_t c : p.layout.demands) {
        const std::string& id = p.layout.specs[c].actuator;
        const ActuatorSummary* a = computation_->summary.findActuator(id);
        const QString name = a && !a->label.empty()
                                 ? machineText("Channel", a->label, document_->machine())
                                 : toQString(id);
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
    const double ta = window_.sampleTimeAt(window_.cursor());
    if (!window_.second())
        return tr("Cursor %1 — click a chart to move it, Shift+click for a second cursor "
                  "(Δt and energies)")
            .arg(formatQuantity(ta, QStringLiteral("s"), 6));
    const double tb = window_.sampleTimeAt(*window_.second());
    QStringList energies;
    for (const auto& [name, joules] : intervalEnergies())
        energies << tr("%1 %2").arg(name, formatQuantity(joules / 1e3, QStringLiteral("kJ"), 4));
    return tr("Cursor %1 · second cursor %2 · Δt %3 · energy demand: %4")
        .arg(formatQuantity(ta, QStringLiteral("s"), 6), formatQuantity(tb, QStringLiteral("s"), 6),
             formatQuantity(*window_.deltaT(), QStringLiteral("s"), 6),
             energies.join(QStringLiteral(", ")));
}

void ChartPanel::updateCursorLabel() {
    cursorLabel_->setText(cursorText());
}

QStringList ChartPanel::readout(int chart, double t) const {
    QStringList lines;
    if (!computation_ || !charts_->has(chart))
        return lines;
    for (const ChartOverlay::Line& l : charts_->readout(chart, window_.sampleAt(t)))
        lines << l.text;
    return lines;
}

// --- task windows -----------------------------------------------------------------------------

void ChartPanel::setHighlightedTasks(const QList<int>& tasks) {
    if (tasks == highlighted_)
        return;
    highlighted_ = tasks;
    charts_->update();
}

QList<int> ChartPanel::tasksAt(double t) const {
    QList<int> tasks;
    if (!computation_)
        return tasks;
    for (int task : taskWindows_.activeAt(t))
        tasks << task;
    return tasks;
}

// --- painting (ChartHost) ---------------------------------------------------------------------

void ChartPanel::paintOverlay(int chart, QPainter* painter) {
    if (!charts_->has(chart))
        return;
    const QPalette pal = palette();
    const ChartBackend& backend = charts_->backend(chart);
    ChartOverlay::paintTitles(painter, charts_->def(chart).titles, backend.isValueAxisVisible(1),
                              backend.chartSize().width(), charts_->titleHeight(chart),
                              charts_->titleFont(), pal.color(QPalette::WindowText));
    const QRectF plot = plotArea(chart);
    // The ensemble's band is data: in exports too.
    if (computation_ && ensembleBand_ && charts_->def(chart).kind == ChartKind::Power &&
        charts_->def(chart).units[0] == QStringLiteral("kW"))
        ChartOverlay::paintBand(painter, plot, window_, backend.valueAxis(0), *ensembleBand_,
                                QColor(46, 110, 190), charts_->labelFont());
    if (exportCopy_)
        return;
    if (!computation_) {
        ChartOverlay::paintPlaceholder(painter, plot, pal, document_->isComputing());
        return;
    }
    std::vector<ChartOverlay::Line> readout;
    if (const auto hover = window_.hover()) {
        // The readout at the hovered sample; the time in the top chart's box.
        const std::size_t k = window_.sampleAt(*hover);
        const double t = sampleTime(computation_->profile, k);
        if (chart == 0)
            readout.push_back({tr("t = %1").arg(formatQuantity(t, QStringLiteral("s"), 6)), {}});
        for (ChartOverlay::Line& l : charts_->readout(chart, k))
            readout.push_back(std::move(l));
    }
    ChartOverlay::paint(painter, plot, pal, window_, taskWindows_, highlighted_, readout,
                        charts_->labelFont());
}

void ChartPanel::setEnsembleBand(std::optional<ChartOverlay::Band> band) {
    ensembleBand_ = std::move(band);
    for (int c = 0; c < chartCount(); ++c)
        if (charts_->has(c))
            charts_->backend(c).update();
}

void ChartPanel::chartPainted(int chart) {
    emit painted(chart);
}

void ChartPanel::chartResized(int chart) {
    charts_->resized(chart);
}

// --- mouse (ChartHost) ------------------------------------------------------------------------

QRectF ChartPanel::plotArea(int chart) const {
    return charts_->has(chart) ? charts_->backend(chart).plotArea() : QRectF();
}

double ChartPanel::timeAt(int chart, double x) const {
    const QRectF plot = plotArea(chart);
    return window_.timeAt(x, plot.left(), plot.width());
}

void ChartPanel::mouseHover(int chart, QPointF pos) {
    const QRectF plot = plotArea(chart);
    if (!computation_ || pos.x() < plot.left() || pos.x() > plot.right()) {
        mouseLeft();
        return;
    }
    const double t = window_.clampToWindow(timeAt(chart, pos.x()));
    window_.setHover(t);
    charts_->update();
    emit hoverTimeChanged(t);
}

void ChartPanel::mouseLeft() {
    if (!window_.hover())
        return;
    window_.setHover(std::nullopt);
    charts_->update();
    emit hoverLeft();
}

void ChartPanel::mouseClicked(int chart, QPointF pos, Qt::KeyboardModifiers modifiers) {
    if (!computation_)
        return;
    const double t = window_.clampToWindow(timeAt(chart, pos.x()));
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
    if (!computation_ || !charts_->has(chart) || rect.width() < 3)
        return;
    const double t0 = timeAt(chart, rect.left());
    const double t1 = timeAt(chart, rect.right());
    if (!horizontalZoomOnly() && rect.height() >= 3) {
        const QRectF plot = plotArea(chart);
        const ChartBackend& backend = charts_->backend(chart);
        for (int a = 0; a < 2; ++a) {
            if (!backend.hasValueAxis(a))
                continue;
            const auto [lo, hi] = backend.valueAxis(a);
            charts_->setManual(chart, a,
                               ChartLayout::bandValues(lo, hi, plot, rect.top(), rect.bottom()));
        }
    }
    setTimeRange(t0, t1);
    charts_->refresh(chart);
}

void ChartPanel::panPixels(int chart, double dx) {
    if (window_.panPixels(dx, plotArea(chart).width()))
        windowChanged();
}

void ChartPanel::wheel(int chart, QPointF pos, double steps) {
    zoomTime(window_.clampToWindow(timeAt(chart, pos.x())), TimeWindow::wheelFactor(steps));
}

void ChartPanel::doubleClicked(int) {
    resetZoom();
}

void ChartPanel::stepCursor(int direction, bool large) {
    if (!computation_)
        return;
    showTime(window_.steppedCursor(direction, large));
}

void ChartPanel::zoomAboutCursor(double factor) {
    zoomTime(cursorTime(), factor);
}

void ChartPanel::contextMenu(int chart, QPointF pos, QPoint globalPos) {
    QMenu menu(this);
    const double t = window_.clampToWindow(timeAt(chart, pos.x()));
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
    const int extra = ChartLayout::timeAxisHeight(charts_->labelFont());
    return {400, std::max(1, chartCount()) * ChartStack::minimumChartHeight() + extra};
}

void ChartPanel::render(QPainter* painter, const QRectF& target) {
    if (charts_->empty())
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
    copy.charts_->setVisibility(charts_->visibility());
    copy.highlighted_ = highlighted_;
    copy.ensembleBand_ = ensembleBand_;
    copy.rebuild();
    for (int i = 0; i < chartCount() && i < copy.chartCount(); ++i)
        for (int a = 0; a < 2; ++a)
            copy.charts_->setManual(i, a, charts_->manual(i, a));
    copy.window_ = window_;
    const QSize size = target.size().toSize().expandedTo(minimumExportSize());
    copy.resize(size);
    copy.show();
    copy.layout()->activate();
    copy.stackLayout_->activate();
    copy.charts_->layoutOnly();
    copy.refreshData();
    painter->save();
    painter->translate(target.topLeft());
    painter->scale(target.width() / size.width(), target.height() / size.height());
    painter->fillRect(QRect(QPoint(0, 0), size), palette().color(QPalette::Base));
    copy.stack_->render(painter, QPoint(0, 0), QRegion(), QWidget::DrawChildren);
    painter->restore();
}

bool ChartPanel::exportImage(const QString& path, QSize size, QString& error) {
    return ChartExport::writeImage(*this, document_->displayName(), path, size, error);
}

void ChartPanel::exportImageInteractively() {
    const QString note = ChartExport::exportInteractively(*this, document_->displayName());
    if (!note.isEmpty())
        emit statusMessage(note);
}

QString ChartPanel::visibleRangeCsv(bool germanFormat) const {
    if (!computation_)
        return {};
    const Profile& p = computation_->profile;
    std::vector<std::size_t> channels = {p.layout.time};
    for (std::size_t c : charts_->visibleChannels())
        if (std::find(channels.begin(), channels.end(), c) == channels.end())
            channels.push_back(c);
    return ChartExport::rangeCsv(p, channels, window_.start(), window_.end(), germanFormat);
}

void ChartPanel::copyVisibleRangeCsv() {
    const QString csv = visibleRangeCsv(preferences::germanCsv.get());
    if (csv.isEmpty()) {
        emit statusMessage(tr("Nothing to copy: the plan has no computed profile."));
        return;
    }
    QApplication::clipboard()->setText(csv);
    emit statusMessage(tr("Copied %1 to %2 (%3 rows) as CSV")
                           .arg(formatQuantity(window_.start(), QStringLiteral("s")),
                                formatQuantity(window_.end(), QStringLiteral("s")))
                           .arg(csv.count(QLatin1Char('\n')) - 1));
}

// --- introspection ----------------------------------------------------------------------------

int ChartPanel::chartCount() const {
    return charts_->count();
}

ChartPanel::ChartKind ChartPanel::chartKind(int chart) const {
    return charts_->def(chart).kind;
}

QString ChartPanel::chartTitle(int chart) const {
    return charts_->def(chart).titles[0];
}

int ChartPanel::seriesCount(int chart) const {
    return static_cast<int>(charts_->def(chart).series.size());
}

QString ChartPanel::seriesName(int chart, int series) const {
    return charts_->def(chart).series.at(static_cast<std::size_t>(series)).name;
}

QString ChartPanel::seriesChannel(int chart, int series) const {
    const SeriesDef& d = charts_->def(chart).series.at(static_cast<std::size_t>(series));
    if (d.channel == kNoChannel || !computation_)
        return {};
    return toQString(computation_->profile.layout.specs[d.channel].name);
}

bool ChartPanel::isSeriesVisible(int chart, int series) const {
    return charts_->isVisible(chart, static_cast<std::size_t>(series));
}

int ChartPanel::seriesPointCount(int chart, int series) const {
    return charts_->backend(chart).pointCount(static_cast<std::size_t>(series));
}

std::pair<double, double> ChartPanel::seriesTimeExtent(int chart, int series) const {
    return charts_->extent(chart, static_cast<std::size_t>(series));
}

std::pair<double, double> ChartPanel::axisTimeRange(int chart) const {
    return charts_->backend(chart).timeAxis();
}

std::pair<double, double> ChartPanel::axisValueRange(int chart) const {
    return charts_->backend(chart).valueAxis(0);
}

void ChartPanel::legendClicked(int chart, int series) {
    toggleSeries(chart, series);
}

void ChartPanel::toggleSeries(int chart, int series) {
    if (!charts_->has(chart) || series < 0 ||
        series >= static_cast<int>(charts_->def(chart).series.size()) ||
        !charts_->def(chart).series[static_cast<std::size_t>(series)].legend)
        return;
    charts_->toggle(chart, static_cast<std::size_t>(series));
    charts_->update();
}

QWidget* ChartPanel::chartWidget(int chart) const {
    return charts_->has(chart) ? charts_->backend(chart).widget() : nullptr;
}

} // namespace lpg::ui
