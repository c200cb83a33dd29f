// The energy-flow diagram: the pure layout (ui/sankeylayout.h) of hand-made flows — columns by
// the longest path from the carrier, the sinks on the right, heights ∝ throughput, slots that
// fill each bar, the recovery and charging flows as loops over the top, nested by span, the
// carrier's net output — and the view (ui/sankeyview.h) of the material handler with an
// LS-diesel and a battery-EH variant: the variant selector, the hover text, the empty state
// and the PNG/SVG export. Expected values are worked out by hand from the flows given; the
// view's carrier is checked against the model's own ledger.

#include "plandocument.h"
#include "sankeylayout.h"
#include "sankeyview.h"
#include "uitestsupport.h"
#include "units.h"

#include "io/library.h"
#include "profile/compute.h"

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace lpg;
using namespace lpg::ui;

namespace {

using test::loadWithPowertrain;

const SankeyNode& nodeOf(const SankeyLayout& L, const char* id) {
    const int i = L.find(id);
    if (i < 0)
        qFatal("no node %s", id);
    return L.nodes[static_cast<std::size_t>(i)];
}

const SankeyBand& bandOf(const SankeyLayout& L, const char* from, const char* to) {
    for (const SankeyBand& b : L.bands)
        if (L.nodes[static_cast<std::size_t>(b.from)].id == from &&
            L.nodes[static_cast<std::size_t>(b.to)].id == to)
            return b;
    qFatal("no band %s → %s", from, to);
}

//! A diesel engine driving one pump and one actuator [J]: 10 in, 2 of work.
std::vector<pt::Flow> chainFlows() {
    return {{"diesel", "engine", 10}, {"engine", "loss:engine", 6}, {"engine", "shaft", 4},
            {"shaft", "aux", 1},      {"shaft", "pump", 3},         {"pump", "loss:pump", 1},
            {"pump", "boom", 2},      {"boom", "work", 2}};
}

//! A battery and EH unit with recovery: the boom feeds 3 back into its unit, the unit 3 into
//! the bus, the bus charges the battery with 3; 2 come back from the load. Every inner node
//! balances; the battery gives 11 and takes 3: the carrier is 8, and 8 + 2 = 6 + 1 + 3.
std::vector<pt::Flow> loopFlows() {
    return {
        {"battery", "bus", 10},    {"bus", "battery", 3}, {"battery", "loss:battery", 1},
        {"bus", "aux", 1},         {"bus", "units", 9},   {"units", "bus", 3},
        {"units", "loss:pump", 1}, {"units", "boom", 8},  {"load", "boom", 2},
        {"boom", "units", 3},      {"boom", "work", 6},   {"boom", "loss:actuator_friction", 1}};
}

const QString kTwoVariants = QStringLiteral(
    R"("compare": [{"id": "ls", "supply": "load_sensing", "drive": "diesel"},
                   {"id": "eh", "supply": "electro_hydraulic", "drive": "battery"}])");

} // namespace

class TestSankey : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void kinds();
    void chainColumnsAndHeights();
    void chainSlots();
    void labelsNeverOverlap();
    void loopsOverTheTop();
    void hitTests();
    void nothingToLayOut();
    void viewOfTwoVariants();
    void emptyState();
    void exportImages();
    void screenshot();
};

void TestSankey::initTestCase() {
    test::isolateSettings();
}

void TestSankey::kinds() {
    QCOMPARE(SankeyLayout::kindOf("diesel"), SankeyNodeKind::Carrier);
    QCOMPARE(SankeyLayout::kindOf("h2"), SankeyNodeKind::Carrier);
    QCOMPARE(SankeyLayout::kindOf("bus"), SankeyNodeKind::Converter);
    QCOMPARE(SankeyLayout::kindOf("valves"), SankeyNodeKind::Converter);
    QCOMPARE(SankeyLayout::kindOf("work"), SankeyNodeKind::Work);
    QCOMPARE(SankeyLayout::kindOf("aux"), SankeyNodeKind::Aux);
    QCOMPARE(SankeyLayout::kindOf("load"), SankeyNodeKind::Load);
    QCOMPARE(SankeyLayout::kindOf("loss:throttling"), SankeyNodeKind::Loss);
    QCOMPARE(SankeyLayout::kindOf("swing"), SankeyNodeKind::Actuator);
}

