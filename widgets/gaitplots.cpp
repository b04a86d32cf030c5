#include "gaitplots.h"

#include "gaitcurves.h"
#include "plaintext.h"
#include "plotrange.h"
#include "plotrefresh.h"
#include "plotstyle.h"

#include "qcustomplotinclude.h"

#include <QHBoxLayout>
#include <QScrollArea>
#include <QStackedLayout>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs {

namespace {
using Panel = GaitPlots::Panel;
using Series = GaitPlots::Series;

constexpr int kClickSlopPx = 4;  // a press and release closer than this is a click, not a drag

struct PanelInfo {
    const char* button;
    const char* label;  // the value axis
};
constexpr PanelInfo kPanels[GaitPlots::kPanelCount] = {
    {"Hip", "hip (°)"},    {"Knee", "knee (°)"},       {"Ankle", "ankle (°)"},     {"COM", "COM x (mm)"},
    {"ZMP", "ZMP x (mm)"}, {"Torque", "torque (N·m)"}, {"Margins", "margin (mm)"},
};

// Which panel each series lives in.
Panel panelOf(Series s)
{
    switch (s) {
    case Series::LeftHip:
    case Series::RightHip:
    case Series::HipMin:
    case Series::HipMax: return Panel::Hip;
    case Series::LeftKnee:
    case Series::RightKnee:
    case Series::KneeMin:
    case Series::KneeMax: return Panel::Knee;
    case Series::LeftAnkle:
    case Series::RightAnkle:
    case Series::AnkleMin:
    case Series::AnkleMax: return Panel::Ankle;
    case Series::ComRef:
    case Series::Com: return Panel::Com;
    case Series::ZmpRef:
    case Series::Zmp:
    case Series::SupportMin:
    case Series::SupportMax: return Panel::Zmp;
    case Series::AnkleTorque: return Panel::Torque;
    case Series::ComMargin:
    case Series::ZmpMargin: return Panel::Margins;
    }
    return Panel::Hip;
}

}  // namespace

GaitPlots::GaitPlots(QWidget* parent)
    : QWidget(parent)
    , m_plot(new QCustomPlot)
    , m_emptyLabel(plainLabel())  // it quotes the walk's errors, and they quote names
{
    m_refresh = new PlotRefresh(this, m_plot, [this] { applyColours(); });  // before anything asks to replot
    m_visible.fill(true);
    auto* plotPage = new QWidget;
    auto* pageLayout = new QVBoxLayout(plotPage);
    pageLayout->setContentsMargins(0, 0, 0, 0);
    pageLayout->setSpacing(0);
    pageLayout->addLayout(buildButtonBar());
    m_scroll = new QScrollArea;  // the panels keep their height and scroll when the dock is short
    m_scroll->setWidgetResizable(true);
    m_scroll->setFrameShape(QFrame::NoFrame);
    m_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_scroll->setWidget(m_plot);
    pageLayout->addWidget(m_scroll, 1);

    m_emptyLabel->setAlignment(Qt::AlignCenter);
    m_emptyLabel->setWordWrap(true);
    m_emptyLabel->setMargin(24);
    m_stack = new QStackedLayout(this);
    m_stack->addWidget(plotPage);
    m_stack->addWidget(m_emptyLabel);
    setMinimumSize(320, 160);

    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);  // each panel: horizontal only (buildPanels)
    m_plot->setNoAntialiasingOnDrag(true);
    // Wide antialiased polylines are slow in Qt's raster engine: a replot of the default walk at 1000x900 took
    // about 20 ms on the 2-core build machine, 4 ms with this hint (segments drawn apart; at 2 px the joins look
    // the same).
    m_plot->setPlottingHint(QCP::phFastPolylines, true);
    buildPanels();

    connectClicks();
    applyColours();
    clear();
}

