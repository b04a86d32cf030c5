// The main window kept in step with what the model and the controllers hold (mainwindow.h): the view, the status
// line, the title, the walk's widgets and the physics report; and the view's handles dragged, as edits.

#include "mainwindow.h"

#include "base/units.h"
#include "gaitplots.h"
#include "gesture.h"
#include "kinematics/bipedmodel.h"
#include "qualitypanel.h"
#include "reporttable.h"
#include "sim/simreporttext.h"
#include "timeline.h"
#include "torqueplot.h"

#include <QLabel>
#include <QRegularExpression>
#include <QStatusBar>

namespace gs {

void MainWindow::syncPhysics()
{
    const auto& sim = m_walk->simulation();
    if (!sim) {
        m_physicsReport->setMessage(m_walk->simulationError());
        m_torques->setSimulation(std::nullopt);
        m_timeline->setDepartedFrames({});
        syncView();
        return;
    }
    const QString report = simReportText(*sim, int(sim->frames.size()));
    static const QRegularExpression ok(QStringLiteral("^result\\s+ok"), QRegularExpression::MultilineOption);
    m_physicsReport->setReport(report, QStringLiteral("result"), ok.match(report).hasMatch());
    m_torques->setSimulation(sim);
    // Frames where the simulation departs from the plan: the COM 10 mm away, or a joint 10 degrees behind.
    std::vector<int> departed;
    for (size_t k = 0; k < sim->frames.size(); ++k)
        if (sim->frames[k].comError > 0.010 || sim->frames[k].trackingError > degToRad(10.0))
            departed.push_back(int(k));
    m_timeline->setDepartedFrames(departed);
    syncView();
}

void MainWindow::syncView()
{
    if (m_model->mode() == DesignMode::Ik) {
        m_view->setWalk(std::nullopt, 0);
        m_view->setGhost(std::nullopt);  // the physics run belongs to the walk, not to the playground
        m_view->setModel(m_ik->model());
        // While the swarm is stepped, the swarm alone: its particles faint, its best in red (the paper's Fig. 5).
        m_view->setPose(m_ik->stepping() ? Eigen::VectorXd() : m_ik->pose());
        m_view->setSwarm(m_ik->snapshot());
        m_view->setTrace(m_ik->tracePoses());
        if (m_view->dragging() == RobotView::Handle::None) {
            m_view->setTarget(m_ik->target());
            m_view->setComTarget(m_ik->comGoal() ? std::optional(m_ik->comTarget()) : std::nullopt);
        }
        syncStatus();
        return;
    }
    const std::optional<Gait>& g = m_walk->gait();
    m_view->setSwarm(std::nullopt);
    m_view->setTrace({});
    if (!g || g->frames.empty()) {
        m_view->setWalk(std::nullopt, 0);
        m_view->setPose({});
        m_view->setTarget(std::nullopt);
        m_view->setComTarget(std::nullopt);
        return;
    }
    const int i = std::clamp(m_walk->currentFrame(), 0, int(g->frames.size()) - 1);
    const GaitFrame& f = g->frames[size_t(i)];
    // The chain rooted at this frame's stance foot, the pose as solved; the handles on the swing foot and the COM.
    m_view->setModel(std::make_shared<BipedModel>(g->robot.biped, f.stance, Eigen::Vector2d(f.stanceX, 0.0)));
    m_view->setPose(f.angles);
    m_view->setWalk(g, i);
    const auto& sim = m_walk->simulation();
    m_view->setGhost(sim && i < int(sim->frames.size()) ? std::optional(sim->frames[size_t(i)].pose) : std::nullopt);
    if (m_view->dragging() == RobotView::Handle::None) {
        m_view->setTarget(f.phase != GaitPhase::DoubleSupport ? std::optional(f.swing) : std::nullopt);
        m_view->setComTarget(Eigen::Vector2d(f.com.x(), m_model->project().gait.comHeight));
    }
}

void MainWindow::syncTitle()
{
    setWindowTitle(tr("%1[*] - GaitSwarm").arg(m_model->displayName()));
    setWindowModified(m_model->isModified());
}

void MainWindow::syncStatus()
{
    if (m_model->mode() == DesignMode::Gait) {
        const std::optional<Gait>& g = m_walk->gait();
        m_status->setText(g ? tr("walk: %1 frames, %2 not converged, %3 unstable, generated in %4 ms")
                                  .arg(g->quality.frames)
                                  .arg(g->quality.framesNotConverged)
                                  .arg(g->quality.framesUnstable)
                                  .arg(g->quality.timeMs, 0, 'f', 1)
                            : m_walk->gaitError());
        return;
    }
    const auto& snap = m_ik->snapshot();
    const auto& r = m_ik->result();
    if (m_ik->solving() && snap) {
        m_status->setText(tr("%1: iteration %2, best fitness %3, %4 evaluations")
                              .arg(m_ik->stepping() ? tr("stepping") : tr("solving"))
                              .arg(snap->iteration)
                              .arg(snap->bestFitness, 0, 'g', 3)
                              .arg(snap->evaluations));
        return;
    }
    if (m_ik->solving() && !r) {  // a new problem (an edit): the old result is gone, the new one not in yet
        m_status->setText(tr("solving…"));
        return;
    }
    if (!r) {  // an edit with Live off: what is drawn is where a solve starts, not a solution
        m_status->setText(tr("not solved since the last change: the pose drawn is where a solve starts. Solve (F5), "
                             "or turn Live on"));
        return;
    }
    QString words;
    switch (r->status) {
    case StopReason::Converged: words = tr("converged"); break;
    case StopReason::Cancelled: words = tr("cancelled"); break;
    case StopReason::InvalidInput: words = tr("invalid input: %1").arg(r->message); break;
    default:
        words = tr("not reached (%1): the target is %2 mm away at best")
                    .arg(nameOf(r->status))
                    .arg(r->residual * 1000, 0, 'f', 3);
        break;
    }
    m_status->setText(tr("%1 — iteration %2, best fitness %3, residual %4 mm, %5 FK evaluations, %6 ms")
                          .arg(words)
                          .arg(r->iterations)
                          .arg(r->fitness, 0, 'g', 3)
                          .arg(r->residual * 1000, 0, 'g', 3)
                          .arg(r->evaluations)
                          .arg(r->timeMs, 0, 'f', 2));
}

void MainWindow::syncKeyframes()
{
    m_keyframeTicks = m_walk->keyframeFrames();
    std::vector<int> frames;
    for (const auto& [f, i] : m_keyframeTicks)
        frames.push_back(f);
    m_timeline->setKeyframeFrames(frames);
}

void MainWindow::syncGait()
{
    const std::optional<Gait>& g = m_walk->gait();
    if (g)
        m_plots->setGait(*g);
    else
        m_plots->clear();
    syncKeyframes();
    m_quality->setGait(g, m_walk->gaitError());
    m_timeline->setFrames(g ? int(g->frames.size()) : 0, m_model->project().gait.rate);
    m_timeline->setFlaggedFrames(g ? QualityPanel::flaggedFrames(*g) : std::vector<int>{});
    m_timeline->setFrame(m_walk->currentFrame());
    syncView();
    syncStatus();
}

// ---- dragging ----

void MainWindow::onHandleMoved(RobotView::Handle h, const Eigen::Vector2d& w)
{
    if (m_model->mode() == DesignMode::Ik) {
        if (!m_ik->liveSolve())
            return;
        if (h == RobotView::Handle::Target)
            m_ik->setTarget(w);  // supersedes the solve in flight
        else
            m_ik->setComTarget(w);
        return;
    }
    if (h == RobotView::Handle::Target) {  // a swing keyframe at this frame: the walk regenerates while dragging
        const QString e = m_walk->dragSwingFoot(m_walk->currentFrame(), w, m_dragGesture);
        if (!e.isEmpty())
            statusBar()->showMessage(e, 6000);
        return;
    }
    if (h == RobotView::Handle::Com)  // the COM height z_c: the walk regenerates while dragging, one undo step
        if (const QString e = m_walk->dragComHeight(w.y(), m_dragGesture); !e.isEmpty())
            statusBar()->showMessage(e, 6000);
}

void MainWindow::onHandleReleased(RobotView::Handle h, const Eigen::Vector2d& from, const Eigen::Vector2d& to)
{
    if (m_model->mode() == DesignMode::Ik) {
        if (h == RobotView::Handle::Target)
            m_ik->moveTarget(from, to);
        else
            m_ik->moveComTarget(from, to);
        return;
    }
    m_dragGesture = newGesture();  // the next drag is an undo step of its own
    syncView();
}

}  // namespace gs