void TestSankey::chainColumnsAndHeights() {
    const QRectF area(0, 0, 800, 500);
    SankeyMetrics m;
    const SankeyLayout L = SankeyLayout::compute(chainFlows(), area, m);
    QCOMPARE(L.nodes.size(), std::size_t(9));
    QCOMPARE(L.columns, 6);
    // diesel 0, engine 1, shaft 2, pump 3, boom 4, every sink in the last column.
    QCOMPARE(nodeOf(L, "diesel").column, 0);
    QCOMPARE(nodeOf(L, "engine").column, 1);
    QCOMPARE(nodeOf(L, "shaft").column, 2);
    QCOMPARE(nodeOf(L, "pump").column, 3);
    QCOMPARE(nodeOf(L, "boom").column, 4);
    for (const char* sink : {"loss:engine", "aux", "loss:pump", "work"})
        QCOMPARE(nodeOf(L, sink).column, 5);
    for (const SankeyBand& b : L.bands)
        QVERIFY(!b.loop);
    QCOMPARE(L.carrier, 10.0);
    QCOMPARE(L.diagramTop, 0.0); // no loops: nothing above the columns
    // One scale: the tallest column (diesel 10, or the sinks 6 + 1 + 1 + 2 with three gaps)
    // fills the height.
    const double s = L.scale;
    QVERIFY(s > 0);
    QVERIFY(std::abs(s * 10 + 3 * m.gap - 500) < 1e-6 || std::abs(s * 10 - 500) < 1e-6);
    for (const SankeyNode& n : L.nodes)
        QVERIFY(std::abs(n.rect.height() - s * n.throughput()) < 1e-9);
    QCOMPARE(nodeOf(L, "engine").rect.height(), s * 10);
    QCOMPARE(nodeOf(L, "shaft").rect.height(), s * 4);
    // Columns evenly spaced, the last one leaving the right margin for its labels.
    QCOMPARE(nodeOf(L, "diesel").rect.left(), m.leftMargin);
    const double pitch = (800 - m.leftMargin - m.rightMargin - m.nodeWidth) / 5;
    QVERIFY(std::abs(nodeOf(L, "pump").rect.left() - (m.leftMargin + 3 * pitch)) < 1e-9);
    QVERIFY(std::abs(nodeOf(L, "work").rect.right() - (800 - m.rightMargin)) < 1e-9);
    // The sinks: work on top, then fed latest first — the pump's loss (column 3), the
    // auxiliaries (column 2), the engine's loss (column 1) at the bottom.
    QCOMPARE(nodeOf(L, "work").order, 0);
    QCOMPARE(nodeOf(L, "loss:pump").order, 1);
    QCOMPARE(nodeOf(L, "aux").order, 2);
    QCOMPARE(nodeOf(L, "loss:engine").order, 3);
    for (const SankeyNode& n : L.nodes)
        QVERIFY(area.adjusted(-1e-9, -1e-9, 1e-9, 1e-9).contains(n.rect));
}

void TestSankey::chainSlots() {
    const SankeyLayout L = SankeyLayout::compute(chainFlows(), QRectF(0, 0, 800, 500));
    const double s = L.scale;
    // The engine's right edge: the shaft (higher) first, its loss below; widths ∝ energy.
    const SankeyNode& engine = nodeOf(L, "engine");
    const SankeyBand& toShaft = bandOf(L, "engine", "shaft");
    const SankeyBand& toLoss = bandOf(L, "engine", "loss:engine");
    QCOMPARE(toShaft.width, 4 * s);
    QCOMPARE(toLoss.width, 6 * s);
    QCOMPARE(toShaft.y0, engine.rect.top());
    QCOMPARE(toLoss.y0, engine.rect.top() + 4 * s);
    // … and arrive at the top of their targets' left edges.
    QCOMPARE(toShaft.y1, nodeOf(L, "shaft").rect.top());
    QCOMPARE(toLoss.y1, nodeOf(L, "loss:engine").rect.top());
    // A ribbon runs from the source's right edge to the target's left edge.
    const QRectF r = toShaft.path.boundingRect();
    QVERIFY(std::abs(r.left() - engine.rect.right()) < 1e-6);
    QVERIFY(std::abs(r.right() - nodeOf(L, "shaft").rect.left()) < 1e-6);
}

