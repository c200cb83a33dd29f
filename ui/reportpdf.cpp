#include "reportpdf.h"

#include "charts/chartpanel.h"
#include "machineparametermodel.h"
#include "plandocument.h"
#include "plantablemodel.h"
#include "preferences.h"
#include "sankeyview.h"
#include "units.h"

#include "profile/compute.h"
#include "profile/summaryfields.h"

#include <QApplication>
#include <QBuffer>
#include <QDateTime>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QLocale>
#include <QMessageBox>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QStyle>
#include <QSvgGenerator>
#include <QSvgRenderer>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>

namespace lpg::ui {

namespace {

constexpr int kDpi = 96; // page coordinates in CSS pixels, as the widgets draw

//! The report's fonts, from the application font. A hair of letter spacing turns the
//! ligatures off, so that the PDF's text reads and searches as written ("flows", not "ﬂows").
struct Fonts {
    QFont body, bold, small, smallBold, h1, h2, title;
    explicit Fonts(const QFont& base) {
        auto make = [&](double points, bool boldFace) {
            QFont f = base;
            f.setPointSizeF(points);
            f.setBold(boldFace);
            f.setLetterSpacing(QFont::AbsoluteSpacing, 0.02);
            return f;
        };
        body = make(9.5, false);
        bold = make(9.5, true);
        small = make(7.5, false);
        smallBold = make(7.5, true);
        h2 = make(13, true);
        h1 = make(22, true);
        title = make(11, false);
    }
};

//! Places blocks top down on pages and keeps what to draw on each; drawn once the page count
//! is known (for "page n of N").
class Pager {
public:
    using Draw = std::function<void(QPainter&)>;

    Pager(const QRectF& content, QPaintDevice* device)
        : content_(content)
        , device_(device)
        , y_(content.top()) {
        pages_.emplace_back();
    }

