#include "convergenceplot.h"

#include "plotrefresh.h"
#include "plotstyle.h"
#include "pso/stopreason.h"

#include "qcustomplotinclude.h"

#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs {

namespace {

QString fitnessText(double f)
{
    if (!std::isfinite(f))
        return QStringLiteral("-");
    return QString::number(f, 'g', 3);
}
}  // namespace

ConvergencePlot::ConvergencePlot(QWidget* parent)
    : QWidget(parent)
    , m_plot(new QCustomPlot(this))
{
    m_refresh = new PlotRefresh(this, m_plot, [this] { applyColours(); });  // before anything asks to replot
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    setMinimumSize(240, 160);

    m_plot->setNoAntialiasingOnDrag(true);
    // Wide antialiased polylines are slow in Qt's raster engine (GaitPlots: 20 ms a replot without, 4 ms with).
    m_plot->setPlottingHint(QCP::phFastPolylines, true);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    QCPAxisRect* rect = m_plot->axisRect();
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    x->setLabel(QStringLiteral("iteration"));
    y->setLabel(QStringLiteral("best fitness (m², log)"));
    y->setScaleType(QCPAxis::stLogarithmic);
    auto ticker = QSharedPointer<QCPAxisTickerLog>::create();
    ticker->setLogBase(10);
    ticker->setSubTickCount(8);
    y->setTicker(ticker);
    y->setNumberFormat(QStringLiteral("eb"));  // 10 to the power n, with a real superscript
    y->setNumberPrecision(0);
    y->grid()->setSubGridVisible(true);
    QSharedPointer<QCPAxisTicker> xTicker = x->ticker();
    xTicker->setTickCount(6);
    rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);

    m_fitness = m_plot->addGraph(x, y);
    m_fitness->setName(QStringLiteral("best fitness"));
    m_fitness->setLineStyle(QCPGraph::lsStepLeft);  // the best holds until the next iteration improves it
    m_restartMarks = m_plot->addGraph(x, y);
    m_restartMarks->setName(QStringLiteral("restart"));
    m_restartMarks->setLineStyle(QCPGraph::lsNone);
    m_restartMarks->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, 9));

    m_empty = new QCPItemText(m_plot);
    m_empty->setClipToAxisRect(false);
    m_empty->position->setType(QCPItemPosition::ptAxisRectRatio);
    m_empty->position->setAxisRect(rect);
    m_empty->position->setCoords(0.5, 0.5);
    m_empty->setPositionAlignment(Qt::AlignCenter);
    m_empty->setText(tr("No solve yet.\nThe best fitness of each iteration appears here."));
    m_empty->setTextAlignment(Qt::AlignCenter);

    // Above the plot, never over the data: a header of one column; its first row holds the legend (as narrow as
    // its entries) and, when they fit beside it, the summary on the right; else the summary has the second row.
    QCPLayoutGrid* grid = m_plot->plotLayout();
    grid->insertRow(0);
    m_header = new QCPLayoutGrid;
    grid->addElement(0, 0, m_header);
    grid->setRowStretchFactor(0, 0.001);  // only the height it needs
    m_legendRow = new QCPLayoutGrid;
    m_header->addElement(0, 0, m_legendRow);
    m_legendRow->expandTo(1, 2);
    m_legendRow->setColumnStretchFactors({0.001, 1.0});
    rect->insetLayout()->take(m_plot->legend);
    m_legendRow->addElement(0, 0, m_plot->legend);
    m_plot->legend->setVisible(true);
    m_plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    m_plot->legend->setMargins(QMargins(6, 2, 6, 2));
    m_plot->legend->setColumnSpacing(12);
    m_summary = new QCPTextElement(m_plot);
    m_summary->setTextFlags(Qt::AlignRight | Qt::AlignVCenter);
    m_summary->setMargins(QMargins(6, 2, 8, 2));
    m_legendRow->addElement(0, 1, m_summary);

    applyColours();
    clear();
}