void TestSankey::labelsNeverOverlap() {
    // Too little height for the sinks at scale: every node keeps a label's height.
    SankeyMetrics m;
    m.labelHeight = 20;
    m.gap = 4;
    const SankeyLayout L = SankeyLayout::compute(chainFlows(), QRectF(0, 0, 600, 100), m);
    // The sink column needs at least 4 labels and 3 gaps: 92 px of 100.
    std::vector<const SankeyNode*> sinks;
    for (const SankeyNode& n : L.nodes)
        if (n.column == L.columns - 1)
            sinks.push_back(&n);
    std::sort(sinks.begin(), sinks.end(),
              [](const SankeyNode* a, const SankeyNode* b) { return a->order < b->order; });
    QCOMPARE(sinks.size(), std::size_t(4));
    for (std::size_t i = 1; i < sinks.size(); ++i)
        QVERIFY(sinks[i]->rect.center().y() - sinks[i - 1]->rect.center().y() >= 20 + 4 - 1e-9);
    QVERIFY(sinks.back()->rect.bottom() <= 100 + 1e-9);
    for (const SankeyNode& n : L.nodes)
        QVERIFY(std::abs(n.rect.height() - L.scale * n.throughput()) < 1e-9);
}

void TestSankey::loopsOverTheTop() {
    SankeyMetrics m;
    const SankeyLayout L = SankeyLayout::compute(loopFlows(), QRectF(0, 0, 900, 600), m);
    // The carrier: the battery gives 10 + 1 and takes 3 back.
    QCOMPARE(L.carrier, 8.0);
    QCOMPARE(L.columns, 5);
    QCOMPARE(nodeOf(L, "battery").column, 0);
    QCOMPARE(nodeOf(L, "bus").column, 1);
    QCOMPARE(nodeOf(L, "units").column, 2);
    QCOMPARE(nodeOf(L, "boom").column, 3);
    for (const char* sink :
         {"loss:battery", "aux", "loss:pump", "work", "loss:actuator_friction", "load"})
        QCOMPARE(nodeOf(L, sink).column, 4);
    // "load" on top of the sinks, then work.
    QCOMPARE(nodeOf(L, "load").order, 0);
    QCOMPARE(nodeOf(L, "work").order, 1);
    // The flows against the stream are loops; the rest are ribbons.
    const std::pair<const char*, const char*> loops[] = {
        {"bus", "battery"}, {"units", "bus"}, {"boom", "units"}, {"load", "boom"}};
    int loopCount = 0;
    for (const SankeyBand& b : L.bands)
        loopCount += b.loop ? 1 : 0;
    QCOMPARE(loopCount, 4);
    for (const auto& [from, to] : loops)
        QVERIFY(bandOf(L, from, to).loop);
    // The loops run above the columns: 3 + 3 + 3 + 2 at scale and five gaps of room.
    QVERIFY(std::abs(L.diagramTop - (L.scale * 11 + 5 * m.loopGap)) < 1e-9);
    for (const SankeyNode& n : L.nodes)
        QVERIFY(n.rect.top() >= L.diagramTop - 1e-9);
    for (const auto& [from, to] : loops) {
        const SankeyBand& b = bandOf(L, from, to);
        QVERIFY(b.path.boundingRect().top() < L.diagramTop - m.loopGap + 1e-6);
        QVERIFY(b.path.boundingRect().top() >= -1e-6);
        // Inside the area: the charging loop's leg left of the battery too.
        QVERIFY(b.path.boundingRect().left() >= -1e-6);
        QVERIFY(b.path.boundingRect().right() <= 900 + 1e-6);
    }
    QVERIFY(nodeOf(L, "battery").rect.left() > m.leftMargin); // room for that leg
    // Nested by span: load → boom spans one column gap less a bar; it is innermost (lowest).
    const double loadTop = bandOf(L, "load", "boom").path.boundingRect().top();
    for (const auto& [from, to] : {loops[0], loops[1], loops[2]})
        QVERIFY(bandOf(L, from, to).path.boundingRect().top() < loadTop);
    // Slots: the loops at the top of their sides. The boom's left edge: the load's 2 first,
    // then the 8 from its unit; its right edge: the 3 back to the unit first.
    const SankeyNode& boom = nodeOf(L, "boom");
    QCOMPARE(bandOf(L, "load", "boom").y1, boom.rect.top());
    QCOMPARE(bandOf(L, "units", "boom").y1, boom.rect.top() + 2 * L.scale);
    QCOMPARE(bandOf(L, "boom", "units").y0, boom.rect.top());
    QCOMPARE(bandOf(L, "boom", "work").y0, boom.rect.top() + 3 * L.scale);
    // The battery: charged from the bus on its left, its output on the right.
    const SankeyNode& battery = nodeOf(L, "battery");
    QCOMPARE(battery.in, 3.0);
    QCOMPARE(battery.out, 11.0);
    QCOMPARE(bandOf(L, "bus", "battery").y1, battery.rect.top());
    QCOMPARE(bandOf(L, "battery", "bus").y0, battery.rect.top());
    // The load's loop leaves its left edge, the others their sources' right edges.
    const QRectF loadLoop = bandOf(L, "load", "boom").path.boundingRect();
    QVERIFY(loadLoop.right() <= nodeOf(L, "load").rect.left() + 1e-6);
    const QRectF boomLoop = bandOf(L, "boom", "units").path.boundingRect();
    QVERIFY(boomLoop.right() > boom.rect.right());
    QVERIFY(boomLoop.left() < nodeOf(L, "units").rect.left());
}

