#include "ensemblepanel.h"

#include "ensembleplot.h"
#include "ensembletablemodel.h"
#include "plandocument.h"
#include "quantityspinbox.h"
#include "setvariabilitycommand.h"
#include "units.h"

#include "profile/profilequery.h"
#include "profile/summaryfields.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <climits>
#include <cmath>

namespace lpg::ui {

//! What the worker and the GUI share while an ensemble runs.
struct EnsemblePanel::Job {
    std::atomic<std::size_t> done{0};
    std::atomic<bool> cancel{false};
    std::size_t total = 0;
    Messages messages; //!< written by the worker before it finishes
    std::uint64_t generation = 0;
    Plan plan;
    QElapsedTimer clock;
};

namespace {

const QColor kBand(46, 110, 190);
const QColor kNominal(200, 80, 40);

//! A histogram of `values`: about √n bins (5 … 30) over their range.
EnsemblePlot::Bars histogram(const std::vector<double>& values, const QString& name) {
    EnsemblePlot::Bars b;
    b.name = name;
    b.colour = kBand;
    if (values.empty())
        return b;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(values.size()))), 5, 30);
    const double span = *hi - *lo;
    b.width = span > 0 ? span / bins : std::max(1e-3, std::fabs(*lo) * 0.01);
    b.x0 = span > 0 ? *lo : *lo - b.width * bins / 2.0;
    b.counts = QList<int>(bins, 0);
    for (double v : values) {
        const int i = std::clamp(static_cast<int>((v - b.x0) / b.width), 0, bins - 1);
        ++b.counts[i];
    }
    return b;
}

//! A curve given per window j as a step: flat over [x_j, x_j + w).
QList<QPointF> steps(const std::vector<double>& x, const std::vector<double>& y, double w) {
    QList<QPointF> out;
    for (std::size_t j = 0; j < x.size() && j < y.size(); ++j)
        out << QPointF(x[j], y[j]) << QPointF(x[j] + w, y[j]);
    return out;
}

QList<double> toList(const std::vector<double>& v) {
    return QList<double>(v.begin(), v.end());
}

} // namespace

