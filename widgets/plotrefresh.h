#pragma once
// What every designer plot needs from the widget that holds its QCustomPlot: redraws throttled to one a screen
// frame, the colours applied again when the palette or the style changes (a theme switch at run time), and the
// plot's buffer at the screen's device pixel ratio once the widget is shown (sharp on a HiDPI screen).
// ConvergencePlot, GaitPlots and TorquePlot each own one.

#include <QObject>
#include <QTimer>

#include <functional>

class QCustomPlot;
class QWidget;

namespace gs {

class PlotRefresh : public QObject {
public:
    /// Watches `host`'s events; `applyColours` sets every pen and brush from host's palette (plotstyle).
    PlotRefresh(QWidget* host, QCustomPlot* plot, std::function<void()> applyColours);
    /// A replot at the next screen frame (at most one per 16 ms, however often it is asked for).
    void schedule();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* m_host;
    QCustomPlot* m_plot;
    std::function<void()> m_applyColours;
    QTimer m_timer;
};

}  // namespace gs
