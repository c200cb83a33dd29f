#include "sankeyview.h"

#include "actuatorcolours.h"
#include "plandocument.h"
#include "preferences.h"
#include "units.h"

#include "profile/compute.h"

#include <QAction>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QSvgGenerator>
#include <QToolButton>
#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>

namespace lpg::ui {

namespace {

constexpr double kJoulesPerKWh = 3.6e6;

QString kWh(double joules) {
    return formatQuantity(joules / kJoulesPerKWh, QStringLiteral("kWh"), 3);
}

QColor carrierColour(std::string_view id) {
    if (id == "diesel")
        return {0x7a, 0x62, 0x4a};
    if (id == "hvo")
        return {0x1f, 0xa8, 0x5a};
    if (id == "h2")
        return {0x0b, 0xa5, 0xb5};
    if (id == "battery")
        return {0x2f, 0x80, 0xed};
    if (id == "grid")
        return {0x8e, 0x5c, 0xf6};
    return {0x80, 0x80, 0x80};
}

const QColor kWorkColour(0x1f, 0xa8, 0x5a);
const QColor kLossColour(0xe0, 0x3e, 0x2d);
const QColor kRecoveryColour(0xe6, 0x7e, 0x00);
const QColor kNeutralColour(0x80, 0x86, 0x8c);

QColor withAlpha(QColor c, double alpha) {
    c.setAlphaF(static_cast<float>(alpha));
    return c;
}

} // namespace

//! What draw() laid out: the layout, the node labels, the first carrier's colour.
struct SankeyView::Painted {
    SankeyLayout layout;
    std::vector<QString> labels;
    bool ok = false;
};

SankeyView::SankeyView(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , bar_(new QWidget(this))
    , variantLabel_(new QLabel(tr("&Variant:"), bar_))
    , variantBox_(new QComboBox(bar_)) {
    setObjectName(QStringLiteral("SankeyView"));
    setMouseTracking(true);
    setMinimumSize(160, 60); // it shares the short bottom dock area with the plan check
    setAutoFillBackground(false);

    export_ = new QAction(tr("Export &Energy Flows…"), this);
    export_->setToolTip(tr("Save the energy-flow diagram as a PNG or SVG image"));
    export_->setIconText(tr("Export…", "energy flows toolbar button; short"));
    connect(export_, &QAction::triggered, this, &SankeyView::exportInteractively);

    variantLabel_->setBuddy(variantBox_);
    variantBox_->setToolTip(tr("The powertrain variant whose energy flows are shown"));
    variantBox_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    connect(variantBox_, &QComboBox::activated, this, &SankeyView::selectVariant);
    auto* exportButton = new QToolButton(bar_);
    exportButton->setDefaultAction(export_);
    exportButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto* row = new QHBoxLayout(bar_);
    row->setContentsMargins(6, 4, 6, 0);
    row->addWidget(variantLabel_);
    row->addWidget(variantBox_);
    row->addStretch(1);
    row->addWidget(exportButton);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(bar_);
    layout->addStretch(1);

    connect(document_, &PlanDocument::computationChanged, this, &SankeyView::computationChanged);
    connect(document_, &PlanDocument::computationStarted, this, qOverload<>(&QWidget::update));
    computationChanged();
}

SankeyView::~SankeyView() = default;

// --- data -------------------------------------------------------------------------------------

void SankeyView::computationChanged() {
    // Keep the variant shown by its id across recomputations.
    std::string shown;
    if (computation_ && variant_ < static_cast<int>(computation_->powertrain.size()))
        shown = computation_->powertrain[static_cast<std::size_t>(variant_)].config.id;
    computation_ = document_->computation();
    const int count = variantCount();
    variant_ = 0;
    for (int i = 0; i < count; ++i)
        if (computation_->powertrain[static_cast<std::size_t>(i)].config.id == shown)
            variant_ = i;
    variantBox_->clear();
    for (int i = 0; i < count; ++i)
        variantBox_->addItem(variantTitle(computation_->powertrain[static_cast<std::size_t>(i)]));
    variantBox_->setCurrentIndex(count > 0 ? variant_ : -1);
    variantBox_->setVisible(count > 1);
    variantLabel_->setVisible(count > 1);
    export_->setEnabled(count > 0);
    selectVariant(variant_);
}

int SankeyView::variantCount() const {
    return computation_ && computation_->evaluated
               ? static_cast<int>(computation_->powertrain.size())
               : 0;
}

void SankeyView::setCurrentVariant(int variant) {
    if (variant < 0 || variant >= variantCount())
        return;
    variantBox_->setCurrentIndex(variant);
    selectVariant(variant);
}

void SankeyView::selectVariant(int variant) {
    variant_ = std::max(0, variant);
    flows_.clear();
    if (variant_ < variantCount())
        flows_ = pt::sankeyFlows(computation_->powertrain[static_cast<std::size_t>(variant_)]);
    hoverBand_ = -1;
    update();
}

QString SankeyView::emptyText() const {
    if (!computation_)
        return tr("Computing…");
    if (!computation_->evaluated)
        return tr("No energy flows: the plan has errors (see the plan check).");
    if (computation_->powertrain.empty())
        return tr("No energy flows: the plan has no powertrain. Add a \"powertrain\" object (or a "
                  "\"compare\" list of variants) to the plan, e.g. {\"supply\": \"load_sensing\", "
                  "\"drive\": \"diesel\"}.");
    if (flows_.empty())
        return tr("No energy flows: this variant moves no energy.");
    return {};
}

// --- naming -----------------------------------------------------------------------------------

QString SankeyView::nodeLabel(const std::string& id, const Computation* computation,
                              const Machine* machine) {
    static const std::pair<std::string_view, const char*> names[] = {
        {"diesel", QT_TR_NOOP("Diesel")},
        {"hvo", QT_TR_NOOP("HVO")},
        {"h2", QT_TR_NOOP("Hydrogen")},
        {"battery", QT_TR_NOOP("Battery")},
        {"grid", QT_TR_NOOP("Grid")},
        {"engine", QT_TR_NOOP("Engine")},
        {"fuel_cell", QT_TR_NOOP("Fuel cell")},
        {"inverter", QT_TR_NOOP("Inverter")},
        {"shaft", QT_TR_NOOP("Shaft")},
        {"bus", QT_TR_NOOP("DC bus")},
        {"pump", QT_TR_NOOP("Pump")},
        {"units", QT_TR_NOOP("EH units")},
        {"traction", QT_TR_NOOP("Traction")},
        {"pto", QT_TR_NOOP("PTO")},
        {"valves", QT_TR_NOOP("Valves")},
        {"work", QT_TR_NOOP("Work")},
        {"aux", QT_TR_NOOP("Auxiliaries")},
        {"load", QT_TR_NOOP("Load (recoverable)")},
        {"loss:engine", QT_TR_NOOP("Engine loss")},
        {"loss:fuel_cell", QT_TR_NOOP("Fuel-cell loss")},
        {"loss:battery", QT_TR_NOOP("Battery loss")},
        {"loss:e_machine", QT_TR_NOOP("E-machine loss")},
        {"loss:inverter", QT_TR_NOOP("Inverter loss")},
        {"loss:pump", QT_TR_NOOP("Pump loss")},
        {"loss:throttling", QT_TR_NOOP("Throttling loss")},
        {"loss:bypass_bleed", QT_TR_NOOP("Bypass and bleed loss")},
        {"loss:fill", QT_TR_NOOP("Fill loss")},
        {"loss:meter_out", QT_TR_NOOP("Meter-out loss")},
        {"loss:actuator_friction", QT_TR_NOOP("Actuator friction")},
        {"loss:transmission", QT_TR_NOOP("Transmission loss")},
        {"loss:brakes", QT_TR_NOOP("Brakes")},
        {"loss:curtailed", QT_TR_NOOP("Curtailed")},
    };
    for (const auto& [key, text] : names)
        if (key == id)
            return tr(text);
    if (id.rfind("loss:", 0) == 0)
        return tr("Loss: %1").arg(toQString(id.substr(5)));
    if (computation)
        if (const ActuatorSummary* a = computation->summary.findActuator(id);
            a && !a->label.empty())
            return machineText("Channel", a->label, machine);
    return toQString(id);
}

QString SankeyView::supplyText(pt::Supply s) {
    switch (s) {
    case pt::Supply::OpenCentre:
        return tr("open centre");
    case pt::Supply::LoadSensing:
        return tr("load sensing");
    case pt::Supply::ElectroHydraulic:
        return tr("electro-hydraulic");
    }
    return {};
}

QString SankeyView::driveText(pt::Drive d) {
    switch (d) {
    case pt::Drive::Diesel:
        return tr("diesel");
    case pt::Drive::Hvo:
        return tr("HVO");
    case pt::Drive::H2Engine:
        return tr("H₂ engine");
    case pt::Drive::DieselElectric:
        return tr("diesel-electric");
    case pt::Drive::Battery:
        return tr("battery");
    case pt::Drive::Grid:
        return tr("grid");
    case pt::Drive::FuelCell:
        return tr("fuel cell");
    }
    return {};
}

QString SankeyView::variantTitle(const pt::VariantResult& v) {
    return tr("%1 — %2, %3")
        .arg(toQString(v.config.id), supplyText(v.config.supply), driveText(v.config.drive));
}

// --- layout and drawing -----------------------------------------------------------------------

QRectF SankeyView::diagramArea() const {
    return QRectF(rect()).adjusted(0, bar_->geometry().bottom() + 1, 0, 0);
}

SankeyView::Painted SankeyView::draw(QPainter* painter, const QRectF& target, int variant,
                                     int hoverBand) const {
    Painted out;
    if (variant < 0)
        variant = variant_;
    if (variant >= variantCount())
        return out;
    const pt::VariantResult& result = computation_->powertrain[static_cast<std::size_t>(variant)];
    const std::vector<pt::Flow> flows = variant == variant_ ? flows_ : pt::sankeyFlows(result);
    if (flows.empty())
        return out;
    const Machine* machine = document_->machine();
    const QPalette pal = palette();
    const QFont labelFont = font();
    QFont titleFont = labelFont;
    titleFont.setBold(true);
    titleFont.setPointSizeF(labelFont.pointSizeF() + 1);
    const QFontMetricsF fm(labelFont);
    const QFontMetricsF tfm(titleFont);

    // Titles, then the diagram; the labels need room on the right.
    const double titleHeight = tfm.height() + fm.height() + 10;
    // Two-line labels: the node's name over its energy.
    double widest = fm.horizontalAdvance(kWh(0.8888 * kJoulesPerKWh));
    std::vector<std::string> ids;
    for (const pt::Flow& f : flows)
        for (const std::string* id : {&f.from, &f.to})
            if (std::find(ids.begin(), ids.end(), *id) == ids.end())
                ids.push_back(*id);
    for (const std::string& id : ids)
        widest = std::max(widest, fm.horizontalAdvance(nodeLabel(id, computation_.get(), machine)));
    SankeyMetrics metrics;
    metrics.labelHeight = 2 * fm.height() + 2;
    metrics.nodeWidth = std::max(10.0, fm.height() * 0.7);
    metrics.rightMargin = widest + 12;
    const QRectF area = target.adjusted(10, titleHeight + 6, -10, -8);
    out.layout = SankeyLayout::compute(flows, area, metrics);
    const SankeyLayout& L = out.layout;
    for (const SankeyNode& n : L.nodes)
        out.labels.push_back(nodeLabel(n.id, computation_.get(), machine) + QLatin1Char('\n') +
                             kWh(n.throughput()));
    out.ok = true;
    if (!painter)
        return out;

    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setRenderHint(QPainter::TextAntialiasing);
    const QColor text = pal.color(QPalette::WindowText);
    painter->setPen(text);
    painter->setFont(titleFont);
    painter->drawText(
        QRectF(target.left() + 10, target.top() + 4, target.width() - 20, tfm.height()),
        Qt::AlignLeft | Qt::AlignVCenter,
        tr("Energy flows per cycle: %1").arg(variantTitle(result)));
    painter->setFont(labelFont);
    painter->drawText(
        QRectF(target.left() + 10, target.top() + 6 + tfm.height(), target.width() - 20,
               fm.height()),
        Qt::AlignLeft | Qt::AlignVCenter,
        tr("Energy carrier %1 per cycle · bands ∝ energy · recovered energy loops back over the "
           "top")
            .arg(kWh(L.carrier)));

    // The colour of the stream: the first carrier's.
    QColor stream = kNeutralColour;
    for (const SankeyNode& n : L.nodes)
        if (n.kind == SankeyNodeKind::Carrier && n.column == 0) {
            stream = carrierColour(n.id);
            break;
        }
    const ActuatorColours actuators(computation_->profile.layout);
    auto nodeColour = [&](const SankeyNode& n) {
        switch (n.kind) {
        case SankeyNodeKind::Carrier:
            return carrierColour(n.id);
        case SankeyNodeKind::Converter:
        case SankeyNodeKind::Aux:
            return kNeutralColour;
        case SankeyNodeKind::Actuator:
            return actuators.colour(n.id, pal);
        case SankeyNodeKind::Work:
            return kWorkColour;
        case SankeyNodeKind::Loss:
            return kLossColour;
        case SankeyNodeKind::Load:
            return kRecoveryColour;
        }
        return kNeutralColour;
    };
    auto bandColour = [&](const SankeyBand& b) {
        const SankeyNode& to = L.nodes[static_cast<std::size_t>(b.to)];
        if (b.loop)
            return kRecoveryColour;
        if (to.kind == SankeyNodeKind::Loss)
            return kLossColour;
        if (to.kind == SankeyNodeKind::Work)
            return kWorkColour;
        return stream;
    };
    painter->setPen(Qt::NoPen);
    for (bool loops : {false, true})
        for (std::size_t i = 0; i < L.bands.size(); ++i) {
            const SankeyBand& b = L.bands[i];
            if (b.loop != loops)
                continue;
            const bool hovered = static_cast<int>(i) == hoverBand;
            painter->setBrush(withAlpha(bandColour(b), hovered ? 0.75 : (loops ? 0.5 : 0.38)));
            painter->drawPath(b.path);
        }
    for (const SankeyNode& n : L.nodes) {
        QRectF r = n.rect;
        if (r.height() < 1) // a sliver stays visible
            r.adjust(0, -(1 - r.height()) / 2, 0, (1 - r.height()) / 2);
        painter->setBrush(nodeColour(n));
        painter->drawRect(r);
    }
    // Labels right of the bars, on a light halo where they cross bands.
    painter->setFont(labelFont);
    QColor halo = pal.color(QPalette::Base);
    halo.setAlphaF(0.78f);
    for (std::size_t i = 0; i < L.nodes.size(); ++i) {
        const SankeyNode& n = L.nodes[i];
        const QString& label = out.labels[i];
        const QStringList lines = label.split(QLatin1Char('\n'));
        double w = 0;
        for (const QString& line : lines)
            w = std::max(w, fm.horizontalAdvance(line));
        const double h = fm.height() * static_cast<double>(lines.size());
        const QRectF box(n.rect.right() + 4, n.rect.center().y() - h / 2, w + 4, h);
        painter->setPen(Qt::NoPen);
        painter->setBrush(halo);
        painter->drawRoundedRect(box, 2, 2);
        painter->setPen(text);
        painter->drawText(box.adjusted(2, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, label);
    }
    painter->restore();
    return out;
}

SankeyLayout SankeyView::currentLayout() const {
    return draw(nullptr, diagramArea(), variant_, -1).layout;
}

QString SankeyView::toolTipAt(QPointF pos) const {
    if (!emptyText().isEmpty())
        return {};
    const SankeyLayout L = currentLayout();
    const Machine* machine = document_->machine();
    auto share = [&](double joules) {
        return L.carrier > 0 ? formatQuantity(100 * joules / L.carrier, QStringLiteral("%"), 3)
                             : tr("–");
    };
    if (const int n = L.nodeAt(pos); n >= 0) {
        const SankeyNode& node = L.nodes[static_cast<std::size_t>(n)];
        return tr("%1: %2 per cycle (%3 of the carrier)")
            .arg(nodeLabel(node.id, computation_.get(), machine), kWh(node.throughput()),
                 share(node.throughput()));
    }
    if (const int b = L.bandAt(pos); b >= 0) {
        const SankeyBand& band = L.bands[static_cast<std::size_t>(b)];
        return tr("%1 → %2: %3 per cycle (%4 of the carrier)")
            .arg(nodeLabel(L.nodes[static_cast<std::size_t>(band.from)].id, computation_.get(),
                           machine),
                 nodeLabel(L.nodes[static_cast<std::size_t>(band.to)].id, computation_.get(),
                           machine),
                 kWh(band.value), share(band.value));
    }
    return {};
}

bool SankeyView::render(QPainter* painter, const QRectF& target, int variant) const {
    if (!emptyText().isEmpty() && variant < 0)
        return false;
    painter->save();
    painter->fillRect(target, palette().color(QPalette::Base));
    const bool ok = draw(painter, target, variant, -1).ok;
    painter->restore();
    return ok;
}

void SankeyView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    const QRectF area = diagramArea();
    p.fillRect(rect(), palette().color(QPalette::Base));
    const QString empty = emptyText();
    if (!empty.isEmpty()) {
        p.setPen(palette().color(QPalette::Disabled, QPalette::WindowText));
        p.drawText(area.adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap, empty);
        return;
    }
    draw(&p, area, variant_, hoverBand_);
}

bool SankeyView::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const QString tip = toolTipAt(help->pos());
        if (tip.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), tip, this);
        return true;
    }
    return QWidget::event(event);
}