void GaitPlots::buildPanels()
{
    QCPLayoutGrid* grid = m_plot->plotLayout();
    grid->clear();  // the default axis rect goes (and with it the default legend)
    auto* margins = new QCPMarginGroup(m_plot);
    for (int i = 0; i < kPanelCount; ++i) {
        auto* rect = new QCPAxisRect(m_plot, true);
        rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
        rect->setRangeDrag(Qt::Horizontal);
        rect->setRangeZoom(Qt::Horizontal);
        rect->setSizeConstraintRect(QCPLayoutElement::scrInnerRect);
        rect->setMinimumSize(0, kMinPanelHeight);
        QCPAxis* x = rect->axis(QCPAxis::atBottom);
        QCPAxis* y = rect->axis(QCPAxis::atLeft);
        // The panel's name and unit as a title inside it (below), not as the value axis' label: a rotated label is
        // longer than a short panel is high, and neighbouring panels' labels then overlap.
        y->ticker()->setTickCount(3);
        x->ticker()->setTickCount(8);
        QCPAxis* marks = rect->axis(QCPAxis::atRight);  // hidden: 0..1 for the red shading
        marks->setVisible(false);
        marks->grid()->setVisible(false);
        marks->setRange(0.0, 1.0);
        connect(x, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
                [this](const QCPRange& r) { onXRangeChanged(r.lower, r.upper); });
        m_rects[size_t(i)] = rect;
        grid->addElement(i + 1, 0, rect);  // in the layout before any item is made (items look for an axis rect)

        // Drawn first, so that it lies under every curve.
        QCPGraph* problems = m_plot->addGraph(x, marks);
        problems->setName(tr("not converged or unstable"));
        problems->setLineStyle(QCPGraph::lsStepCenter);
        m_problemGraphs[size_t(i)] = problems;
    }
    for (int s = 0; s < kSeriesCount; ++s) {
        QCPAxisRect* rect = m_rects[size_t(panelOf(Series(s)))];
        QCPGraph* g = m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setName(tr(curveName(Series(s))));
        m_series[size_t(s)] = g;
    }
    // The support polygon: its lower edge filled up to its upper edge.
    graph(Series::SupportMin)->setChannelFillGraph(graph(Series::SupportMax));
    // References drawn over the achieved curves (which mostly hide them: they agree within the IK tolerance).
    m_plot->addLayer(QStringLiteral("references"), m_plot->layer(QStringLiteral("main")), QCustomPlot::limAbove);
    graph(Series::ComRef)->setLayer(QStringLiteral("references"));
    graph(Series::ZmpRef)->setLayer(QStringLiteral("references"));
    // Beyond each joint limit, a shaded zone (on the background layer: under the grid and the curves).
    for (int k = 0; k < 6; ++k) {
        QCPAxisRect* rect = m_rects[size_t(panelOf(Series(int(Series::HipMin) + k)))];
        auto* shade = new QCPItemRect(m_plot);
        shade->setLayer(QStringLiteral("background"));
        shade->setClipAxisRect(rect);
        for (QCPItemPosition* p : {shade->topLeft, shade->bottomRight})
            p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        shade->setPen(Qt::NoPen);
        m_shades[size_t(k)] = shade;
    }
    addCursorsAndTitles();
    buildLegend();
    relayout();
}

QHBoxLayout* GaitPlots::buildButtonBar()
{
    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(4, 2, 4, 2);
    bar->setSpacing(2);
    for (int i = 0; i < kPanelCount; ++i) {
        auto* b = new QToolButton;
        b->setText(tr(kPanels[i].button));
        b->setToolTip(tr("Show or hide the %1 panel").arg(tr(kPanels[i].button)));
        b->setCheckable(true);
        b->setChecked(true);
        b->setAutoRaise(true);
        connect(b, &QToolButton::toggled, this, [this, i](bool on) { setPanelVisible(Panel(i), on); });
        bar->addWidget(b);
        m_buttons[size_t(i)] = b;
    }
    bar->addStretch(1);
    return bar;
}

void GaitPlots::connectClicks()
{
    // Clicks: QCustomPlot's own hit test gives a click within ~8 px of an axis to the axis, not to the data, so
    // the frame is found from the pointer's x alone, anywhere over a panel or its axes.
    connect(m_plot, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) {
        m_pressed = e->button() == Qt::LeftButton;
        m_pressPos = e->pos();
    });
    connect(m_plot, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* e) {
        if (!m_pressed || e->button() != Qt::LeftButton || isEmpty())
            return;
        m_pressed = false;
        if ((e->pos() - m_pressPos).manhattanLength() > kClickSlopPx)
            return;  // a drag (pan), not a click
        for (int i = 0; i < kPanelCount; ++i) {
            QCPAxisRect* r = m_rects[size_t(i)];
            if (!m_visible[size_t(i)] || !r->outerRect().contains(e->pos()))
                continue;
            // The time axis spans pixels left() to left() + width() (one past right()); a pixel of slack each side.
            if (e->pos().x() < r->left() - 1 || e->pos().x() > r->left() + r->width() + 1)
                return;  // over the value axis' labels: no time there
            const int frame = frameAt(r->axis(QCPAxis::atBottom)->pixelToCoord(e->pos().x()));
            setCurrentFrame(frame);
            Q_EMIT frameClicked(frame);
            return;
        }
    });
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) {
        if (!isEmpty())
            onXRangeChanged(m_times.front(), m_times.back());
    });
}

