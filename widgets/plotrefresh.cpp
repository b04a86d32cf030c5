#include "plotrefresh.h"

#include "qcustomplotinclude.h"

#include <QEvent>
#include <QWidget>

namespace gs {

namespace {
constexpr int kFrameMs = 16;  // at most one replot per screen frame (60 Hz)
}

PlotRefresh::PlotRefresh(QWidget* host, QCustomPlot* plot, std::function<void()> applyColours)
    : QObject(host)
    , m_host(host)
    , m_plot(plot)
    , m_applyColours(std::move(applyColours))
{
    m_timer.setSingleShot(true);
    m_timer.setInterval(kFrameMs);
    connect(&m_timer, &QTimer::timeout, this, [this] { m_plot->replot(QCustomPlot::rpQueuedReplot); });
    host->installEventFilter(this);
}

void PlotRefresh::schedule()
{
    if (!m_timer.isActive())
        m_timer.start();
}

bool PlotRefresh::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_host) {
        switch (event->type()) {
        case QEvent::PaletteChange:
        case QEvent::StyleChange:
            m_applyColours();
            schedule();
            break;
        case QEvent::Show:
            // The screen, and its device pixel ratio, are known once shown: render the buffer at that resolution.
            if (!qFuzzyCompare(m_plot->bufferDevicePixelRatio(), m_host->devicePixelRatioF()))
                m_plot->setBufferDevicePixelRatio(m_host->devicePixelRatioF());
            schedule();
            break;
        default: break;
        }
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace gs