EnsemblePanel::EnsemblePanel(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document) {
    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    operator_ = new QComboBox(this);
    operator_->addItem(tr("Novice"), QStringLiteral("novice"));
    operator_->addItem(tr("Average"), QStringLiteral("average"));
    operator_->addItem(tr("Expert"), QStringLiteral("expert"));
    operator_->setToolTip(tr("The operator preset the settings start from (variability.md §1)"));
    form->addRow(tr("Operator:"), operator_);
    auto spin = [&](const QString& label, const QString& unit, double lo, double hi, int decimals,
                    const QString& help) {
        auto* s = new QuantitySpinBox(this);
        s->setUnit(unit);
        s->setDecimals(decimals);
        s->setRange(lo, hi);
        s->setSingleStep(std::pow(10.0, -std::min(decimals, 2)));
        s->setToolTip(help);
        form->addRow(label, s);
        return s;
    };
    median_ = spin(tr("Speed, median:"), QStringLiteral("×"), 0.01, 3, 3,
                   tr("Median speed factor of a task: velocity × f, duration ÷ f; (0, 3]"));
    sigma_ = spin(tr("Speed, sigma:"), QString(), 0, 1, 3,
                  tr("Log-normal spread of the speed factor from task to task; [0, 1]"));
    operatorSigma_ = spin(tr("Between operators, sigma:"), QString(), 0, 1, 3,
                          tr("One speed factor per variant (an operator); [0, 1]"));
    pause_ = spin(tr("Pause, mean:"), tr("s"), 0, 60, 2,
                  tr("Mean of the exponential pause before every appended task; [0, 60] s"));
    cv_ = spin(tr("Payload, CV:"), QString(), 0, 1, 3,
               tr("Coefficient of variation of the payload (clamped to 0.5 … 1.5 × load); [0, 1]"));
    sigmaDeg_ = spin(tr("Position, sigma (angles):"), QStringLiteral("°"), 0, 10, 2,
                     tr("Scatter of the end angle of a joint motion; [0, 10]°"));
    sigmaM_ = spin(tr("Position, sigma (lengths):"), tr("m"), 0, 1, 3,
                   tr("Scatter of the end position of a travel or stroke; [0, 1] m"));
    variants_ = new QDoubleSpinBox(this);
    variants_->setDecimals(0);
    variants_->setRange(1, var::kMaxPlanVariants);
    variants_->setToolTip(tr("Variants N, the nominal plan (variant 0) included"));
    form->addRow(tr("Variants N:"), variants_);
    seed_ = new QDoubleSpinBox(this);
    seed_->setDecimals(0);
    seed_->setRange(0, var::kMaxSeed);
    seed_->setToolTip(tr("The generator's seed: the same seed gives the same variants anywhere"));
    form->addRow(tr("Seed:"), seed_);

    run_ = new QPushButton(tr("&Run Ensemble"), this);
    run_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    run_->setToolTip(tr("Compute N variants of the plan on every core (Ctrl+Shift+E)"));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setEnabled(false);
    progress_ = new QProgressBar(this);
    progress_->setFormat(tr("%v of %m variants"));
    progress_->setValue(0);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);

    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addLayout(form);
    leftLayout->addLayout(buttons);
    leftLayout->addWidget(progress_);
    leftLayout->addWidget(status_);
    leftLayout->addStretch(1);

    tabs_ = new QTabWidget(this);
    model_ = new EnsembleTableModel(this);
    proxy_ = new QSortFilterProxyModel(this);
    proxy_->setSourceModel(model_);
    proxy_->setSortRole(Qt::UserRole);
    table_ = new QTableView(this);
    table_->setModel(proxy_);
    table_->setSortingEnabled(true);
    table_->sortByColumn(0, Qt::AscendingOrder);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->setToolTip(tr("Double-click a variant to open it as a plan of its own"));
    tabs_->addTab(table_, tr("Variants"));
    auto plot = [&](const QString& x, const QString& y, const QString& empty) {
        auto* p = new EnsemblePlot(this);
        p->setAxisTitles(x, y);
        p->setEmptyText(empty);
        return p;
    };
    ldc_ = plot(tr("Share of the time [%]"), tr("Total demand [kW]"),
                tr("The load-duration curve appears when the plan has been computed."));
    tabs_->addTab(ldc_, tr("Load Duration"));
    bands_ = plot(tr("Time [s]"), tr("Total demand, window mean [kW]"),
                  tr("Run an ensemble to see the P5–P95 band of the total demand over time."));
    tabs_->addTab(bands_, tr("Time Bands"));
    auto* histograms = new QWidget(this);
    auto* h = new QHBoxLayout(histograms);
    h->setContentsMargins(0, 0, 0, 0);
    energyHistogram_ = plot(tr("Energy per hour [kWh/h]"), tr("Variants"),
                            tr("Run an ensemble to see the spread of the energy per hour."));
    peakHistogram_ = plot(tr("Peak demand [kW]"), tr("Variants"),
                          tr("Run an ensemble to see the spread of the peak power."));
    h->addWidget(energyHistogram_);
    h->addWidget(peakHistogram_);
    tabs_->addTab(histograms, tr("Histograms"));
    auto* cycles = new QWidget(this);
    auto* v = new QHBoxLayout(cycles);
    v->setContentsMargins(0, 0, 0, 0);
    cycleEnergy_ = plot(tr("Cycle"), tr("Energy demand [kWh]"),
                        tr("The per-cycle trend appears for a plan of several cycles."));
    cyclePeak_ = plot(tr("Cycle"), tr("Peak demand [kW]"), QString());
    v->addWidget(cycleEnergy_);
    v->addWidget(cyclePeak_);
    tabs_->addTab(cycles, tr("Per Cycle"));

    // The form scrolls: a bottom dock must not make the window taller than the screen.
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(left);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumWidth(left->sizeHint().width() / 2);
    auto* splitter = new QSplitter(this);
    splitter->addWidget(scroll);
    splitter->addWidget(tabs_);
    splitter->setStretchFactor(1, 3);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(splitter);

    connect(operator_, &QComboBox::activated, this, [this] {
        // A preset replaces the settings; the seed, N and the operator spread stay.
        var::Settings s = *var::preset(operator_->currentData().toString().toStdString());
        const var::Settings old = settings();
        s.seed = old.seed;
        s.variants = old.variants;
        s.operator_sigma = old.operator_sigma;
        setSettings(s, tr("Operator preset %1").arg(operator_->currentText()), {});
    });
    const std::pair<QDoubleSpinBox*, QString> fields[] = {
        {median_, tr("Speed median")},
        {sigma_, tr("Speed sigma")},
        {operatorSigma_, tr("Operator sigma")},
        {pause_, tr("Mean pause")},
        {cv_, tr("Payload CV")},
        {sigmaDeg_, tr("Position sigma (angles)")},
        {sigmaM_, tr("Position sigma (lengths)")},
        {variants_, tr("Variants N")},
        {seed_, tr("Seed")}};
    for (const auto& [box, name] : fields)
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [this, name = name] { formEdited(tr("Ensemble: %1").arg(name), name); });
    connect(run_, &QPushButton::clicked, this, &EnsemblePanel::run);
    connect(cancel_, &QPushButton::clicked, this, &EnsemblePanel::cancel);
    connect(table_, &QTableView::activated, this, &EnsemblePanel::openVariant);
    connect(&watcher_, &QFutureWatcher<std::shared_ptr<const var::Ensemble>>::finished, this,
            &EnsemblePanel::finished);
    progressTimer_.setInterval(100);
    connect(&progressTimer_, &QTimer::timeout, this, [this] {
        if (job_)
            progress_->setValue(static_cast<int>(job_->done.load()));
    });
    connect(document_, &PlanDocument::variabilityChanged, this, &EnsemblePanel::loadForm);
    connect(document_, &PlanDocument::planReset, this, [this] {
        ensemble_.reset();
        loadForm();
        showResults();
        emit ensembleChanged();
    });
    connect(document_, &PlanDocument::computationChanged, this, [this] {
        showPlanCurves();
        status_->setText(statusText());
    });
    loadForm();
    showResults();
}