void GaitPlots::addCursorsAndTitles()
{
    // Each panel's frame cursor and its title, on the overlay layer.
    for (int i = 0; i < kPanelCount; ++i) {
        auto* c = new QCPItemStraightLine(m_plot);
        c->setLayer(QStringLiteral("overlay"));
        c->setClipAxisRect(m_rects[size_t(i)]);
        for (QCPItemPosition* p : {c->point1, c->point2})
            p->setAxes(m_rects[size_t(i)]->axis(QCPAxis::atBottom), m_rects[size_t(i)]->axis(QCPAxis::atLeft));
        m_cursors[size_t(i)] = c;
        auto* title = new QCPItemText(m_plot);
        title->setLayer(QStringLiteral("overlay"));
        title->setClipAxisRect(m_rects[size_t(i)]);
        title->position->setType(QCPItemPosition::ptAxisRectRatio);
        title->position->setAxisRect(m_rects[size_t(i)]);
        title->position->setCoords(0.0, 0.0);
        title->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
        title->setPadding(QMargins(4, 1, 4, 1));
        title->setText(tr(kPanels[i].label));
        m_titles[size_t(i)] = title;
    }
}

void GaitPlots::buildLegend()
{
    // One legend above the panels: the colours mean the same in every panel. Its entries are data-less proxies.
    QCPLayoutGrid* grid = m_plot->plotLayout();
    auto* legend = new QCPLegend;
    m_legend = legend;
    grid->addElement(0, 0, legend);
    legend->setLayer(QStringLiteral("legend"));
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setMargins(QMargins(6, 2, 6, 2));
    legend->setRowSpacing(0);
    legend->setColumnSpacing(12);
    QCPAxisRect* first = m_rects[0];
    const char* const entries[] = {"left leg",
                                   "right leg",
                                   "reference",
                                   "COM",
                                   "ZMP",
                                   "outside joint range",
                                   "support polygon",
                                   "stance ankle torque",
                                   "not converged / unstable"};
    for (const char* name : entries) {
        QCPGraph* proxy = m_plot->addGraph(first->axis(QCPAxis::atBottom), first->axis(QCPAxis::atLeft));
        proxy->setName(tr(name));
        proxy->removeFromLegend();
        legend->addItem(new QCPPlottableLegendItem(legend, proxy));
        m_legendProxies.push_back(proxy);
    }
}

void GaitPlots::relayout()
{
    QCPLayoutGrid* grid = m_plot->plotLayout();
    for (QCPAxisRect* r : m_rects)
        if (r->layout() == grid)
            grid->take(r);
    grid->simplify();
    int row = 1, last = -1;
    for (int i = 0; i < kPanelCount; ++i) {
        QCPAxisRect* r = m_rects[size_t(i)];
        r->setVisible(m_visible[size_t(i)]);
        m_cursors[size_t(i)]->setVisible(m_visible[size_t(i)] && !isEmpty());
        m_titles[size_t(i)]->setVisible(m_visible[size_t(i)]);
        if (m_visible[size_t(i)]) {
            grid->addElement(row++, 0, r);
            last = i;
        }
    }
    grid->setRowStretchFactor(0, 0.001);  // the legend takes only the height it needs
    // Room for every visible panel at its least height, the gaps between them, the legend and the time axis.
    const int shown = int(std::count(m_visible.begin(), m_visible.end(), true));
    m_plot->setMinimumHeight(shown * (kMinPanelHeight + 12) + 110);
    for (int i = 0; i < kPanelCount; ++i) {
        QCPAxis* x = m_rects[size_t(i)]->axis(QCPAxis::atBottom);
        x->setTickLabels(i == last);  // one time axis, under the lowest panel
        x->setLabel(i == last ? tr("time (s)") : QString());
        // Panels above the lowest need no room for labels under them: a small fixed gap instead.
        QCPAxisRect* r = m_rects[size_t(i)];
        r->setAutoMargins(i == last ? QCP::msLeft | QCP::msRight | QCP::msBottom : QCP::msLeft | QCP::msRight);
        r->setMargins(QMargins(0, 6, 0, i == last ? 0 : 6));
    }
    scheduleReplot();
}

