#pragma once
// The convergence of one IK solve: the swarm's best fitness per iteration on a log scale, with its restarts.
//
// Live: feed every SwarmSnapshot of the running solve to addSnapshot() (SolveJobs::snapshot); the curve grows and
// the plot redraws at most once per screen frame. Final: setResult() with the solve's IkResult (SolveJobs::finished,
// which records the history) replaces the sampled curve with the whole history, one point per iteration.
//
// Units: fitness is the weighted sum of squared goal errors (IkGoal: m^2 for points, rad^2 for angles).

#include "ik/ikresult.h"
#include "pso/swarm.h"

#include <QVector>
#include <QWidget>

class QCustomPlot;
class QCPGraph;
class QCPItemText;
class QCPLayoutGrid;
class QCPTextElement;
class QCPItemStraightLine;

namespace gs {

class PlotRefresh;

class ConvergencePlot : public QWidget {
    Q_OBJECT
public:
    /// Fitness values at or below this (zero, negative: an exact hit) are drawn at it, so that the log axis stays
    /// finite. 1e-20 is far below any tolerance in use (1e-6 m squared is 1e-12). Non-finite values leave a gap.
    static constexpr double kFitnessFloor = 1e-20;

    explicit ConvergencePlot(QWidget* parent = nullptr);

    /// Forgets the current solve: the empty state ("no solve yet").
    void clear();
    /// One live snapshot of the running solve. Iterations grow: a snapshot at an earlier iteration than the last
    /// one starts a new solve (the curve is cleared first), one at the same iteration replaces the last point.
    /// A restart is marked at the first snapshot whose SwarmSnapshot::restarts is higher than the previous one's.
    void addSnapshot(const SwarmSnapshot& snapshot);
    /// The finished solve: the curve becomes result.history (x = iteration, history[0] is the initial swarm; an
    /// entry after the last iteration, the local search's, is drawn at the last iteration).
    /// Restarts are where the history rises (only a restart can raise the swarm's best: the new swarm starts
    /// worse than the best archived); restarts seen live that the history does not show are kept. An empty history
    /// (a solve without recordHistory, or invalid input) keeps the live curve and only updates the summary.
    /// The solve is then finished: the next addSnapshot() starts a new one.
    void setResult(const IkResult& result);

    /// Iterations at which a restart was marked (ascending).
    const QVector<int>& restartIterations() const { return m_restarts; }
    bool isEmpty() const;

    // For tests and screenshots: the plot and its parts.
    QCustomPlot* customPlot() const { return m_plot; }
    QCPGraph* fitnessGraph() const { return m_fitness; }
    QCPGraph* restartGraph() const { return m_restartMarks; }  ///< one marker per restart, on the curve
    const QVector<QCPItemStraightLine*>& restartLines() const { return m_restartLines; }
    QString summary() const;  ///< the text above the plot: iterations, restarts, best fitness, status

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    static double plotted(double fitness);
    void addRestartMark(int iteration);
    void rebuildRestartLines();
    void updateRanges();
    void applyColours();
    void scheduleReplot();
    void arrangeHeader();

    QCustomPlot* m_plot = nullptr;
    QCPGraph* m_fitness = nullptr;
    QCPGraph* m_restartMarks = nullptr;
    QVector<QCPItemStraightLine*> m_restartLines;
    QCPItemText* m_empty = nullptr;
    QCPTextElement* m_summary = nullptr;
    QCPLayoutGrid* m_header = nullptr;     ///< above the plot: the legend row, and the summary when it does not fit
    QCPLayoutGrid* m_legendRow = nullptr;  ///< the legend, and the summary beside it when it fits
    PlotRefresh* m_refresh = nullptr;      ///< throttled replots, palette changes, the device pixel ratio

    QVector<int> m_restarts;
    // Live restarts as (previous snapshot's iteration, this snapshot's iteration, how many): the restart happened
    // in that window. setResult() keeps those the history does not show.
    struct LiveRestart {
        int after = 0, at = 0, count = 0;
    };
    QVector<LiveRestart> m_liveRestarts;
    int m_lastIteration = -1;
    int m_lastRestartCount = 0;
    double m_bestRaw = 0.0;   ///< the lowest fitness seen (unclamped), for the summary
    bool m_finished = false;  ///< setResult() came: the next snapshot belongs to a new solve
    QString m_status;
};

}  // namespace gs