EnsemblePanel::~EnsemblePanel() {
    if (job_)
        job_->cancel = true;
    watcher_.waitForFinished();
}

var::Settings EnsemblePanel::settings() const {
    Messages ignored; // the plan reader has checked the key
    const Plan& p = document_->plan();
    return var::resolve(p.variability.isNull() ? nullptr : &p.variability, {}, ignored);
}

void EnsemblePanel::setSettings(const var::Settings& s, const QString& text, const QString& key) {
    document_->undoStack()->push(
        new SetVariabilityCommand(document_, var::toPlanJson(s), text, key));
}

void EnsemblePanel::loadForm() {
    loading_ = true;
    const var::Settings s = settings();
    operator_->setCurrentIndex(operator_->findData(QString::fromStdString(s.op)));
    median_->setEditValue(s.speed_median);
    sigma_->setEditValue(s.speed_sigma);
    operatorSigma_->setEditValue(s.operator_sigma);
    pause_->setEditValue(s.pause_mean_s);
    cv_->setEditValue(s.payload_cv);
    sigmaDeg_->setEditValue(s.position_sigma_deg);
    sigmaM_->setEditValue(s.position_sigma_m);
    variants_->setValue(static_cast<double>(s.variants));
    seed_->setValue(static_cast<double>(s.seed));
    loading_ = false;
}

void EnsemblePanel::formEdited(const QString& text, const QString& key) {
    if (loading_)
        return;
    var::Settings s = settings();
    s.speed_median = median_->editValue();
    s.speed_sigma = sigma_->editValue();
    s.operator_sigma = operatorSigma_->editValue();
    s.pause_mean_s = pause_->editValue();
    s.payload_cv = cv_->editValue();
    s.position_sigma_deg = sigmaDeg_->editValue();
    s.position_sigma_m = sigmaM_->editValue();
    s.variants = static_cast<std::uint64_t>(variants_->value());
    s.seed = static_cast<std::uint64_t>(seed_->value());
    setSettings(s, text, key);
}

