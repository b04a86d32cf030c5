#include "torqueplot.h"

#include "plotrefresh.h"
#include "plotstyle.h"
#include "qcustomplotinclude.h"

#include <QVBoxLayout>

namespace gs {

namespace {
const QColor kJointColours[6] = {plotstyle::kLeft,
                                 plotstyle::mix(plotstyle::kLeft, Qt::black, 0.35),
                                 plotstyle::mix(plotstyle::kLeft, Qt::white, 0.45),
                                 plotstyle::kRight,
                                 plotstyle::mix(plotstyle::kRight, Qt::black, 0.35),
                                 plotstyle::mix(plotstyle::kRight, Qt::white, 0.45)};
}  // namespace

TorquePlot::TorquePlot(QWidget* parent)
    : QWidget(parent)
    , m_plot(new QCustomPlot)
{
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(0, 0, 0, 0);
    box->addWidget(m_plot);
    m_plot->setMinimumSize(240, 150);
    m_plot->setNotAntialiasedElements(QCP::aeAll);
    m_plot->setPlottingHints(QCP::phFastPolylines);
    m_plot->xAxis->setLabel(tr("time (s)"));
    m_plot->yAxis->setLabel(tr("servo torque (N m)"));
    m_plot->legend->setVisible(true);
    m_plot->legend->setFont(font());
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    m_cursor = new QCPItemStraightLine(m_plot);
    new PlotRefresh(this, m_plot, [this] { applyColours(); });
    applyColours();
    setSimulation(std::nullopt);
}

void TorquePlot::applyColours()
{
    plotstyle::applyPalette(*m_plot, palette());
    m_cursor->setPen(QPen(plotstyle::foreground(palette()), 1));
    QColor legendBack = plotstyle::background(palette());
    legendBack.setAlpha(190);  // the curves show through it
    m_plot->legend->setBrush(legendBack);
}

void TorquePlot::setSimulation(const std::optional<SimResult>& result)
{
    m_plot->clearGraphs();
    if (!result || result->frames.empty()) {
        m_plot->replot(QCustomPlot::rpQueuedReplot);
        return;
    }
    const std::vector<SimFrame>& frames = result->frames;
    QVector<double> t(qsizetype(frames.size()));
    for (size_t k = 0; k < frames.size(); ++k)
        t[qsizetype(k)] = frames[k].time;
    double stall = 1e9;
    for (size_t j = 0; j < result->report.joints.size() && j < 6; ++j) {
        const SimJointReport& jr = result->report.joints[j];
        QVector<double> tau(qsizetype(frames.size()));
        for (size_t k = 0; k < frames.size(); ++k)
            tau[qsizetype(k)] = frames[k].torques[int(j)];
        QCPGraph* g = m_plot->addGraph();
        g->setName(jr.servo.joint);
        g->setPen(QPen(kJointColours[j], 1.4));
        g->setData(t, tau, true);
        stall = std::min(stall, jr.servo.stallTorque);
    }
    for (const double s : {stall, -stall}) {  // the weakest servo's stall torque, both ways
        QCPGraph* g = m_plot->addGraph();
        g->setPen(QPen(plotstyle::kProblem, 1, Qt::DashLine));
        g->setData({t.front(), t.back()}, {s, s}, true);
        g->setName(s > 0 ? tr("stall torque") : QString());
        if (s < 0)
            g->removeFromLegend();
    }
    m_plot->rescaleAxes();
    m_plot->yAxis->scaleRange(1.1);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void TorquePlot::setCurrentTime(double seconds)
{
    m_cursor->point1->setCoords(seconds, 0);
    m_cursor->point2->setCoords(seconds, 1);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace gs