void GaitPlots::setPanelVisible(Panel panel, bool visible)
{
    const size_t p = size_t(panel);
    if (visible == m_visible[p])
        return;
    if (!visible && std::count(m_visible.begin(), m_visible.end(), true) == 1) {
        const QSignalBlocker block(m_buttons[p]);
        m_buttons[p]->setChecked(true);  // one panel always stays
        return;
    }
    m_visible[p] = visible;
    {
        const QSignalBlocker block(m_buttons[p]);
        m_buttons[p]->setChecked(visible);
    }
    relayout();
}

void GaitPlots::clear()
{
    showEmpty(tr("No walk yet. Generate one to see its joint angles, COM, ZMP, ankle torque "
                 "and stability margins over time."));
}

void GaitPlots::showEmpty(const QString& message)
{
    m_times.clear();
    m_problems.clear();
    m_current = -1;
    m_cursorTime = 0.0;
    for (QCPGraph* g : m_series)
        g->data()->clear();
    for (QCPGraph* g : m_problemGraphs)
        g->data()->clear();
    for (QCPItemStraightLine* c : m_cursors)
        c->setVisible(false);
    m_emptyLabel->setText(message);
    m_stack->setCurrentIndex(1);
}

QString GaitPlots::emptyMessage() const { return isEmpty() ? m_emptyLabel->text() : QString(); }

void GaitPlots::setGait(const Gait& gait)
{
    const std::vector<GaitFrame>& frames = gait.frames;
    if (gait.cancelled) {
        const int n = int(frames.size());
        showEmpty(tr("The walk was cancelled after %1 %2: nothing to plot. Generate it again to see it.")
                      .arg(n)
                      .arg(n == 1 ? tr("frame") : tr("frames")));
        return;
    }
    if (frames.empty()) {
        clear();
        return;
    }
    const int n = int(frames.size());
    const bool sameSpan =
        !m_times.empty() && m_times.front() == frames.front().time && m_times.back() == frames.back().time;
    const QCPRange oldX = m_rects[0]->axis(QCPAxis::atBottom)->range();

    const GaitCurves curves = gaitCurves(gait);
    const QVector<double>& keys = curves.keys;
    m_times.assign(keys.begin(), keys.end());
    m_sorted = curves.sorted;
    m_problems = curves.problemFrames;
    const auto& v = curves.values;
    const bool biped = curves.biped;
    for (int s = 0; s < kSeriesCount; ++s) {
        const bool limit = isLimitCurve(Series(s));
        m_series[size_t(s)]->setData(limit ? curves.ends : keys, v[size_t(s)], /*alreadySorted=*/limit || m_sorted);
    }
    for (QCPGraph* g : m_problemGraphs)
        g->setData(keys, curves.problems, m_sorted);

    // Value ranges: joints over their whole range (how near the limits), the rest over the data.
    const auto setRange = [&](Panel p, const QCPRange& r) { m_rects[size_t(p)]->axis(QCPAxis::atLeft)->setRange(r); };
    const auto& d = v;
    setRange(Panel::Hip, paddedRange({&d[0], &d[3], &d[6], &d[7]}, {}, 0.12));  // room for the zones beyond
    setRange(Panel::Knee, paddedRange({&d[1], &d[4], &d[8], &d[9]}, {}, 0.12));
    setRange(Panel::Ankle, paddedRange({&d[2], &d[5], &d[10], &d[11]}, {}, 0.12));
    setRange(Panel::Com, paddedRange({&d[size_t(Series::ComRef)], &d[size_t(Series::Com)]}));
    setRange(Panel::Zmp, paddedRange({&d[size_t(Series::ZmpRef)], &d[size_t(Series::Zmp)],
                                      &d[size_t(Series::SupportMin)], &d[size_t(Series::SupportMax)]}));
    setRange(Panel::Torque, paddedRange({&d[size_t(Series::AnkleTorque)]}, {0.0}));
    setRange(Panel::Margins, paddedRange({&d[size_t(Series::ComMargin)], &d[size_t(Series::ZmpMargin)]}, {0.0}));

    // The zones beyond the limits: from the limit outward, past what can come into view (the value axes do not
    // zoom; the time axis goes at most one walk's span beyond either end).
    const double t0 = std::min(keys.front(), keys.back()), t1 = std::max(keys.front(), keys.back());
    const double span = std::max(t1 - t0, 1.0);
    for (int k = 0; k < 6; ++k) {
        const Series limitSeries = Series(int(Series::HipMin) + k);
        const double limit = v[size_t(limitSeries)][0];
        const QCPRange y = m_rects[size_t(panelOf(limitSeries))]->axis(QCPAxis::atLeft)->range();
        const bool lower = k % 2 == 0;
        QCPItemRect* shade = m_shades[size_t(k)];
        shade->topLeft->setCoords(t0 - 2 * span, lower ? limit : y.upper + y.size());
        shade->bottomRight->setCoords(t1 + 2 * span, lower ? y.lower - y.size() : limit);
        shade->setVisible(biped && std::isfinite(limit));
    }

    m_stack->setCurrentIndex(0);
    if (sameSpan)
        onXRangeChanged(oldX.lower, oldX.upper);  // a regeneration keeps the zoom
    else
        onXRangeChanged(m_times.front(), m_times.back());
    if (m_current < 0)
        setCurrentFrame(0);
    else
        setCurrentFrame(std::min(m_current, n - 1));
    relayout();
}

