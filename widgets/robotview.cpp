#include "robotview.h"

#include "base/units.h"
#include "kinematics/bipedmodel.h"
#include "plaintext.h"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace gs {

namespace {
constexpr int kArcSamples = 25;

/// For each joint: the point it turns about and the point it moves (the next one along the chain from the root).
std::vector<std::pair<int, int>> jointGeometry(const KinematicModel& m)
{
    std::vector<std::pair<int, int>> g;
    const auto at = [&](const char* name) { return m.pointIndex(QLatin1String(name)); };
    if (const auto* b = dynamic_cast<const BipedModel*>(&m)) {
        const bool leftStance = b->stance() == Side::Left;
        for (const bool left : {true, false}) {
            if (left == leftStance) {
                g.push_back({at("hip"), at("torso_top")});
                g.push_back({at("stance_knee"), at("hip")});
                g.push_back({at("stance_ankle"), at("stance_knee")});
            } else {
                g.push_back({at("hip"), at("swing_knee")});
                g.push_back({at("swing_knee"), at("swing_ankle")});
                g.push_back({at("swing_ankle"), at("swing_toe")});
            }
        }
        return g;
    }
    for (int j = 0; j < m.dof(); ++j)  // a chain: joint j at point j + 1, its link ends at point j + 2
        g.push_back({j + 1, j + 2});
    return g;
}
}  // namespace

RobotView::RobotView(QWidget* parent)
    : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(240, 180);
}

void RobotView::setModel(std::shared_ptr<const KinematicModel> model)
{
    if (model == m_model)
        return;
    m_model = std::move(model);
    m_swarm.reset();
    m_trace.clear();
    recomputePose();
    recomputeWorkspace();
    update();
}

void RobotView::setPose(const Eigen::VectorXd& q)
{
    m_q = q;
    recomputePose();
    update();
}

void RobotView::setSwarm(std::optional<SwarmSnapshot> snapshot)
{
    m_swarm = std::move(snapshot);
    update();
}

void RobotView::setTrace(std::vector<Eigen::VectorXd> poses)
{
    m_trace.clear();
    if (m_model)
        for (const Eigen::VectorXd& q : poses)
            if (q.size() == m_model->dof())
                m_trace.push_back(m_model->pose(q));
    update();
}

void RobotView::setTarget(std::optional<Eigen::Vector2d> target)
{
    m_target = target;
    update();
}

void RobotView::setComTarget(std::optional<Eigen::Vector2d> target)
{
    m_com = target;
    update();
}

void RobotView::setWalk(std::optional<Gait> gait, int frame)
{
    m_walk = std::move(gait);
    m_frame = frame;
    update();
}

void RobotView::setFrame(int frame)
{
    m_frame = frame;
    update();
}

void RobotView::setGhost(std::optional<KinematicModel::Pose> pose)
{
    m_ghost = std::move(pose);
    update();
}

void RobotView::setShowLimits(bool on)
{
    m_showLimits = on;
    update();
}

void RobotView::setShowWorkspace(bool on)
{
    m_showWorkspace = on;
    recomputeWorkspace();
    update();
}

void RobotView::setShowSwarm(bool on)
{
    m_showSwarm = on;
    update();
}

void RobotView::recomputePose()
{
    m_pose.reset();
    m_joints.clear();
    if (!m_model || m_q.size() != m_model->dof() || !m_q.allFinite())
        return;
    m_pose = m_model->pose(m_q);
    // Each joint's range as the directions its moved segment takes over [min, max], one batch per joint.
    const auto geometry = jointGeometry(*m_model);
    BatchWorkspace ws;
    m_model->prepare(ws, kArcSamples);
    Eigen::MatrixXd Q(m_model->dof(), kArcSamples);
    for (int j = 0; j < m_model->dof(); ++j) {
        const JointInfo& info = m_model->joints()[size_t(j)];
        const auto [c, mv] = geometry[size_t(j)];
        if (c < 0 || mv < 0)
            continue;
        for (int k = 0; k < kArcSamples; ++k) {
            Q.col(k) = m_q;
            Q(j, k) = info.minRad + (info.maxRad - info.minRad) * k / (kArcSamples - 1);
        }
        m_model->evaluate(Q, ws);
        JointMark mark;
        mark.name = info.name;
        mark.centre = m_pose->points[size_t(c)];
        for (int k = 0; k < kArcSamples; ++k)
            mark.arc.push_back(Eigen::Vector2d(ws.px(mv, k) - ws.px(c, k), ws.py(mv, k) - ws.py(c, k)).normalized());
        mark.now = (m_pose->points[size_t(mv)] - mark.centre).normalized();
        mark.angle = m_q[j];
        mark.minRad = info.minRad;
        mark.maxRad = info.maxRad;
        m_joints.push_back(mark);
    }
}