void TestSankey::hitTests() {
    const SankeyLayout L = SankeyLayout::compute(loopFlows(), QRectF(0, 0, 900, 600));
    const SankeyNode& bus = nodeOf(L, "bus");
    QCOMPARE(L.nodeAt(bus.rect.center()), L.find("bus"));
    QCOMPARE(L.nodeAt(QPointF(-50, -50)), -1);
    // The middle of the ribbon boom → work.
    const SankeyBand& work = bandOf(L, "boom", "work");
    const double x = (nodeOf(L, "boom").rect.right() + nodeOf(L, "work").rect.left()) / 2;
    const QPointF mid(x, (work.y0 + work.y1) / 2 + work.width / 2);
    const int hit = L.bandAt(mid);
    QVERIFY(hit >= 0);
    QCOMPARE(L.nodes[static_cast<std::size_t>(L.bands[static_cast<std::size_t>(hit)].to)].id,
             std::string("work"));
    // The top of the outermost loop.
    const SankeyBand* outer = nullptr;
    for (const SankeyBand& b : L.bands)
        if (b.loop && (!outer || b.path.boundingRect().top() < outer->path.boundingRect().top()))
            outer = &b;
    QVERIFY(outer);
    const QRectF o = outer->path.boundingRect();
    const int top = L.bandAt(QPointF(o.center().x(), o.top() + outer->width / 2));
    QVERIFY(top >= 0);
    QVERIFY(L.bands[static_cast<std::size_t>(top)].loop);
}

void TestSankey::nothingToLayOut() {
    const SankeyLayout empty = SankeyLayout::compute({}, QRectF(0, 0, 400, 300));
    QVERIFY(empty.nodes.empty());
    QCOMPARE(empty.carrier, 0.0);
    // Zero and negative flows are left out.
    const SankeyLayout zero = SankeyLayout::compute(
        {{"diesel", "engine", 0}, {"engine", "work", -1}}, QRectF(0, 0, 400, 300));
    QVERIFY(zero.nodes.empty());
}

void TestSankey::viewOfTwoVariants() {
    PlanDocument doc(test::presets());
    QVERIFY(loadWithPowertrain(doc, kTwoVariants));
    SankeyView view(&doc);
    view.resize(1100, 650);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCOMPARE(view.variantCount(), 2);
    QVERIFY(view.variantBox()->isVisibleTo(&view));
    QCOMPARE(view.variantBox()->count(), 2);
    QVERIFY(view.variantBox()->itemText(0).startsWith(QStringLiteral("ls")));
    QVERIFY(view.emptyText().isEmpty());
    QVERIFY(!view.flows().empty());

    // The carrier of the diagram is the model's ledger, per cycle.
    const pt::VariantResult& ls = doc.computation()->powertrain[0];
    const double carrier = ls.ledger.carrier / ls.cycles;
    SankeyLayout L = view.currentLayout();
    QVERIFY(std::abs(L.carrier - carrier) <= 1e-9 * carrier);
    QCOMPARE(L.nodes[static_cast<std::size_t>(L.find("diesel"))].column, 0);
    QCOMPARE(SankeyView::nodeLabel("engine", nullptr, nullptr), QStringLiteral("Engine"));
    QCOMPARE(SankeyView::nodeLabel("boom", doc.computation().get(), doc.machine()),
             QStringLiteral("Boom"));

    // Hover: the band engine → shaft, in kWh per cycle and as a share of the carrier.
    const SankeyBand& shaft = bandOf(L, "engine", "shaft");
    const double x = (nodeOf(L, "engine").rect.right() + nodeOf(L, "shaft").rect.left()) / 2;
    const QString tip = view.toolTipAt(QPointF(x, (shaft.y0 + shaft.y1) / 2 + shaft.width / 2));
    const QString expected =
        QStringLiteral("Engine → Shaft: %1 per cycle (%2 of the carrier)")
            .arg(formatQuantity(shaft.value / 3.6e6, QStringLiteral("kWh"), 3),
                 formatQuantity(100 * shaft.value / carrier, QStringLiteral("%"), 3));
    QCOMPARE(tip, expected);
    const QString nodeTip = view.toolTipAt(nodeOf(L, "diesel").rect.center());
    QVERIFY2(nodeTip.startsWith(QStringLiteral("Diesel: ")), qPrintable(nodeTip));
    QVERIFY(nodeTip.contains(QStringLiteral("(100% of the carrier)")));
    QVERIFY(view.toolTipAt(QPointF(2, view.height() - 2)).isEmpty());

    // The battery-EH variant: recovery loops back to the units and the bus charges the pack.
    view.setCurrentVariant(1);
    QCOMPARE(view.currentVariant(), 1);
    L = view.currentLayout();
    QVERIFY(L.find("battery") >= 0);
    QCOMPARE(nodeOf(L, "battery").column, 0);
    QVERIFY(bandOf(L, "load", "boom").loop);
    QVERIFY(bandOf(L, "boom", "units").loop);
    const pt::VariantResult& eh = doc.computation()->powertrain[1];
    QVERIFY(std::abs(L.carrier - eh.ledger.carrier / eh.cycles) <= 1e-9 * L.carrier);
}