void EnsemblePanel::run() {
    if (isRunning() || !document_->machine())
        return;
    auto job = std::make_shared<Job>();
    const var::Settings s = settings();
    job->total = static_cast<std::size_t>(s.variants);
    job->generation = document_->generation();
    job->plan = document_->plan();
    job->clock.start();
    var::EnsembleOptions o;
    o.variants = s.variants;
    // The powertrain variants the document computed (resolved over the type's defaults).
    if (const auto c = document_->computation(); c && document_->isComputationCurrent())
        for (const pt::VariantResult& r : c->powertrain)
            o.powertrains.push_back(r.config);
    o.progress = [job = job.get()](std::size_t done, std::size_t) {
        job->done = done;
        return !job->cancel.load();
    };
    job_ = job;
    progress_->setRange(0, static_cast<int>(std::min<std::size_t>(job->total, INT_MAX)));
    progress_->setValue(0);
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    status_->setText(tr("Computing %n variant(s)…", nullptr, static_cast<int>(job->total)));
    progressTimer_.start();
    watcher_.setFuture(QtConcurrent::run([job, s, o]() -> std::shared_ptr<const var::Ensemble> {
        auto e = std::make_shared<var::Ensemble>(var::runEnsemble(job->plan, s, o, job->messages));
        return e;
    }));
}

void EnsemblePanel::cancel() {
    if (job_)
        job_->cancel = true;
}