    QPaintDevice* device() const { return device_; }
    double width() const { return content_.width(); }
    double remaining() const { return content_.bottom() - y_; }
    double pageHeight() const { return content_.height(); }
    bool atTop() const { return y_ <= content_.top() + 0.5; }
    void newPage() {
        if (atTop() && pages_.back().empty())
            return;
        pages_.emplace_back();
        y_ = content_.top();
    }
    //! A block `h` high at the current position, on a new page if it does not fit.
    QRectF take(double h) {
        if (h > remaining() && !atTop())
            newPage();
        const QRectF r(content_.left(), y_, content_.width(), h);
        y_ += h;
        return r;
    }
    void space(double h) { y_ = std::min(y_ + h, content_.bottom()); }
    void add(Draw d) { pages_.back().push_back(std::move(d)); }
    const std::vector<std::vector<Draw>>& pages() const { return pages_; }

private:
    QRectF content_;
    QPaintDevice* device_;
    double y_;
    std::vector<std::vector<Draw>> pages_;
};

void heading(Pager& pager, const QString& text, const QFont& font, bool newPage = true) {
    if (newPage)
        pager.newPage();
    const QFontMetricsF fm(font, pager.device());
    const double h = fm.height() + 8;
    if (pager.remaining() < h + 80)
        pager.newPage();
    const QRectF r = pager.take(h);
    pager.add([=](QPainter& p) {
        p.setFont(font);
        p.setPen(Qt::black);
        p.drawText(r, Qt::AlignLeft | Qt::AlignTop, text);
        QPen line(QColor(0x40, 0x40, 0x40));
        line.setWidthF(0.8);
        p.setPen(line);
        p.drawLine(QPointF(r.left(), r.bottom() - 3), QPointF(r.right(), r.bottom() - 3));
    });
    pager.space(6);
}

void paragraph(Pager& pager, const QString& text, const QFont& font, double after = 6) {
    const QFontMetricsF fm(font, pager.device());
    const QRectF box =
        fm.boundingRect(QRectF(0, 0, pager.width(), 1e6), Qt::TextWordWrap | Qt::AlignLeft, text);
    const QRectF r = pager.take(box.height() + 2);
    pager.add([=](QPainter& p) {
        p.setFont(font);
        p.setPen(Qt::black);
        p.drawText(r, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, text);
    });
    pager.space(after);
}

//! A table across the page in the small font; the header repeats on every page it spans.
//! `numeric` columns are right-aligned.
void table(Pager& pager, const ReportPdf::Table& t, const Fonts& fonts,
           const std::vector<int>& numeric = {}) {
    const QFontMetricsF fm(fonts.small, pager.device());
    const QFontMetricsF bfm(fonts.smallBold, pager.device());
    const int columns = static_cast<int>(t.header.size());
    if (columns == 0)
        return;
    // Each column between its least width (its widest cell, the longest word of its header:
    // headers wrap) and its natural one (the header unwrapped), across the page.
    constexpr double pad = 8;
    std::vector<double> least(static_cast<std::size_t>(columns), 0);
    std::vector<double> natural(static_cast<std::size_t>(columns), 0);
    for (int c = 0; c < columns; ++c) {
        const auto i = static_cast<std::size_t>(c);
        for (const QString& line : t.header[c].split(QLatin1Char('\n'))) {
            natural[i] = std::max(natural[i], bfm.horizontalAdvance(line));
            for (const QString& word : line.split(QLatin1Char(' ')))
                least[i] = std::max(least[i], bfm.horizontalAdvance(word));
        }
    }
    for (const auto& row : t.rows) {
        if (row.section)
            continue;
        for (int c = 0; c < columns && c < row.cells.size(); ++c) {
            const auto i = static_cast<std::size_t>(c);
            least[i] = std::max(least[i], fm.horizontalAdvance(row.cells[c]));
        }
    }
    double leastSum = 0, naturalSum = 0;
    for (int c = 0; c < columns; ++c) {
        const auto i = static_cast<std::size_t>(c);
        least[i] += pad + 2;
        natural[i] = std::max(natural[i] + pad + 2, least[i]);
        leastSum += least[i];
        naturalSum += natural[i];
    }
    std::vector<double> widths(static_cast<std::size_t>(columns), 0);
    const double page = pager.width();
    for (int c = 0; c < columns; ++c) {
        const auto i = static_cast<std::size_t>(c);
        if (naturalSum <= page) // room to spare: shared in proportion
            widths[i] = natural[i] * page / naturalSum;
        else if (leastSum <= page) // headers wrap as far as needed
            widths[i] = least[i] + (natural[i] - least[i]) * (page - leastSum) /
                                       std::max(1e-9, naturalSum - leastSum);
        else // too narrow even so: cells are elided
            widths[i] = least[i] * page / leastSum;
    }
    int headerLines = 1;
    for (int c = 0; c < columns; ++c) {
        const QRectF box =
            bfm.boundingRect(QRectF(0, 0, widths[static_cast<std::size_t>(c)] - pad, 1e6),
                             Qt::TextWordWrap, t.header[c]);
        headerLines =
            std::max(headerLines, static_cast<int>(std::lround(box.height() / bfm.lineSpacing())));
    }
    std::vector<double> x(static_cast<std::size_t>(columns) + 1, 0);
    for (int c = 0; c < columns; ++c)
        x[static_cast<std::size_t>(c) + 1] =
            x[static_cast<std::size_t>(c)] + widths[static_cast<std::size_t>(c)];
    // What the drawing closures keep: by value, they run after this returns.
    std::vector<bool> right(static_cast<std::size_t>(columns), false);
    for (int c : numeric)
        if (c >= 0 && c < columns)
            right[static_cast<std::size_t>(c)] = true;
    auto align = [right](int c) {
        return (right[static_cast<std::size_t>(c)] ? Qt::AlignRight : Qt::AlignLeft);
    };
    const QStringList headerCells = t.header;
    const double rowH = fm.height() + 4;
    const double headerH = headerLines * bfm.lineSpacing() + 6;
    const Fonts f = fonts;

    auto header = [&] {
        const QRectF r = pager.take(headerH);
        pager.add([=](QPainter& p) {
            p.fillRect(r, QColor(0xe4, 0xe8, 0xee));
            p.setFont(f.smallBold);
            p.setPen(Qt::black);
            for (int c = 0; c < columns; ++c) {
                const QRectF cell(r.left() + x[static_cast<std::size_t>(c)] + pad / 2, r.top() + 3,
                                  widths[static_cast<std::size_t>(c)] - pad, r.height() - 6);
                p.drawText(cell, align(c) | Qt::AlignBottom | Qt::TextWordWrap, headerCells[c]);
            }
        });
    };
    header();
    bool shade = false;
    for (const auto& row : t.rows) {
        if (rowH > pager.remaining()) {
            pager.newPage();
            header();
        }
        const QRectF r = pager.take(rowH);
        const bool shaded = shade && !row.section;
        shade = row.section ? false : !shade;
        pager.add([=](QPainter& p) {
            if (shaded)
                p.fillRect(r, QColor(0xf4, 0xf5, 0xf7));
            p.setPen(Qt::black);
            if (row.section) {
                p.setFont(f.smallBold);
                p.drawText(r.adjusted(4, 0, -4, 0), Qt::AlignLeft | Qt::AlignVCenter,
                           row.cells.value(0));
                return;
            }
            p.setFont(f.small);
            const QFontMetricsF m(f.small, p.device());
            for (int c = 0; c < columns && c < row.cells.size(); ++c) {
                const QRectF cell(r.left() + x[static_cast<std::size_t>(c)] + 4, r.top(),
                                  widths[static_cast<std::size_t>(c)] - 8, r.height());
                p.drawText(cell, align(c) | Qt::AlignVCenter,
                           m.elidedText(row.cells[c], Qt::ElideRight, cell.width()));
            }
        });
    }
    pager.space(10);
}

//! The charts into `target`: through an SVG drawing (Qt Charts' legends do not survive a direct
//! rendering into a PDF), in the paper palette if the panel's is dark.
void drawCharts(QPainter& painter, ChartPanel& charts, const QRectF& target,
                const QPalette& paper) {
    const QPalette own = charts.palette();
    const bool dark = own.color(QPalette::Base).lightness() < 128;
    if (dark)
        charts.setPalette(paper);
    const QSize size = target.size().toSize();
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(size);
    svg.setResolution(kDpi);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    QPainter drawing(&svg);
    charts.render(&drawing, QRectF(QPointF(0, 0), QSizeF(size)));
    drawing.end();
    if (dark)
        charts.setPalette(own);
    QSvgRenderer renderer(buffer.data());
    renderer.render(&painter, target);
}

QString figure(std::optional<double> v, int digits = 4) {
    return v && std::isfinite(*v) ? formatNumber(*v, digits) : QStringLiteral("–");
}

//! The display name of a plan figure of the summary table.
QString planFieldName(std::string_view key) {
    static const std::pair<std::string_view, const char*> names[] = {
        {"cycle_time", QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Cycle time")},
        {"cycles", QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Cycles")},
        {"duration", QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Plan duration")},
        {"energy_demand", QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Energy demand (plan)")},
        {"energy_demand_per_cycle", QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Energy per cycle")},
        {"energy_recoverable",
         QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Recoverable energy (plan)")},
        {"mean_power", QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Mean total demand")},
        {"energy_per_operating_hour",
         QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Energy per operating hour")},
        {"peak_total_demand", QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Peak total demand")},
        {"peak_total_demand_time",
         QT_TRANSLATE_NOOP("lpg::ui::ReportPdf", "Time of the peak total demand")},
    };
    for (const auto& [k, text] : names)
        if (k == key)
            return ReportPdf::tr(text);
    return toQString(key);
}

} // namespace

// --- the variant table ------------------------------------------------------------------------

ReportPdf::Table ReportPdf::variantTable(const std::vector<pt::VariantResult>& variants) {
    Table t;
    t.header << tr("Figure") << tr("Unit");
    for (const pt::VariantResult& v : variants)
        t.header << toQString(v.config.id);
    if (variants.empty())
        return t;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto section = [&](const QString& name) { t.rows.push_back({{name}, true}); };
    auto text = [&](const QString& name, auto&& value) {
        Table::Row row;
        row.cells << name << QString();
        for (const pt::VariantResult& v : variants)
            row.cells << value(v);
        t.rows.push_back(std::move(row));
    };
    // A figure in `unit` (×`factor` for a share in %); left out where it applies to none.
    auto number = [&](const QString& name, const QString& unit, auto&& value, double factor = 1) {
        Table::Row row;
        row.cells << name << unit;
        bool any = false;
        for (const pt::VariantResult& v : variants) {
            const double x = value(v);
            any = any || std::isfinite(x);
            row.cells << (std::isfinite(x) ? formatNumber(x * factor, 4) : QStringLiteral("–"));
        }
        if (any)
            t.rows.push_back(std::move(row));
    };
    const QString l = QStringLiteral("l"), kg = QStringLiteral("kg"), kWh = QStringLiteral("kWh");
    const QString kW = QStringLiteral("kW"), kJ = QStringLiteral("kJ"), pc = QStringLiteral("%");
    using V = const pt::VariantResult&;

    text(tr("Hydraulic supply"), [](V v) { return SankeyView::supplyText(v.config.supply); });
    text(tr("Prime mover and carrier"), [](V v) { return SankeyView::driveText(v.config.drive); });

    section(tr("Per hour of work"));
    number(tr("Fuel"), QStringLiteral("l/h"), [](V v) { return v.figures.fuel_l; });
    number(tr("Fuel (mass)"), QStringLiteral("kg/h"), [](V v) { return v.figures.fuel_kg; });
    number(tr("CO₂, fossil"), QStringLiteral("kg/h"), [](V v) { return v.figures.co2_fossil_kg; });
    number(tr("CO₂, biogenic"), QStringLiteral("kg/h"),
           [](V v) { return v.figures.co2_biogenic_kg; });
    number(tr("Battery, at the terminals"), QStringLiteral("kWh/h"),
           [](V v) { return v.figures.battery_terminal_kWh; });
    number(tr("Battery, chemical"), QStringLiteral("kWh/h"),
           [](V v) { return v.figures.battery_chemical_kWh; });
    number(tr("Grid"), QStringLiteral("kWh/h"), [](V v) { return v.figures.grid_kWh; });
    number(tr("Hydrogen"), QStringLiteral("kg/h"), [](V v) { return v.figures.h2_kg; });
    number(tr("Hydrogen, SoC-corrected"), QStringLiteral("kg/h"),
           [](V v) { return v.figures.h2_kg_soc_corrected; });
    number(tr("Prime-mover power, mean"), kW, [](V v) { return v.figures.prime_mover_mean_kW; });
    number(tr("Prime-mover power, peak"), kW, [](V v) { return v.figures.prime_mover_peak_kW; });
    number(
        tr("Engine load factor"), pc, [](V v) { return v.figures.engine_load_factor; }, 100);

    const double hours = variants.front().config.shift.hours;
    section(tr("Per shift (%1)").arg(formatQuantity(hours, QStringLiteral("h"))));
    number(tr("Fuel"), l, [](V v) { return v.figures.shift_fuel_l; });
    number(tr("Battery, beginning of life"), kWh, [](V v) { return v.figures.battery_kWh_bol; });
    number(tr("Battery, end of life"), kWh, [](V v) { return v.figures.battery_kWh_eol; });
    number(tr("Battery mass"), kg, [](V v) { return v.figures.battery_mass_kg; });
    number(tr("Battery volume"), l, [](V v) { return v.figures.battery_volume_l; });
    number(tr("C-rate, peak"), QStringLiteral("1/h"), [](V v) { return v.figures.peak_c_rate; });
    number(tr("C-rate, 60 s mean"), QStringLiteral("1/h"),
           [](V v) { return v.figures.c_rate_60s; });
    number(
        tr("State of charge, minimum"), pc, [](V v) { return v.figures.soc_min; }, 100);
    number(tr("Fuel-cell rating"), kW, [](V v) { return v.figures.fc_rating_kW; });
    number(tr("Hydrogen"), kg, [](V v) { return v.figures.shift_h2_kg; });
    number(tr("Hydrogen tank mass"), kg, [](V v) { return v.figures.h2_tank_mass_kg; });
    number(tr("Hydrogen tank volume"), l, [](V v) { return v.figures.h2_tank_volume_l; });

    section(tr("Per cycle"));
    auto perCycle = [](V v, double joules) { return joules / (v.cycles > 0 ? v.cycles : 1) / 1e3; };
    number(tr("Energy carrier"), kJ, [&](V v) { return perCycle(v, v.ledger.carrier); });
    number(tr("Work"), kJ, [&](V v) { return perCycle(v, v.ledger.work); });
    number(tr("Recoverable"), kJ, [&](V v) { return perCycle(v, v.ledger.recoverable); });
    number(tr("Recovered"), kJ, [&](V v) { return perCycle(v, v.ledger.recovered); });
    number(tr("Auxiliaries"), kJ, [&](V v) { return perCycle(v, v.ledger.aux); });
    number(tr("Standby"), kJ, [&](V v) { return perCycle(v, v.ledger.standby); });
    for (std::size_t i = 0; i < pt::kLossCount; ++i) {
        const std::string key = "loss:" + std::string(pt::lossKey(static_cast<pt::Loss>(i)));
        Table::Row row;
        row.cells << SankeyView::nodeLabel(key, nullptr, nullptr) << kJ;
        bool any = false;
        for (const pt::VariantResult& v : variants) {
            const double x = perCycle(v, v.ledger.loss[i]);
            any = any || x != 0;
            row.cells << formatNumber(x, 4);
        }
        if (any)
            t.rows.push_back(std::move(row));
    }

    if (variants.size() > 1) {
        section(tr("Savings against %1").arg(toQString(variants.front().config.id)));
        number(
            tr("Energy carrier"), pc,
            [&](V v) { return v.saving_carrier ? *v.saving_carrier : nan; }, 100);
        number(
            tr("Fuel"), pc, [&](V v) { return v.saving_fuel ? *v.saving_fuel : nan; }, 100);
    }
    return t;
}

// --- writing ----------------------------------------------------------------------------------

bool ReportPdf::write(PlanDocument& document, ChartPanel* charts, const QString& path,
                      QString& error, int* pageCount) {
    if (!document.waitForComputation()) {
        error = tr("The computation did not finish.");
        return false;
    }
    const auto computation = document.computation();
    if (!computation || !computation->evaluated || !computation->ok()) {
        error = tr("The plan has errors (see the plan check): there is nothing to report.");
        return false;
    }
    const Computation& c = *computation;
    const Plan& plan = document.plan();
    const Machine* machine = document.machine();

    // The charts as the panel shows them (a new panel if none was given), the diagrams by a
    // view of their own in the report's font; light, as on paper.
    const QPalette paper = QApplication::style()->standardPalette();
    std::unique_ptr<ChartPanel> ownCharts;
    if (!charts) {
        ownCharts = std::make_unique<ChartPanel>(&document);
        ownCharts->setPalette(paper);
        charts = ownCharts.get();
    }
    const Fonts fonts(QApplication::font());
    SankeyView sankey(&document);
    sankey.setPalette(paper);
    QFont diagramFont = fonts.small;
    diagramFont.setPointSizeF(8);
    sankey.setFont(diagramFont);

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        error = tr("Could not write %1: %2").arg(path, file.errorString());
        return false;
    }
    const QString planName = plan.name.empty() ? document.displayName() : toQString(plan.name);
    QPdfWriter pdf(&file);
    pdf.setResolution(kDpi);
    pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                  QMarginsF(16, 14, 16, 14), QPageLayout::Millimeter));
    pdf.setTitle(tr("LPG report — %1").arg(planName));
    pdf.setCreator(QStringLiteral("LPG %1").arg(QStringLiteral(LPG_VERSION)));

    const QRect paint = pdf.pageLayout().paintRectPixels(kDpi);
    const QFontMetricsF smallFm(fonts.small, &pdf);
    const double footer = smallFm.height() + 10;
    const QRectF content(0, 0, paint.width(), paint.height() - footer);
    Pager pager(content, &pdf);

    // --- title page ---
    const QString machineName = machine ? toQString(machine->name) : tr("no machine");
    const QString machineType =
        machine
            ? QCoreApplication::translate("MachineType", std::string(machine->type().name).c_str())
            : QString();
    pager.space(content.height() * 0.12);
    paragraph(pager, tr("Load profile study"), fonts.title, 4);
    paragraph(pager, planName, fonts.h1, 14);
    QStringList facts;
    facts << tr("Machine: %1 (%2%3)")
                 .arg(machineName, machineType,
                      plan.machine.preset.empty()
                          ? QString()
                          : tr(", preset %1").arg(toQString(plan.machine.preset)));
    if (!document.filePath().isEmpty())
        facts << tr("Plan file: %1").arg(QFileInfo(document.filePath()).fileName());
    facts << tr("Created: %1")
                 .arg(QLocale().toString(QDateTime::currentDateTime(), QLocale::ShortFormat));
    facts << tr("LPG %1").arg(QStringLiteral(LPG_VERSION));
    for (const QString& f : facts)
        paragraph(pager, f, fonts.body, 2);
    pager.space(24);
    paragraph(pager,
              tr("The method follows: S. Kapustyan, P. Tetey, T. Grube, J. Linssen: Development of "
                 "a Load Profile Generator for Non-road Mobile Machinery. Forschungszentrum Jülich "
                 "GmbH, Institute of Climate and Energy Systems (ICE-2), and Technische Hochschule "
                 "Mittelhessen, CCCE."),
              fonts.body, 18);
    QStringList contents = {tr("1. The plan: settings and tasks"),
                            tr("2. The machine's parameters"), tr("3. Charts"), tr("4. Summary")};
    if (!c.powertrain.empty()) {
        contents << tr("5. Powertrain variants") << tr("6. Energy flows");
    }
    paragraph(pager, tr("Contents"), fonts.bold, 2);
    for (const QString& line : contents)
        paragraph(pager, line, fonts.body, 1);

    // --- the plan ---
    heading(pager, tr("1. The plan"), fonts.h2);
    {
        Table t;
        t.header << tr("Setting") << tr("Value");
        auto row = [&](const QString& a, const QString& b) { t.rows.push_back({{a, b}, false}); };
        row(tr("Name"), planName);
        row(tr("Sample interval Δt"), formatQuantity(plan.sample_interval_s, QStringLiteral("s")));
        row(tr("Default ramp"), formatQuantity(plan.default_ramp * 100, QStringLiteral("%")));
        row(tr("Cycle repeats"), QString::number(plan.cycle_repeats));
        row(tr("Tasks"), QString::number(plan.tasks.size()));
        row(tr("Cycle time"), formatQuantity(c.schedule.cycle_time_s, QStringLiteral("s"), 5));
        row(tr("Samples"), QString::number(c.schedule.samples));
        table(pager, t, fonts);
    }
    {
        PlanTableModel model(&document);
        Table t;
        const int status = PlanTableModel::column(PlanTableModel::Column::Status);
        t.header << tr("#");
        for (int col = 0; col < model.columnCount(); ++col)
            if (col != status)
                t.header << model.headerData(col, Qt::Horizontal).toString();
        for (int r = 0; r < model.rowCount(); ++r) {
            Table::Row row;
            row.cells << QString::number(r + 1);
            for (int col = 0; col < model.columnCount(); ++col)
                if (col != status)
                    row.cells << model.data(model.index(r, col)).toString();
            t.rows.push_back(std::move(row));
        }
        std::vector<int> numeric;
        for (int i = 2; i < t.header.size(); ++i)
            numeric.push_back(i);
        table(pager, t, fonts, numeric);
    }

    // --- the machine ---
    heading(pager, tr("2. The machine"), fonts.h2);
    paragraph(pager, tr("%1 — %2").arg(machineName, machineType), fonts.body);
    if (machine) {
        Table t;
        t.header << tr("Parameter") << tr("Key") << tr("Value") << tr("Unit");
        const auto specs = machine->parameterSpecs();
        std::vector<std::string_view> groups;
        for (const ParamSpec& s : specs)
            if (std::find(groups.begin(), groups.end(), s.group) == groups.end())
                groups.push_back(s.group);
        for (std::string_view g : groups) {
            t.rows.push_back({{MachineParameterModel::groupText(toQString(g), machine)}, true});
            for (std::size_t i = 0; i < specs.size(); ++i) {
                const ParamSpec& s = specs[i];
                if (s.group != g)
                    continue;
                QString value;
                QString unit = unitText(s.unit);
                switch (s.type) {
                case ParamType::Number:
                    value = formatNumber(machine->number(i), 6);
                    break;
                case ParamType::Choice:
                    value = toQString(machine->choice(i));
                    break;
                case ParamType::Boxes: {
                    const std::vector<Box> boxes = machine->boxes(i);
                    double mass = 0;
                    for (const Box& b : boxes)
                        mass += b.mass;
                    value = tr("blocks: %1, mass %2")
                                .arg(boxes.size())
                                .arg(formatQuantity(mass, QStringLiteral("kg")));
                    unit.clear();
                    break;
                }
                }
                t.rows.push_back(
                    {{MachineParameterModel::labelText(s, machine), toQString(s.key), value, unit},
                     false});
            }
        }
        table(pager, t, fonts, {2});
    }

    // --- charts ---
    heading(pager, tr("3. Charts"), fonts.h2);
    paragraph(pager,
              tr("The computed profile from %1 to %2, as the chart panel shows it.")
                  .arg(formatQuantity(charts->viewStart(), QStringLiteral("s")),
                       formatQuantity(charts->viewEnd(), QStringLiteral("s"))),
              fonts.body);
    {
        const QRectF r = pager.take(pager.remaining());
        pager.add([charts, r, paper](QPainter& p) { drawCharts(p, *charts, r, paper); });
    }

    // --- summary ---
    heading(pager, tr("4. Summary"), fonts.h2);
    {
        Table t;
        t.header << tr("Figure") << tr("Value") << tr("Unit");
        for (const PlanSummaryField* f : kPlanSummaryFields)
            t.rows.push_back({{planFieldName(f->key), figure(f->display(c.summary), 5),
                               toQString(f->unit.symbol)},
                              false});
        table(pager, t, fonts, {1});
    }
    {
        namespace f = summaryfield;
        const std::pair<const ActuatorSummaryField*, const char*> fields[] = {
            {&f::kPeakDemand, QT_TR_NOOP("Peak demand")},
            {&f::kPeakDemandTime, QT_TR_NOOP("at")},
            {&f::kMeanDemand, QT_TR_NOOP("Mean demand")},
            {&f::kActuatorEnergyKJ, QT_TR_NOOP("Energy demand")},
            {&f::kActuatorRecoverableKJ, QT_TR_NOOP("Recoverable")},
            {&f::kNetWork, QT_TR_NOOP("Net work")},
            {&f::kPeakForce, QT_TR_NOOP("Peak force")},
            {&f::kPeakPressure, QT_TR_NOOP("Peak pressure")},
            {&f::kPeakTorque, QT_TR_NOOP("Peak torque")},
        };
        Table t;
        t.header << tr("Actuator");
        for (const auto& [field, name] : fields)
            t.header << tr("%1\n[%2]").arg(tr(name), toQString(field->unit.symbol));
        for (const ActuatorSummary& a : c.summary.actuators) {
            Table::Row row;
            row.cells << machineText("Channel", a.label, machine);
            for (const auto& [field, name] : fields)
                row.cells << figure(field->display(a));
            t.rows.push_back(std::move(row));
        }
        std::vector<int> numeric;
        for (int i = 1; i < t.header.size(); ++i)
            numeric.push_back(i);
        table(pager, t, fonts, numeric);
    }

    // --- powertrain ---
    if (!c.powertrain.empty()) {
        heading(pager, tr("5. Powertrain variants"), fonts.h2);
        QStringList lines;
        for (const pt::VariantResult& v : c.powertrain)
            lines << SankeyView::variantTitle(v);
        paragraph(pager, lines.join(QLatin1Char('\n')), fonts.body);
        const Table t = variantTable(c.powertrain);
        std::vector<int> numeric;
        for (int i = 2; i < t.header.size(); ++i)
            numeric.push_back(i);
        table(pager, t, fonts, numeric);

        heading(pager, tr("6. Energy flows"), fonts.h2);
        paragraph(pager,
                  tr("Per cycle, from the energy carrier on the left to the work and every loss "
                     "on the right; the recovered energy loops back over the top."),
                  fonts.body);
        const double h = std::min(480.0, (pager.pageHeight() - 20) / 2);
        for (int v = 0; v < static_cast<int>(c.powertrain.size()); ++v) {
            const QRectF r = pager.take(h);
            pager.add(
                [&sankey, r, v](QPainter& p) { sankey.render(&p, r.adjusted(0, 0, 0, -10), v); });
        }
    }

    // --- draw, with the footers ---
    QPainter painter;
    if (!painter.begin(&pdf)) {
        error = tr("Could not write %1.").arg(path);
        return false;
    }
    const int pages = static_cast<int>(pager.pages().size());
    for (int i = 0; i < pages; ++i) {
        if (i > 0)
            pdf.newPage();
        for (const auto& draw : pager.pages()[static_cast<std::size_t>(i)]) {
            painter.save();
            draw(painter);
            painter.restore();
        }
        const QRectF foot(0, content.bottom() + 6, content.width(), footer - 6);
        QPen line(QColor(0x90, 0x90, 0x90));
        line.setWidthF(0.6);
        painter.setPen(line);
        painter.drawLine(foot.topLeft(), foot.topRight());
        painter.setPen(QColor(0x50, 0x50, 0x50));
        painter.setFont(fonts.small);
        painter.drawText(foot, Qt::AlignLeft | Qt::AlignBottom,
                         tr("LPG %1 · %2").arg(QStringLiteral(LPG_VERSION), planName));
        painter.drawText(foot, Qt::AlignRight | Qt::AlignBottom,
                         tr("Page %1 of %2").arg(i + 1).arg(pages));
    }
    painter.end();
    if (!file.commit()) {
        error = tr("Could not write %1: %2").arg(path, file.errorString());
        return false;
    }
    if (pageCount)
        *pageCount = pages;
    return true;
}

QString ReportPdf::exportInteractively(PlanDocument& document, ChartPanel* charts, QWidget* parent,
                                       const QString& suggestion) {
    QString path = QFileDialog::getSaveFileName(parent, tr("Export Report"), suggestion,
                                                tr("PDF document (*.pdf)"));
    if (path.isEmpty())
        return {};
    if (QFileInfo(path).suffix().toLower() != QStringLiteral("pdf"))
        path += QStringLiteral(".pdf");
    preferences::lastDirectory.set(QFileInfo(path).absolutePath());
    QString error;
    int pages = 0;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool ok = write(document, charts, path, error, &pages);
    QApplication::restoreOverrideCursor();
    if (!ok) {
        QMessageBox::warning(parent, tr("Export Report"), error);
        return {};
    }
    return tr("Exported the report to %1 (%2 pages)").arg(path).arg(pages);
}

} // namespace lpg::ui