int GaitPlots::frameAt(double seconds) const
{
    if (m_times.empty())
        return -1;
    if (!m_sorted) {  // an import out of time order: the nearest by a full scan
        const auto nearest = std::min_element(m_times.begin(), m_times.end(), [seconds](double a, double b) {
            return std::abs(a - seconds) < std::abs(b - seconds);
        });
        return int(nearest - m_times.begin());
    }
    const auto it = std::lower_bound(m_times.begin(), m_times.end(), seconds);
    if (it == m_times.begin())
        return 0;
    if (it == m_times.end())
        return int(m_times.size()) - 1;
    const int hi = int(it - m_times.begin());
    return (m_times[size_t(hi)] - seconds) < (seconds - m_times[size_t(hi) - 1]) ? hi : hi - 1;
}

void GaitPlots::setCurrentTime(double seconds)
{
    if (isEmpty() || !std::isfinite(seconds))
        return;
    m_cursorTime = std::clamp(seconds, m_times.front(), m_times.back());
    m_current = frameAt(m_cursorTime);
    updateCursor();
}

void GaitPlots::setCurrentFrame(int frame)
{
    if (isEmpty())
        return;
    m_current = std::clamp(frame, 0, frameCount() - 1);
    m_cursorTime = m_times[size_t(m_current)];
    updateCursor();
}

void GaitPlots::updateCursor()
{
    for (int i = 0; i < kPanelCount; ++i) {
        QCPItemStraightLine* c = m_cursors[size_t(i)];
        c->point1->setCoords(m_cursorTime, 0.0);
        c->point2->setCoords(m_cursorTime, 1.0);
        c->setVisible(m_visible[size_t(i)] && !isEmpty());
    }
    scheduleReplot();
}

void GaitPlots::onXRangeChanged(double lower, double upper)
{
    if (m_syncingRange)
        return;
    m_syncingRange = true;
    QCPRange r(lower, upper);
    if (!m_times.empty()) {
        // Keep the walk in view: no further out than its own span beyond either end, no closer than two frames.
        const double t0 = m_times.front(), t1 = m_times.back();
        const double span = std::max(t1 - t0, 1e-3);
        const double minSpan = m_times.size() > 1 ? 2.0 * span / double(m_times.size() - 1) : 1e-3;
        if (r.size() < minSpan)
            r = QCPRange(r.center() - minSpan / 2, r.center() + minSpan / 2);
        if (r.size() > 3.0 * span)
            r = QCPRange(t0 - span, t1 + span);
        if (r.lower < t0 - span)
            r += (t0 - span) - r.lower;
        if (r.upper > t1 + span)
            r -= r.upper - (t1 + span);
    }
    for (QCPAxisRect* rect : m_rects)
        rect->axis(QCPAxis::atBottom)->setRange(r);
    m_syncingRange = false;
    scheduleReplot();
}