void SankeyView::mouseMoveEvent(QMouseEvent* event) {
    QWidget::mouseMoveEvent(event);
    const int band = emptyText().isEmpty() ? currentLayout().bandAt(event->position()) : -1;
    if (band != hoverBand_) {
        hoverBand_ = band;
        update();
    }
}

void SankeyView::leaveEvent(QEvent* event) {
    QWidget::leaveEvent(event);
    if (hoverBand_ >= 0) {
        hoverBand_ = -1;
        update();
    }
}

void SankeyView::contextMenuEvent(QContextMenuEvent* event) {
    QMenu menu(this);
    menu.addAction(export_);
    menu.exec(event->globalPos());
}

// --- export -----------------------------------------------------------------------------------

bool SankeyView::exportImage(const QString& path, QSize size, QString& error) const {
    if (!emptyText().isEmpty()) {
        error = tr("There is no energy-flow diagram to export: the plan has no powertrain.");
        return false;
    }
    size = size.expandedTo(QSize(300, 200));
    const QString suffix = QFileInfo(path).suffix().toLower();
    const QRectF target(QPointF(0, 0), QSizeF(size));
    if (suffix == QStringLiteral("svg")) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size);
        svg.setResolution(96);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setTitle(tr("LPG energy flows — %1").arg(document_->displayName()));
        svg.setDescription(
            tr("Energy flows per cycle: %1")
                .arg(variantTitle(computation_->powertrain[static_cast<std::size_t>(variant_)])));
        QPainter painter;
        if (!painter.begin(&svg)) {
            error = tr("Could not write %1.").arg(path);
            return false;
        }
        render(&painter, target);
        painter.end();
    } else {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(palette().color(QPalette::Base));
        QPainter painter(&image);
        render(&painter, target);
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

void SankeyView::exportInteractively() {
    if (!emptyText().isEmpty()) {
        emit statusMessage(tr("There is no energy-flow diagram to export."));
        return;
    }
    const QString png = tr("PNG image (*.png)");
    const QString svg = tr("SVG drawing (*.svg)");
    QString selected = png;
    const QString dir = preferences::lastDirectory.get();
    const QString name = QStringLiteral("energy-flows.png");
    QString path = QFileDialog::getSaveFileName(
        this, tr("Export Energy Flows"), dir.isEmpty() ? name : dir + QLatin1Char('/') + name,
        png + QStringLiteral(";;") + svg, &selected);
    if (path.isEmpty())
        return;
    const QString wanted = selected == svg ? QStringLiteral("svg") : QStringLiteral("png");
    if (QFileInfo(path).suffix().toLower() != wanted)
        path += QLatin1Char('.') + wanted;
    preferences::lastDirectory.set(QFileInfo(path).absolutePath());
    QString error;
    if (!exportImage(path, preferences::chartExportSize.get(), error)) {
        emit statusMessage(error);
        return;
    }
    emit statusMessage(tr("Exported the energy flows to %1").arg(path));
}

} // namespace lpg::ui