void RobotView::recomputeWorkspace()
{
    m_workspace.clear();
    if (!m_showWorkspace || !m_model)
        return;
    // The moved point's reachable set: a grid over the joints that move it, the others at the current pose (or 0).
    const Eigen::VectorXd q0 = m_q.size() == m_model->dof() ? m_q : Eigen::VectorXd::Zero(m_model->dof());
    std::vector<int> joints;
    int point = m_model->pointIndex(QStringLiteral("tip"));
    if (const auto* b = dynamic_cast<const BipedModel*>(m_model.get())) {
        const int first = b->stance() == Side::Left ? 3 : 0;
        joints = {first, first + 1};
        point = m_model->pointIndex(QStringLiteral("swing_foot"));
    } else {
        for (int j = 0; j < std::min(2, m_model->dof()); ++j)
            joints.push_back(j);
    }
    if (point < 0 || joints.empty())
        return;
    const int n = 48, count = joints.size() == 2 ? n * n : n;
    Eigen::MatrixXd Q = q0.replicate(1, count);
    for (int k = 0; k < count; ++k)
        for (size_t a = 0; a < joints.size(); ++a) {
            const JointInfo& info = m_model->joints()[size_t(joints[a])];
            const int i = a == 0 ? k % n : k / n;
            Q(joints[a], k) = info.minRad + (info.maxRad - info.minRad) * i / (n - 1);
        }
    BatchWorkspace ws;
    m_model->prepare(ws, count);
    m_model->evaluate(Q, ws);
    for (int k = 0; k < count; ++k)
        m_workspace.emplace_back(ws.px(point, k), ws.py(point, k));
}

std::vector<std::vector<int>> RobotView::skeleton() const
{
    std::vector<std::vector<int>> lines;
    if (!m_model)
        return lines;
    const auto rows = [&](std::initializer_list<const char*> names) {
        std::vector<int> r;
        for (const char* n : names)
            r.push_back(m_model->pointIndex(QLatin1String(n)));
        return r;
    };
    if (m_model->pointIndex(QStringLiteral("torso_top")) >= 0) {
        lines.push_back(
            rows({"stance_toe", "stance_heel", "stance_foot", "stance_ankle", "stance_knee", "hip", "torso_top"}));
        lines.push_back(rows({"hip", "swing_knee", "swing_ankle", "swing_foot", "swing_toe"}));
        lines.push_back(rows({"swing_foot", "swing_heel"}));
    } else {
        std::vector<int> chain;
        for (int k = 0; k < m_model->comIndex(); ++k)
            chain.push_back(k);
        lines.push_back(chain);
    }
    return lines;
}

// ---- coordinates ----

QPointF RobotView::toScreen(const Eigen::Vector2d& w) const
{
    return {width() / 2.0 + (w.x() - m_origin.x()) * m_scale, height() / 2.0 - (w.y() - m_origin.y()) * m_scale};
}

Eigen::Vector2d RobotView::toWorld(const QPointF& s) const
{
    return {m_origin.x() + (s.x() - width() / 2.0) / m_scale, m_origin.y() - (s.y() - height() / 2.0) / m_scale};
}

void RobotView::fit()
{
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    const auto take = [&](const Eigen::Vector2d& p) {
        if (p.allFinite()) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    };
    if (m_pose)
        for (const Eigen::Vector2d& p : m_pose->points)
            take(p);
    if (m_swarm)
        for (Eigen::Index r = 0; r < m_swarm->bestPointsX.size(); ++r)
            take({m_swarm->bestPointsX[r], m_swarm->bestPointsY[r]});
    for (const KinematicModel::Pose& t : m_trace)
        for (const Eigen::Vector2d& p : t.points)
            take(p);
    if (m_target)
        take(*m_target);
    if (m_com)
        take(*m_com);
    if (m_walk)
        for (const GaitFrame& f : m_walk->frames) {
            take({f.supportMin, 0.0});
            take({f.supportMax, 0.0});
        }
    take({0.0, 0.0});  // the floor's origin stays in view
    if (!(hi.x() >= lo.x()))
        return;
    const Eigen::Vector2d size = (hi - lo).cwiseMax(Eigen::Vector2d(0.05, 0.05));
    m_scale = std::min(width() / (size.x() * 1.3), height() / (size.y() * 1.3));
    m_origin = 0.5 * (lo + hi);
    m_fitted = true;
    update();
}