void GaitPlots::applyColours()
{
    const QPalette& pal = palette();
    plotstyle::applyPalette(*m_plot, pal);
    const QColor fg = plotstyle::foreground(pal);
    const QColor ref = plotstyle::reference(pal);
    const auto set = [&](Series s, const QPen& pen) { graph(s)->setPen(pen); };
    for (Series s : {Series::LeftHip, Series::LeftKnee, Series::LeftAnkle})
        set(s, QPen(plotstyle::kLeft, 2));
    for (Series s : {Series::RightHip, Series::RightKnee, Series::RightAnkle})
        set(s, QPen(plotstyle::kRight, 2));
    const QColor bandFill = plotstyle::tint(fg, pal, 34);
    const QPen bandEdge(plotstyle::mix(fg, plotstyle::background(pal), 0.45), 1, Qt::DashLine);
    for (Series s :
         {Series::HipMin, Series::HipMax, Series::KneeMin, Series::KneeMax, Series::AnkleMin, Series::AnkleMax})
        set(s, bandEdge);
    for (QCPItemRect* shade : m_shades)
        shade->setBrush(bandFill);
    // Thin and open dashes: over an achieved curve it agrees with, the achieved colour still shows.
    QPen refPen(ref, 1.2, Qt::CustomDashLine);
    refPen.setDashPattern({4.0, 4.0});
    set(Series::ComRef, refPen);
    set(Series::ZmpRef, refPen);
    set(Series::Com, QPen(plotstyle::kCom, 2));
    set(Series::Zmp, QPen(plotstyle::kZmp, 2));
    const QColor support = plotstyle::tint(plotstyle::kSupport, pal, 45);
    set(Series::SupportMin, QPen(plotstyle::kSupport, 1));
    set(Series::SupportMax, QPen(plotstyle::kSupport, 1));
    graph(Series::SupportMin)->setBrush(support);
    set(Series::AnkleTorque, QPen(plotstyle::kTorque, 2));
    set(Series::ComMargin, QPen(plotstyle::kCom, 2));
    set(Series::ZmpMargin, QPen(plotstyle::kZmp, 1.5));
    const QColor problem = plotstyle::tint(plotstyle::kProblem, pal, 60);
    for (QCPGraph* g : m_problemGraphs) {
        g->setPen(Qt::NoPen);
        g->setBrush(problem);
    }
    for (QCPItemStraightLine* c : m_cursors)
        c->setPen(QPen(fg, 1.5));
    QColor titleBack = plotstyle::background(pal);
    titleBack.setAlpha(210);  // over a curve, the title stays legible and the curve shows through
    for (QCPItemText* t : m_titles) {
        t->setColor(fg);
        t->setBrush(titleBack);
    }
    // Legend proxies, in the order of their entries.
    const QPen proxyPens[] = {QPen(plotstyle::kLeft, 2),    QPen(plotstyle::kRight, 2),  refPen,
                              QPen(plotstyle::kCom, 2),     QPen(plotstyle::kZmp, 2),    bandEdge,
                              QPen(plotstyle::kSupport, 1), QPen(plotstyle::kTorque, 2), Qt::NoPen};
    const QBrush proxyBrushes[] = {Qt::NoBrush, Qt::NoBrush, Qt::NoBrush, Qt::NoBrush, Qt::NoBrush,
                                   bandFill,    support,     Qt::NoBrush, problem};
    for (size_t i = 0; i < m_legendProxies.size(); ++i) {
        m_legendProxies[i]->setPen(proxyPens[i]);
        m_legendProxies[i]->setBrush(proxyBrushes[i]);
    }
    QPalette labelPalette = m_emptyLabel->palette();
    labelPalette.setColor(QPalette::WindowText, ref);
    m_emptyLabel->setPalette(labelPalette);
}

void GaitPlots::fitLegend()
{
    // As many legend columns as the widest entry allows in the plot's width (entries never cut off).
    int widest = 1;
    for (int i = 0; i < m_legend->itemCount(); ++i)
        if (const QCPAbstractLegendItem* item = m_legend->item(i))  // a wrapped grid has empty cells
            widest = std::max(widest, item->minimumOuterSizeHint().width());
    const QMargins m = m_legend->margins();
    const int room = width() - m.left() - m.right();  // the plot spans the widget (its own size may lag)
    const int columns =
        std::clamp((room + m_legend->columnSpacing()) / (widest + m_legend->columnSpacing()), 1, m_legend->itemCount());
    if (columns != m_legend->wrap()) {
        m_legend->setWrap(columns);
        m_legend->setFillOrder(QCPLayoutGrid::foColumnsFirst,
                               /*rearrange=*/true);  // the wrap applies to new items only
        scheduleReplot();
    }
}

void GaitPlots::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    fitLegend();
}

void GaitPlots::scheduleReplot() { m_refresh->schedule(); }

}  // namespace gs