void TestSankey::emptyState() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    SankeyView view(&doc);
    view.resize(600, 400);
    QCOMPARE(view.variantCount(), 0);
    QVERIFY(view.flows().empty());
    QVERIFY(!view.variantBox()->isVisibleTo(&view));
    QVERIFY(view.emptyText().contains(QStringLiteral("no powertrain")));
    QVERIFY(!view.exportAction()->isEnabled());
    QString error;
    QTemporaryDir dir;
    QVERIFY(!view.exportImage(dir.filePath(QStringLiteral("x.png")), QSize(600, 400), error));
    QVERIFY(error.contains(QStringLiteral("no powertrain")));
    QVERIFY(view.toolTipAt(QPointF(300, 200)).isEmpty());
}

void TestSankey::exportImages() {
    PlanDocument doc(test::presets());
    QVERIFY(loadWithPowertrain(doc, kTwoVariants));
    SankeyView view(&doc);
    view.resize(900, 600);
    QTemporaryDir dir;
    QString error;
    const QString png = dir.filePath(QStringLiteral("flows.png"));
    QVERIFY2(view.exportImage(png, QSize(1200, 700), error), qPrintable(error));
    const QImage image(png);
    QCOMPARE(image.size(), QSize(1200, 700));
    // Drawn on the base colour, with the carrier's, the losses' and work's colours in it.
    int coloured = 0;
    for (int y = 0; y < image.height(); y += 7)
        for (int x = 0; x < image.width(); x += 7)
            coloured += image.pixelColor(x, y).saturation() > 60 ? 1 : 0;
    QVERIFY(coloured > 200);
    const QString svg = dir.filePath(QStringLiteral("flows.svg"));
    QVERIFY2(view.exportImage(svg, QSize(1200, 700), error), qPrintable(error));
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    QVERIFY(text.contains(QStringLiteral("<svg")));
    QVERIFY(text.contains(QStringLiteral("Engine")));
    QVERIFY(text.contains(QStringLiteral("Throttling loss")));
    QVERIFY(text.contains(QStringLiteral("kWh")));
}

void TestSankey::screenshot() {
    // docs/screenshots/sankey.png: both variants of the material handler, one above the other.
    PlanDocument doc(test::presets());
    QVERIFY(loadWithPowertrain(doc, kTwoVariants));
    SankeyView view(&doc);
    view.resize(1100, 520);
    QImage image(QSize(1100, 1040), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter p(&image);
    QVERIFY(view.render(&p, QRectF(0, 0, 1100, 520), 0));
    QVERIFY(view.render(&p, QRectF(0, 520, 1100, 520), 1));
    p.end();
    const QString dir = QStringLiteral(LPG_BINARY_DIR "/screenshots");
    QDir().mkpath(dir);
    QVERIFY(image.save(dir + QStringLiteral("/sankey.png")));
    // The view as a dock shows it: the selector above the battery-EH diagram, a band hovered.
    view.resize(900, 420);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setCurrentVariant(1);
    const SankeyLayout L = view.currentLayout();
    const SankeyBand& b = bandOf(L, "units", "boom");
    QTest::mouseMove(&view, QPoint(static_cast<int>(nodeOf(L, "units").rect.right() + 20),
                                   static_cast<int>(b.y0 + b.width / 2)));
    QTest::qWait(20);
    QVERIFY(view.grab().save(dir + QStringLiteral("/sankey-view.png")));
}

QTEST_MAIN(TestSankey)
#include "test_sankey.moc"