double ConvergencePlot::plotted(double fitness)
{
    if (!std::isfinite(fitness))
        return std::numeric_limits<double>::quiet_NaN();  // a gap in the curve, never an infinite axis
    return std::max(fitness, kFitnessFloor);              // zero or negative: drawn at the floor (log axis)
}

void ConvergencePlot::clear()
{
    m_fitness->data()->clear();
    m_restartMarks->data()->clear();
    m_restarts.clear();
    m_liveRestarts.clear();
    m_lastIteration = -1;
    m_lastRestartCount = 0;
    m_bestRaw = std::numeric_limits<double>::infinity();
    m_finished = false;
    m_status.clear();
    rebuildRestartLines();
    updateRanges();
    scheduleReplot();
}

bool ConvergencePlot::isEmpty() const { return m_fitness->data()->isEmpty(); }

void ConvergencePlot::addSnapshot(const SwarmSnapshot& s)
{
    if (s.iteration < m_lastIteration || m_finished)
        clear();  // a new solve
    m_bestRaw = std::min(m_bestRaw, s.bestFitness);
    const double value = plotted(s.bestFitness);
    if (s.iteration == m_lastIteration && !m_fitness->data()->isEmpty())
        (m_fitness->data()->end() - 1)->value = value;
    else
        m_fitness->addData(s.iteration, value);  // appended at the end: keys only grow
    if (s.restarts > m_lastRestartCount) {
        m_liveRestarts.push_back({m_lastIteration, s.iteration, s.restarts - m_lastRestartCount});
        addRestartMark(s.iteration);
    }
    m_lastRestartCount = s.restarts;
    m_lastIteration = s.iteration;
    rebuildRestartLines();
    updateRanges();
    scheduleReplot();
}

void ConvergencePlot::setResult(const IkResult& r)
{
    m_status = nameOf(r.status).replace(QLatin1Char('_'), QLatin1Char(' '));
    if (!r.history.empty()) {
        const int n = int(r.history.size());
        QVector<double> keys(n), values(n);
        // One entry per iteration from 0, and one more when the swarm's local search ran after its last iteration
        // (pso.local_search): drawn at that iteration, a last step down.
        for (int i = 0; i < n; ++i) {
            keys[i] = i;
            values[i] = plotted(r.history[size_t(i)]);
        }
        if (n >= 2 && n == r.iterations + 2)
            keys[n - 1] = r.iterations;
        m_fitness->setData(keys, values, /*alreadySorted=*/true);
        QVector<int> rises;
        for (int i = 1; i < n; ++i)
            if (r.history[size_t(i)] > r.history[size_t(i) - 1])
                rises.push_back(i);
        m_restarts.clear();
        m_restartMarks->data()->clear();
        QVector<int> marks = rises;
        for (const LiveRestart& live : m_liveRestarts) {
            if (live.at >= n)
                continue;  // not from this solve
            const int shown =
                int(std::count_if(rises.begin(), rises.end(), [&](int i) { return i > live.after && i <= live.at; }));
            for (int k = shown; k < live.count; ++k)
                marks.push_back(live.at);
        }
        std::sort(marks.begin(), marks.end());
        for (int i : marks)
            addRestartMark(i);
        m_lastIteration = int(keys.back());
    }
    if (r.status != StopReason::InvalidInput)
        m_bestRaw = std::isfinite(m_bestRaw) ? std::min(m_bestRaw, r.fitness) : r.fitness;
    m_finished = true;  // the next snapshot starts a new solve
    m_liveRestarts.clear();
    rebuildRestartLines();
    updateRanges();
    scheduleReplot();
}

void ConvergencePlot::addRestartMark(int iteration)
{
    m_restarts.push_back(iteration);
    // The marker sits on the curve at that iteration (the data holds it: the restart's own point).
    double value = std::numeric_limits<double>::quiet_NaN();
    auto it = m_fitness->data()->findBegin(iteration, false);
    if (it != m_fitness->data()->constEnd() && it->key == iteration)
        value = it->value;
    m_restartMarks->addData(iteration, value);
}