void RobotView::resizeEvent(QResizeEvent*)
{
    if (!m_fitted)
        fit();
}

// ---- painting ----

std::optional<Eigen::Vector2d> RobotView::handlePosition(Handle h) const
{
    return h == Handle::Target ? m_target : h == Handle::Com ? m_com : std::nullopt;
}

RobotView::Handle RobotView::handleAt(const QPointF& s) const
{
    for (const Handle h : {Handle::Target, Handle::Com})
        if (const auto at = handlePosition(h); at && QLineF(toScreen(*at), s).length() <= kHandleRadius + 4)
            return h;
    return Handle::None;
}

void RobotView::mousePressEvent(QMouseEvent* e)
{
    setFocus();
    if (e->button() == Qt::MiddleButton || (e->button() == Qt::LeftButton && m_space)) {
        m_panning = true;
        m_panFrom = e->position();
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (e->button() != Qt::LeftButton)
        return;
    m_drag = handleAt(e->position());
    if (m_drag != Handle::None) {
        m_dragFrom = m_dragAt = *handlePosition(m_drag);
        setCursor(Qt::SizeAllCursor);
    }
}

void RobotView::mouseMoveEvent(QMouseEvent* e)
{
    m_cursor = toWorld(e->position());
    Q_EMIT cursorMoved(m_cursor);
    if (m_panning) {
        const QPointF d = e->position() - m_panFrom;
        m_panFrom = e->position();
        m_origin -= Eigen::Vector2d(d.x() / m_scale, -d.y() / m_scale);
        update();
        return;
    }
    if (m_drag != Handle::None && (e->buttons() & Qt::LeftButton)) {
        Eigen::Vector2d w = m_cursor;
        if (m_drag == Handle::Com && m_comVerticalOnly)
            w.x() = m_dragFrom.x();
        m_dragAt = w;
        if (m_drag == Handle::Target)
            m_target = w;
        else
            m_com = w;
        Q_EMIT handleMoved(m_drag, w);
        update();
        return;
    }
    setCursor(handleAt(e->position()) != Handle::None ? Qt::OpenHandCursor
                                                      : (m_space ? Qt::OpenHandCursor : Qt::CrossCursor));
    update();  // the cursor readout
}

void RobotView::mouseReleaseEvent(QMouseEvent* e)
{
    if (m_panning && (e->button() == Qt::MiddleButton || e->button() == Qt::LeftButton)) {
        m_panning = false;
        unsetCursor();
        return;
    }
    if (e->button() == Qt::LeftButton && m_drag != Handle::None) {
        const Handle h = m_drag;
        m_drag = Handle::None;
        unsetCursor();
        if (m_dragAt != m_dragFrom)
            Q_EMIT handleReleased(h, m_dragFrom, m_dragAt);
    }
}

void RobotView::wheelEvent(QWheelEvent* e)
{
    // Zoom about the cursor: the world point under it stays under it.
    const Eigen::Vector2d before = toWorld(e->position());
    const double factor = std::pow(1.0015, e->angleDelta().y());
    m_scale = std::clamp(m_scale * factor, 20.0, 200000.0);
    m_origin += before - toWorld(e->position());
    m_fitted = true;
    update();
    e->accept();
}

void RobotView::keyPressEvent(QKeyEvent* e)
{
    if (e->key() == Qt::Key_F && e->modifiers() == Qt::NoModifier) {
        fit();
        return;
    }
    if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
        m_space = true;
        setCursor(Qt::OpenHandCursor);
        return;
    }
    QWidget::keyPressEvent(e);
}

void RobotView::keyReleaseEvent(QKeyEvent* e)
{
    if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
        m_space = false;
        unsetCursor();
        return;
    }
    QWidget::keyReleaseEvent(e);
}

bool RobotView::event(QEvent* e)
{
    if (e->type() == QEvent::ToolTip) {
        const auto* help = static_cast<QHelpEvent*>(e);
        for (const JointMark& j : m_joints)
            if (QLineF(toScreen(j.centre), help->pos()).length() <= 8) {
                QToolTip::showText(help->globalPos(),
                                   plainToolTip(tr("%1: %2° (limits %3° … %4°)")
                                                    .arg(j.name)
                                                    .arg(radToDeg(j.angle), 0, 'f', 1)
                                                    .arg(radToDeg(j.minRad), 0, 'f', 1)
                                                    .arg(radToDeg(j.maxRad), 0, 'f', 1)),
                                   this);
                return true;
            }
        QToolTip::hideText();
        e->ignore();
        return true;
    }
    return QWidget::event(e);
}

}  // namespace gs
