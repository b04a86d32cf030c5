#pragma once
// The walk over time, in panels stacked on one shared time axis (one QCustomPlot, one axis rect per panel):
//   Hip, Knee, Ankle  joint angles of both legs (degrees), the zones beyond the robot's limits shaded
//   Com               COM x: reference (dashed) against achieved (mm)
//   Zmp               ZMP x: reference (dashed) and achieved against the support polygon (a band, mm)
//   Torque            the stance ankle's torque, eq. 6 (N m, counter-clockwise positive)
//   Margins           the COM's and the ZMP's signed distance to the nearest support edge (mm, > 0 inside)
// Frames that did not converge or are unstable (the COM outside the support polygon) are shaded red in every
// panel. A cursor line marks the current time; a click emits frameClicked() with the nearest frame. The wheel
// zooms and a drag pans the time axis of all panels together; a double click shows the whole walk again.

#include "gait/gaitgenerator.h"
#include "gaitcurves.h"

#include <QWidget>

#include <array>
#include <vector>

class QCustomPlot;
class QCPAxisRect;
class QCPGraph;
class QCPLegend;
class QCPItemRect;
class QCPItemStraightLine;
class QCPItemText;
class QHBoxLayout;
class QLabel;
class QScrollArea;
class QStackedLayout;
class QToolButton;

namespace gs {

class PlotRefresh;

class GaitPlots : public QWidget {
    Q_OBJECT
public:
    enum class Panel { Hip, Knee, Ankle, Com, Zmp, Torque, Margins };
    static constexpr int kPanelCount = 7;
    /// px, the least height of a panel's plotting area: below it the panels scroll (scrollArea()) rather than
    /// shrink, so tick labels never overlap.
    static constexpr int kMinPanelHeight = 90;

    /// Every curve, by meaning (gaitcurves.h): degrees, mm, N m; keys in seconds.
    using Series = GaitCurve;
    static constexpr int kSeriesCount = kGaitCurveCount;

    explicit GaitPlots(QWidget* parent = nullptr);

    /// Replaces everything with `gait`. An empty gait, or a cancelled one, shows the empty state instead.
    /// The time axis keeps its zoom when the new walk spans the same time as the old one (a regeneration).
    void setGait(const Gait& gait);
    /// The empty state.
    void clear();

    /// The cursor at `seconds` (clamped to the walk); the current frame becomes the nearest one. No signal.
    void setCurrentTime(double seconds);
    /// The cursor at that frame's time (clamped to the frames). No signal.
    void setCurrentFrame(int frame);
    int currentFrame() const { return m_current; }  ///< -1 when empty
    double cursorTime() const { return m_cursorTime; }
    int frameCount() const { return int(m_times.size()); }
    /// The frame whose time is nearest to `seconds` (-1 when empty).
    int frameAt(double seconds) const;
    /// Frames shaded red: not converged, or the COM outside the support polygon.
    const std::vector<int>& problemFrames() const { return m_problems; }

    bool isEmpty() const { return m_times.empty(); }
    QString emptyMessage() const;

    /// Shows or hides one panel (the toolbar's buttons do the same). The last visible panel cannot be hidden.
    void setPanelVisible(Panel panel, bool visible);
    bool isPanelVisible(Panel panel) const { return m_visible[size_t(panel)]; }

    // For tests and screenshots: the plot and its parts.
    QCustomPlot* customPlot() const { return m_plot; }
    QScrollArea* scrollArea() const { return m_scroll; }
    QCPAxisRect* axisRect(Panel panel) const { return m_rects[size_t(panel)]; }
    QCPGraph* graph(Series series) const { return m_series[size_t(series)]; }
    /// The red shading of one panel: one point per frame, 1 for a problem frame, 0 otherwise (step-centred).
    QCPGraph* problemGraph(Panel panel) const { return m_problemGraphs[size_t(panel)]; }
    QCPItemStraightLine* cursor(Panel panel) const { return m_cursors[size_t(panel)]; }
    QCPItemText* title(Panel panel) const { return m_titles[size_t(panel)]; }  ///< the name and unit, top left
    /// The shaded zone beyond one joint limit (`limit` is one of HipMin .. AnkleMax), in degrees.
    QCPItemRect* outOfRangeShade(Series limit) const { return m_shades[size_t(int(limit) - int(Series::HipMin))]; }

Q_SIGNALS:
    /// The user clicked a panel (or its time axis) at the time of `frame`: the nearest frame.
    void frameClicked(int frame);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void buildPanels();
    QHBoxLayout* buildButtonBar();  ///< one toggle a panel
    /// A click picks the frame under the pointer's x; a double click shows the whole walk.
    void connectClicks();
    void addCursorsAndTitles();
    void buildLegend();
    void relayout();
    void applyColours();
    void updateCursor();
    void showEmpty(const QString& message);
    void onXRangeChanged(double lower, double upper);
    void scheduleReplot();
    void fitLegend();

    QStackedLayout* m_stack = nullptr;
    QCustomPlot* m_plot = nullptr;
    QScrollArea* m_scroll = nullptr;
    QLabel* m_emptyLabel = nullptr;
    std::array<QToolButton*, kPanelCount> m_buttons{};
    std::array<QCPAxisRect*, kPanelCount> m_rects{};
    std::array<QCPGraph*, kPanelCount> m_problemGraphs{};
    std::array<QCPItemStraightLine*, kPanelCount> m_cursors{};
    std::array<QCPItemText*, kPanelCount> m_titles{};
    std::array<QCPGraph*, kSeriesCount> m_series{};
    std::array<QCPItemRect*, 6> m_shades{};  ///< beyond each limit, in Series order HipMin..AnkleMax
    std::vector<QCPGraph*> m_legendProxies;
    QCPLegend* m_legend = nullptr;
    std::array<bool, kPanelCount> m_visible{};
    PlotRefresh* m_refresh = nullptr;  ///< throttled replots, palette changes, the device pixel ratio

    std::vector<double> m_times;  ///< s, the frames' times
    std::vector<int> m_problems;
    int m_current = -1;
    double m_cursorTime = 0.0;
    bool m_sorted = true;  ///< m_times ascending
    bool m_syncingRange = false;
    QPoint m_pressPos;
    bool m_pressed = false;
};

}  // namespace gs