void ConvergencePlot::rebuildRestartLines()
{
    for (QCPItemStraightLine* line : m_restartLines)
        m_plot->removeItem(line);
    m_restartLines.clear();
    QCPAxisRect* rect = m_plot->axisRect();
    const QPen pen(plotstyle::kRight, 1, Qt::DashLine);
    for (int i : m_restarts) {
        auto* line = new QCPItemStraightLine(m_plot);
        line->setClipAxisRect(rect);
        line->point1->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        line->point2->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        line->point1->setCoords(i, 1.0);
        line->point2->setCoords(i, 10.0);
        line->setPen(pen);
        m_restartLines.push_back(line);
    }
}

QString ConvergencePlot::summary() const
{
    if (isEmpty())
        return {};
    const auto last = m_fitness->data()->constEnd() - 1;
    QString s = QStringLiteral("iteration %1 · restarts %2 · best %3")
                    .arg(int(last->key))
                    .arg(m_restarts.size())
                    .arg(fitnessText(m_bestRaw));
    s += m_status.isEmpty() ? QStringLiteral(" · solving") : QStringLiteral(" · ") + m_status;
    return s;
}

void ConvergencePlot::updateRanges()
{
    QCPAxis* x = m_plot->xAxis;
    QCPAxis* y = m_plot->yAxis;
    const bool empty = isEmpty();
    m_empty->setVisible(empty);
    // A solve that ends at its first evaluation (a warm start refined alone, the designer's usual re-solve) has one
    // point: a step line of one point draws nothing, so it gets a disc.
    m_fitness->setScatterStyle(m_fitness->data()->size() == 1 ? QCPScatterStyle(QCPScatterStyle::ssDisc, 8)
                                                              : QCPScatterStyle());
    m_summary->setText(summary());
    arrangeHeader();
    if (empty) {
        x->setRange(0, 100);
        y->setRange(1e-12, 1.0);
        return;
    }
    bool found = false;
    const QCPRange values = m_fitness->data()->valueRange(found);
    const double last = (m_fitness->data()->end() - 1)->key;
    x->setRange(0, std::max(10.0, last * 1.02));
    if (found) {
        // Whole decades around the data (a little room when the data touch a decade).
        const double lo = std::pow(10.0, std::floor(std::log10(values.lower) - 0.05));
        const double hi = std::pow(10.0, std::ceil(std::log10(values.upper) + 0.05));
        y->setRange(lo, std::max(hi, lo * 100.0));
    }
}

void ConvergencePlot::applyColours()
{
    plotstyle::applyPalette(*m_plot, palette());
    m_fitness->setPen(QPen(plotstyle::kLeft, 2));
    QPen markPen(plotstyle::kRight, 1.5);
    m_restartMarks->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssTriangle, markPen, QBrush(plotstyle::kRight), 9));
    m_restartMarks->setPen(markPen);
    m_empty->setColor(plotstyle::reference(palette()));
    m_summary->setTextColor(plotstyle::foreground(palette()));
}

void ConvergencePlot::arrangeHeader()
{
    const int needed = m_plot->legend->minimumOuterSizeHint().width() +
                       static_cast<QCPLayoutElement*>(m_summary)->minimumOuterSizeHint().width();
    const bool sideBySide = needed + 8 <= width();  // the plot spans the widget (its own size may lag)
    if (sideBySide == (m_summary->layout() == m_legendRow))
        return;
    if (QCPLayoutGrid* from = qobject_cast<QCPLayoutGrid*>(m_summary->layout()))
        from->take(m_summary);
    if (sideBySide) {
        m_legendRow->addElement(0, 1, m_summary);
        m_header->simplify();  // the emptied second row goes
    } else {
        m_header->addElement(1, 0, m_summary);
    }
    m_summary->setTextFlags((sideBySide ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter);
    scheduleReplot();
}

void ConvergencePlot::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    arrangeHeader();
}

void ConvergencePlot::scheduleReplot() { m_refresh->schedule(); }

}  // namespace gs
