#pragma once
// The physics check's servo torques: each joint's torque over the walk against its stall torque (the dashed lines
// at plus and minus the stall torque of the weakest servo shown), on QCustomPlot. A cursor follows the timeline.
// Axes, cursor and legend follow the palette (a theme switch at run time too); the buffer, the screen's pixel ratio.

#include "sim/simulator.h"

#include <QWidget>

class QCustomPlot;
class QCPItemStraightLine;

namespace gs {

class TorquePlot : public QWidget {
    Q_OBJECT
public:
    explicit TorquePlot(QWidget* parent = nullptr);
    void setSimulation(const std::optional<SimResult>& result);
    void setCurrentTime(double seconds);
    QCustomPlot* customPlot() const { return m_plot; }

private:
    void applyColours();

    QCustomPlot* m_plot;
    QCPItemStraightLine* m_cursor = nullptr;
};

}  // namespace gs
