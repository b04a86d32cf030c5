#include "ikcontroller.h"

#include "base/units.h"
#include "gait/gaitgenerator.h"
#include "gait/walkplan.h"
#include "kinematics/chainmodel.h"
#include "kinematics/modelfactory.h"
#include "kinematics/robotvalidation.h"
#include "undocommands.h"

namespace gs {

namespace {

/// The paper's 2-link leg as a chain hanging from the hip at (0, l1 + l2): joint 1 the thigh's direction from +x,
/// joint 2 the knee. FreeArm turns freely (Fig. 5); SwingLeg has the robot's hip and knee limits (Fig. 6).
std::shared_ptr<const KinematicModel> chainFor(IkChain chain, const RobotDescription& robot)
{
    const BipedDescription& b = robot.biped;
    const double l1 = robot.type == RobotType::Biped ? b.thigh.length : 0.075;
    const double l2 = robot.type == RobotType::Biped ? b.shank.length : 0.075;
    ChainDescription c;
    c.base = {0.0, l1 + l2};
    if (chain == IkChain::FreeArm) {
        c.links.push_back({l1, 0.1, 0.5 * l1, {QStringLiteral("shoulder"), -kPi, kPi}});
        c.links.push_back({l2, 0.1, 0.5 * l2, {QStringLiteral("elbow"), -kPi, kPi}});
    } else {
        const double hipLo = robot.type == RobotType::Biped ? b.hip.minRad : degToRad(-60);
        const double hipHi = robot.type == RobotType::Biped ? b.hip.maxRad : degToRad(90);
        const double kneeLo = robot.type == RobotType::Biped ? b.knee.minRad : degToRad(-130);
        const double kneeHi = robot.type == RobotType::Biped ? b.knee.maxRad : 0.0;
        // The thigh hangs at -90 degrees from +x; hip flexion swings it forward (counter-clockwise).
        c.links.push_back(
            {l1, b.thigh.mass, b.thigh.comOffset, {QStringLiteral("hip"), -0.5 * kPi + hipLo, -0.5 * kPi + hipHi}});
        c.links.push_back({l2, b.shank.mass, b.shank.comOffset, {QStringLiteral("knee"), kneeLo, kneeHi}});
    }
    return std::make_shared<ChainModel>(c);
}

Eigen::Vector2d defaultTarget(IkChain chain)
{
    return chain == IkChain::RobotLeg ? Eigen::Vector2d(0.05, 0.02) : Eigen::Vector2d(0.06, 0.04);
}

}  // namespace

IkController::IkController(ProjectModel* model, QObject* parent)
    : QObject(parent)
    , m_model(model)
{
    connect(&m_solves, &SolveJobs::finished, this, &IkController::onSolved);
    connect(&m_solves, &SolveJobs::snapshot, this, &IkController::onSnapshot);
    connect(model, &ProjectModel::projectChanged, this, &IkController::onProjectChanged);
    connect(model, &ProjectModel::modeChanged, this, &IkController::onModeChanged);
    rebuildModel();
}

IkController::~IkController() = default;

void IkController::onProjectChanged(const ProjectChange& change)
{
    if (!change.ik)
        return;  // a walk-only edit leaves the playground as it is
    const bool wasStepping = m_stepping;
    if (change.robot) {
        rebuildModel();
    } else {
        newProblem();
        updateGoal();
    }
    if (m_model->mode() != DesignMode::Ik)
        return;  // solved when the playground is shown again (onModeChanged)
    if (wasStepping)
        startStepping();  // a new swarm with the new settings, shown before it moves
    else if (m_live)
        solve();
}

void IkController::onModeChanged(DesignMode mode)
{
    if (mode == DesignMode::Ik && !m_result)
        solve();
}

QString IkController::point() const
{
    return m_chain == IkChain::RobotLeg ? QStringLiteral("swing_foot") : QStringLiteral("tip");
}

void IkController::newProblem()
{
    ++m_problem;
    m_solves.cancel();  // whatever it still delivers was computed for the old problem
    m_tracing = m_stepping = false;
    m_result.reset();
    m_snapshot.reset();
    m_snapshots.clear();
}

void IkController::rebuildModel()
{
    const RobotDescription& robot = m_model->project().robot;
    if (!validate(robot).empty()) {
        m_ikModel.reset();
    } else if (m_chain == IkChain::RobotLeg) {
        if (robot.type == RobotType::Biped)
            m_ikModel = makeModel(robot, Side::Left);
        else
            m_ikModel = makeModel(robot);
    } else {
        m_ikModel = chainFor(m_chain, robot);
    }
    newProblem();
    m_trace.clear();
    updateGoal();
    Q_EMIT setupChanged();
}

void IkController::setChain(IkChain chain)
{
    if (chain == m_chain)
        return;
    m_chain = chain;
    m_target = defaultTarget(chain);
    rebuildModel();
    Q_EMIT targetChanged();
    solve();
}

void IkController::updateGoal()
{
    m_goal = IkGoal{};
    const bool robotPoint = m_ikModel && m_ikModel->pointIndex(point()) >= 0;
    m_goal.points.push_back({robotPoint ? point() : QStringLiteral("tip"), m_target});
    if (m_chain == IkChain::RobotLeg && robotPoint) {
        if (m_comGoal)
            m_goal.points.push_back({QStringLiteral("com"), m_comTarget});
        // As every frame of a walk is posed (walkFrameGoal): the torso upright and the swing sole level, with the
        // walk's weights; and, as a walk's first frame, a slight pull toward the crouch it starts in: of the poses
        // that reach the target, the swarm keeps a natural one (the pull never decides convergence).
        const IkGoal walk = walkFrameGoal(m_model->project().gait);
        m_goal.angles = walk.angles;
        m_goal.reference = walkStartPose();
        m_goal.referenceWeight = walk.referenceWeight;
    }
}

void IkController::setTarget(const Eigen::Vector2d& target)
{
    m_target = target;
    updateGoal();
    Q_EMIT targetChanged();
    if (m_live)
        solve();
}

void IkController::setLiveSolve(bool on)
{
    m_live = on;
    if (on && !m_result && !solving() && m_model->mode() == DesignMode::Ik)
        solve();
}

void IkController::moveTarget(const Eigen::Vector2d& from, const Eigen::Vector2d& to)
{
    m_model->undoStack()->push(new TargetMoveCommand(this, TargetMoveCommand::Point, from, to));
}

void IkController::setComGoal(bool on)
{
    if (on == m_comGoal)
        return;
    m_comGoal = on;
    newProblem();
    updateGoal();
    Q_EMIT setupChanged();
    solve();
}

void IkController::setComTarget(const Eigen::Vector2d& target)
{
    m_comTarget = target;
    updateGoal();
    Q_EMIT targetChanged();
    if (m_live && m_comGoal)
        solve();
}

void IkController::moveComTarget(const Eigen::Vector2d& from, const Eigen::Vector2d& to)
{
    m_model->undoStack()->push(new TargetMoveCommand(this, TargetMoveCommand::Com, from, to));
}

SolveRequest IkController::request() const
{
    SolveRequest r;
    r.model = m_ikModel;
    r.settings = m_model->project().gait.ik;
    r.goal = m_goal;
    r.from = m_model->revision();
    r.from.ikModel = m_problem;
    // From the last pose (a drag moves the leg, it does not jump to another branch of the solution), else from the
    // crouch a walk starts in.
    if (m_result && m_result->angles.size() == m_ikModel->dof() && m_result->angles.allFinite())
        r.warmStart = m_result->angles;
    else if (m_goal.reference.size() == m_ikModel->dof())
        r.warmStart = m_goal.reference;
    return r;
}

void IkController::solve()
{
    if (!m_ikModel) {
        Q_EMIT message(tr("The robot has errors: fix them in the robot panel before solving."));
        return;
    }
    m_stepping = false;
    m_tracing = false;
    m_snapshots.clear();
    m_solves.start(request());
    Q_EMIT solveStarted();
}

void IkController::startStepping()
{
    if (!m_ikModel)
        return;
    m_stepping = true;
    m_tracing = false;
    m_snapshots.clear();
    m_snapshot.reset();  // the last solve's swarm is not this one
    m_result.reset();
    SolveRequest r = request();
    r.stepped = true;
    r.settings.refine = false;  // the teaching view is the paper's swarm alone: refinement would end it at once
    r.warmStart.reset();        // and from a scattered start: seeded around the last pose, its best is there at once
    m_solves.start(r);
    Q_EMIT solveStarted();
}

void IkController::step()
{
    if (!m_stepping || !m_solves.pending())
        startStepping();
    else
        m_solves.step();
}

void IkController::run()
{
    if (m_stepping && m_solves.pending())
        m_solves.runFreely();
    else
        solve();
}

void IkController::pause()
{
    if (m_stepping)
        m_solves.pause();
}

void IkController::cancel()
{
    m_tracing = false;
    m_solves.stop();  // the partial best is worth showing
}

void IkController::onSnapshot(const JobTicket& t, const SwarmSnapshot& s)
{
    if (t.from.ikModel != m_problem)
        return;
    m_snapshot = s;
    m_snapshots.push_back(s);
    Q_EMIT snapshotChanged();
}

void IkController::onSolved(const JobTicket& t, const IkResult& r)
{
    if (t.from.ikModel != m_problem)
        return;  // computed for a model or goal that is no longer there
    m_result = r;
    m_resultRev = t.from.ikModel;
    if (r.status == StopReason::InvalidInput)
        Q_EMIT message(r.message);
    if (m_tracing) {
        if (r.status != StopReason::Cancelled && r.angles.size() > 0)
            m_trace.push_back(r.angles);
        nextTracePoint();
    } else {
        m_stepping = false;
    }
    Q_EMIT solveFinished();
}

Eigen::VectorXd IkController::pose() const
{
    if (m_result && m_result->angles.size() > 0)
        return m_result->angles;
    if (m_snapshot && m_snapshot->best.size() > 0)
        return m_snapshot->best;
    if (!m_ikModel)
        return {};
    if (m_goal.reference.size() == m_ikModel->dof())
        return m_goal.reference;
    return Eigen::VectorXd::Zero(m_ikModel->dof());
}

void IkController::adoptPose(const Eigen::VectorXd& q)
{
    if (m_chain != IkChain::RobotLeg) {
        m_chain = IkChain::RobotLeg;
        rebuildModel();
    }
    if (!m_ikModel || q.size() != m_ikModel->dof() || !q.allFinite()) {
        Q_EMIT message(tr("The captured pose has %1 angles; the robot has %2 joints")
                           .arg(q.size())
                           .arg(m_ikModel ? m_ikModel->dof() : 0));
        return;
    }
    m_solves.cancel();  // the solve in flight must not land over the captured pose
    m_stepping = m_tracing = false;
    const KinematicModel::Pose pose = m_ikModel->pose(q);
    m_target = pose.point(*m_ikModel, point());
    updateGoal();
    IkResult r;
    r.status = StopReason::Converged;  // the goal is where the captured foot is: reached by construction
    r.angles = q;
    r.com = pose.com();
    for (const PointTarget& t : m_goal.points)
        r.achieved.push_back(pose.point(*m_ikModel, t.point));
    m_result = r;
    m_resultRev = m_problem;
    m_snapshot.reset();
    Q_EMIT setupChanged();
    Q_EMIT targetChanged();
    Q_EMIT solveFinished();
    m_model->setMode(DesignMode::Ik);
}

void IkController::trace(TracePath path, int points)
{
    if (!m_ikModel || points < 2)
        return;
    m_trace.clear();
    m_tracePath.clear();
    const Eigen::Vector2d start =
        m_chain == IkChain::RobotLeg ? Eigen::Vector2d(-0.04, 0.0) : Eigen::Vector2d(-0.06, 0.02);
    const Eigen::Vector2d end = m_target;
    const double lift = m_model->project().gait.liftHeight;
    for (int i = 0; i < points; ++i) {
        const double s = double(i) / (points - 1);
        Eigen::Vector2d p = start + s * (end - start);
        if (path == TracePath::SwingArc)  // the walk's swing: minimum-jerk forward, a lift that peaks halfway
            p = {start.x() + (end.x() - start.x()) * minimumJerk(s),
                 start.y() + (end.y() - start.y()) * s +
                     lift * (s <= 0.5 ? minimumJerk(2 * s) : minimumJerk(2 - 2 * s))};
        m_tracePath.push_back(p);
    }
    m_traceNext = 0;
    m_tracing = true;
    m_stepping = false;
    nextTracePoint();
}

void IkController::nextTracePoint()
{
    if (m_traceNext >= m_tracePath.size()) {
        m_tracing = false;
        Q_EMIT message(tr("Trace: %1 poses").arg(m_trace.size()));
        return;
    }
    m_target = m_tracePath[m_traceNext++];
    updateGoal();
    Q_EMIT targetChanged();
    SolveRequest r = request();
    if (!m_trace.empty())
        r.warmStart = m_trace.back();  // each pose from the previous one, as the walk does
    m_solves.start(r);
}

void IkController::clearTrace()
{
    m_trace.clear();
    Q_EMIT solveFinished();
}

}  // namespace gs