bool EnsemblePanel::waitForFinished(int timeoutMs) {
    QElapsedTimer t;
    t.start();
    while (isRunning() && t.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QCoreApplication::processEvents();
    return !isRunning();
}

void EnsemblePanel::finished() {
    progressTimer_.stop();
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    const std::shared_ptr<Job> job = std::exchange(job_, nullptr);
    const std::shared_ptr<const var::Ensemble> result = watcher_.result();
    if (!job || !result)
        return;
    progress_->setValue(static_cast<int>(job->done.load()));
    if (job->messages.hasErrors()) {
        const Message& m = job->messages.items().front();
        status_->setText(tr("The plan has errors; no ensemble was computed: %1")
                             .arg(QString::fromStdString(m.text)));
        return;
    }
    if (result->cancelled) {
        status_->setText(tr("Cancelled after %1 of %2 variants; the results shown are the "
                            "previous ones.")
                             .arg(job->done.load())
                             .arg(job->total));
        return;
    }
    ensemble_ = result;
    ensemblePlan_ = std::move(job->plan);
    ensembleGeneration_ = job->generation;
    showResults();
    emit ensembleChanged();
    emit statusMessage(tr("Ensemble of %n variant(s) computed in %1 s", nullptr,
                          static_cast<int>(result->records.size()))
                           .arg(QLocale().toString(job->clock.elapsed() / 1000.0, 'f', 2)));
}

QString EnsemblePanel::statusText() const {
    if (!ensemble_)
        return tr("Set the operator's variability and press Run: variant 0 is the nominal "
                  "plan, every other variant a seeded variation of it.");
    QString text = tr("%1 variants, %2 failed, seed %3, operator %4.")
                       .arg(ensemble_->records.size())
                       .arg(ensemble_->failed())
                       .arg(ensemble_->settings.seed)
                       .arg(QString::fromStdString(ensemble_->settings.op));
    if (ensembleGeneration_ != document_->generation())
        text += QLatin1Char(' ') + tr("The plan has changed since: run again to update.");
    return text;
}

void EnsemblePanel::showResults() {
    QList<QPair<QString, QString>> labels;
    if (const Machine* m = document_->machine())
        for (const ActuatorPort& a : m->actuators())
            labels.append({QString::fromStdString(a.id), machineText("Channel", a.label, m)});
    model_->setEnsemble(ensemble_, labels);
    table_->resizeColumnsToContents();
    status_->setText(statusText());
    bands_->clear();
    energyHistogram_->clear();
    peakHistogram_->clear();
    showPlanCurves();
    if (!ensemble_)
        return;
    const var::Curve b = var::ensembleBands(*ensemble_);
    const double w = ensemble_->window_s;
    EnsemblePlot::Band band;
    band.name = tr("P5–P95");
    band.colour = kBand;
    for (const QPointF& pt : steps(b.x, b.p5, w))
        band.x << pt.x(), band.lower << pt.y();
    for (const QPointF& pt : steps(b.x, b.p95, w))
        band.upper << pt.y();
    bands_->addBand(band);
    bands_->addLine({tr("P50"), steps(b.x, b.p50, w), kBand.darker(140)});
    const var::Record& nominal = ensemble_->records.front();
    if (nominal.variant == 0 && nominal.error.empty())
        bands_->addLine({tr("Nominal plan"), steps(b.x, nominal.bands, w), kNominal, Qt::DashLine});
    bands_->setAxisTitles(tr("Time [s]"),
                          tr("Total demand, %1-s mean [kW]").arg(QLocale().toString(w)));
    auto column = [&](const char* key) {
        std::vector<double> out;
        const auto it = std::find(ensemble_->keys.begin(), ensemble_->keys.end(), key);
        if (it == ensemble_->keys.end())
            return out;
        const auto k = static_cast<std::size_t>(it - ensemble_->keys.begin());
        for (const var::Record& r : ensemble_->records)
            if (r.error.empty() && std::isfinite(r.values[k]))
                out.push_back(r.values[k]);
        return out;
    };
    energyHistogram_->setBars(histogram(column("energy_per_hour_kWh_h"), tr("Variants")));
    peakHistogram_->setBars(histogram(column("peak_total_demand_kW"), tr("Variants")));
}

void EnsemblePanel::showPlanCurves() {
    ldc_->clear();
    auto percent = [](const std::vector<double>& y) {
        QList<QPointF> pts;
        for (std::size_t i = 0; i < y.size(); ++i)
            pts << QPointF(static_cast<double>(i), y[i]);
        return pts;
    };
    if (ensemble_) {
        const var::Curve c = var::ensembleLdc(*ensemble_);
        EnsemblePlot::Band band;
        band.name = tr("P5–P95 of the variants");
        band.colour = kBand;
        for (std::size_t i = 0; i < c.x.size() && i < c.p5.size(); ++i)
            band.x << c.x[i] * 100;
        band.lower = toList(c.p5);
        band.upper = toList(c.p95);
        ldc_->addBand(band);
        ldc_->addLine({tr("P50"), percent(c.p50), kBand.darker(140)});
    }
    // The plan's own curves (a single plan too): from the computed total demand.
    cycleEnergy_->clear();
    cyclePeak_->clear();
    const auto c = document_->computation();
    if (!c || !c->ok() || !c->profile.layout.hasTotals() || c->profile.columns.empty())
        return;
    QList<QPointF> energy, peak;
    for (const CycleFigures& f :
         cycleFigures(c->profile, c->schedule.cycle_time_s, c->schedule.cycles)) {
        energy << QPointF(f.cycle, kUnitKilowattHour.fromSI(f.energy_demand_J));
        peak << QPointF(f.cycle, kUnitKilowatt.fromSI(f.peak_demand_W));
    }
    cycleEnergy_->addLine({tr("Energy demand per cycle"), energy, kBand});
    cyclePeak_->addLine({tr("Peak demand per cycle"), peak, kNominal});
    const Eigen::ArrayXd& total = c->profile.columns[c->profile.layout.total_demand];
    std::vector<double> kW(static_cast<std::size_t>(total.size()));
    for (Eigen::Index k = 0; k < total.size(); ++k)
        kW[static_cast<std::size_t>(k)] = kUnitKilowatt.fromSI(total[k]);
    ldc_->addLine({ensemble_ ? tr("This plan") : tr("Load-duration curve"),
                   percent(var::loadDurationCurve(std::move(kW))), kNominal,
                   ensemble_ ? Qt::DashLine : Qt::SolidLine});
}

void EnsemblePanel::openVariant(const QModelIndex& index) {
    if (!ensemble_ || !index.isValid())
        return;
    const std::uint64_t v = model_->variantAt(proxy_->mapToSource(index).row());
    Messages m;
    const std::optional<Plan> plan = var::emitVariant(ensemblePlan_, ensemble_->settings, v, m);
    if (!plan) {
        emit statusMessage(
            tr("Variant %1 cannot be derived: %2")
                .arg(v)
                .arg(m.empty() ? QString() : QString::fromStdString(m.items().front().text)));
        return;
    }
    emit openPlanRequested(
        *plan, tr("%1 – variant %2").arg(QString::fromStdString(ensemblePlan_.name)).arg(v));
}

} // namespace lpg::ui
