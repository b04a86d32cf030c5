#pragma once
// The IK playground: one IK problem on the open project's robot (or the paper's 2-link chains), its goal and its
// handles, solved off the UI thread in a job lane (core/jobs/solvejobs). It observes the project model: a change of
// the playground's problem (the robot, the solver settings, the goal's weights) supersedes the solve in flight and
// drops the result, and re-solves when the playground is shown. Every request carries the revision it was made from
// and a result is accepted only for the current problem: a result of an older robot or goal is never shown.

#include "ik/ikgoal.h"
#include "ik/ikresult.h"
#include "jobs/solvejobs.h"
#include "kinematics/kinematicmodel.h"
#include "projectmodel.h"
#include "pso/swarm.h"

#include <QObject>

#include <memory>
#include <optional>

namespace gs {

/// The IK playground's chain: the paper's free 2-link arm (Fig. 5, no limits), its limited swing leg (Fig. 6),
/// or the open robot itself (its swing foot, and optionally its COM).
enum class IkChain { FreeArm, SwingLeg, RobotLeg };
enum class TracePath { Line, SwingArc };

class IkController : public QObject {
    Q_OBJECT
public:
    explicit IkController(ProjectModel* model, QObject* parent = nullptr);
    ~IkController() override;

    ProjectModel* projectModel() const { return m_model; }
    IkChain chain() const { return m_chain; }
    void setChain(IkChain chain);
    std::shared_ptr<const KinematicModel> model() const { return m_ikModel; }
    QString point() const;  ///< "tip" for the chains, "swing_foot" for the robot
    Eigen::Vector2d target() const { return m_target; }
    /// Moves the target (no undo: a drag pushes one command for its whole path with moveTarget()).
    void setTarget(const Eigen::Vector2d& target);
    void moveTarget(const Eigen::Vector2d& from, const Eigen::Vector2d& to);
    bool comGoal() const { return m_comGoal; }
    void setComGoal(bool on);
    Eigen::Vector2d comTarget() const { return m_comTarget; }
    void setComTarget(const Eigen::Vector2d& target);
    void moveComTarget(const Eigen::Vector2d& from, const Eigen::Vector2d& to);
    bool liveSolve() const { return m_live; }
    /// Live on also solves the playground's problem when it has no result yet (an edit made while it was off).
    void setLiveSolve(bool on);

    /// A whole solve of the current goal (superseding the one in flight).
    void solve();
    /// A stepped solve of the paper's pure swarm (no refinement): the initial swarm is shown; step() moves it one
    /// iteration (eq. 9-10), run() lets it go on.
    void startStepping();
    void step();
    void run();
    void pause();
    /// Stops the solve (or the trace) in progress; the solve shows its best so far (status cancelled).
    void cancel();
    bool solving() const { return m_solves.pending() || m_tracing; }
    bool stepping() const { return m_stepping; }
    /// Shows a pose captured from the robot (dof radians of the robot's model): the playground switches to the
    /// robot leg and is shown, the pose is shown as the result and the target moves to where its swing foot is.
    void adoptPose(const Eigen::VectorXd& q);
    /// Moves the target along `path` in `points` steps, solving each from the previous pose, and keeps every pose.
    void trace(TracePath path, int points);
    void clearTrace();

    const IkGoal& goal() const { return m_goal; }
    const std::optional<IkResult>& result() const { return m_result; }
    const std::optional<SwarmSnapshot>& snapshot() const { return m_snapshot; }
    const std::vector<Eigen::VectorXd>& tracePoses() const { return m_trace; }
    /// The pose to draw: the last result's angles, else the swarm's best, else the pose a solve starts from (the
    /// goal's reference crouch, or every joint at 0).
    Eigen::VectorXd pose() const;
    /// Snapshots received for the current solve (the convergence plot's live data).
    const std::vector<SwarmSnapshot>& snapshots() const { return m_snapshots; }

    /// The counter of the playground's problem (Revision::ikModel): it advances with the model, chain or goal kind.
    quint64 problemRevision() const { return m_problem; }
    /// The problem revision result() was computed for (0: none stored).
    quint64 resultRevision() const { return m_result ? m_resultRev : 0; }
    /// The lane, for tests (to hold a job in flight: JobLane::setResultGate).
    SolveJobs& solveJobs() { return m_solves; }

Q_SIGNALS:
    void setupChanged();  ///< chain, model or goal kind
    void targetChanged();
    void solveStarted();
    void snapshotChanged();
    void solveFinished();
    void message(const QString& text);

private:
    void onProjectChanged(const ProjectChange& change);
    void onModeChanged(DesignMode mode);
    void rebuildModel();
    /// A new IK problem: the revision advances, the solve in flight is discarded and the result dropped.
    void newProblem();
    void updateGoal();
    SolveRequest request() const;
    void onSolved(const JobTicket& t, const IkResult& r);
    void onSnapshot(const JobTicket& t, const SwarmSnapshot& s);
    void nextTracePoint();

    ProjectModel* m_model;
    quint64 m_problem = 0, m_resultRev = 0;
    IkChain m_chain = IkChain::RobotLeg;
    std::shared_ptr<const KinematicModel> m_ikModel;
    Eigen::Vector2d m_target{0.05, 0.02}, m_comTarget{0.0, 0.14};
    bool m_comGoal = false, m_live = true, m_stepping = false;
    IkGoal m_goal;
    SolveJobs m_solves;
    std::optional<IkResult> m_result;
    std::optional<SwarmSnapshot> m_snapshot;
    std::vector<SwarmSnapshot> m_snapshots;
    std::vector<Eigen::VectorXd> m_trace;
    std::vector<Eigen::Vector2d> m_tracePath;
    size_t m_traceNext = 0;
    bool m_tracing = false;
};

}  // namespace gs
