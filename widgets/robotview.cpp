#include "robotview.h"

#include "base/units.h"
#include "kinematics/bipedmodel.h"
#include "plotstyle.h"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace gs {

namespace {
constexpr int kArcSamples = 25;
constexpr double kHandleRadius = 9.0;  // px

QColor mix(const QColor& a, const QColor& b, double t)
{
    return QColor::fromRgbF(float(a.redF() * (1 - t) + b.redF() * t), float(a.greenF() * (1 - t) + b.greenF() * t),
                            float(a.blueF() * (1 - t) + b.blueF() * t));
}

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

void RobotView::paintEvent(QPaintEvent*)
{
    if (!m_fitted && width() > 0)
        fit();
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().color(QPalette::Base));
    drawGrid(p);
    drawWalk(p);
    if (m_showWorkspace) {
        p.setPen(Qt::NoPen);
        QColor c = palette().color(QPalette::Highlight);
        c.setAlphaF(0.18f);
        p.setBrush(c);
        for (const Eigen::Vector2d& w : m_workspace)
            p.drawEllipse(toScreen(w), 1.6, 1.6);
    }
    const QColor text = palette().color(QPalette::Text);
    for (const KinematicModel::Pose& t : m_trace)
        drawRobot(p, t, mix(QColor(30, 90, 200), palette().color(QPalette::Base), 0.55),
                  mix(QColor(240, 140, 20), palette().color(QPalette::Base), 0.55), 1.2);
    if (m_showSwarm)
        drawSwarm(p);
    if (m_ghost) {  // the simulated robot, green and see-through, under the plan
        const QColor sim(40, 160, 90, 170);
        drawRobot(p, *m_ghost, sim, sim, 5.0);
        p.setPen(Qt::NoPen);
        p.setBrush(sim);
        p.drawEllipse(toScreen(m_ghost->com()), 4.0, 4.0);
    }
    if (m_pose) {
        drawRobot(p, *m_pose, QColor(30, 90, 200), QColor(240, 140, 20), 3.0);
        if (m_showLimits)
            drawJoints(p);
        // The COM and its projection on the floor.
        const QPointF com = toScreen(m_pose->com());
        p.setPen(QPen(text, 1, Qt::DotLine));
        p.drawLine(com, toScreen({m_pose->com().x(), 0.0}));
        p.setPen(Qt::NoPen);
        p.setBrush(text);
        p.drawEllipse(com, 4.5, 4.5);
        p.setBrush(palette().color(QPalette::Base));
        p.drawPie(QRectF(com - QPointF(4.5, 4.5), QSizeF(9, 9)), 0, 90 * 16);
        p.drawPie(QRectF(com - QPointF(4.5, 4.5), QSizeF(9, 9)), 180 * 16, 90 * 16);
    }
    drawHandles(p);
    drawScale(p);
}

void RobotView::drawGrid(QPainter& p) const
{
    // A light grid every 10 mm (50 mm stronger), the floor at y = 0.
    const QColor base = palette().color(QPalette::Base), text = palette().color(QPalette::Text);
    const Eigen::Vector2d a = toWorld({0, double(height())}), b = toWorld({double(width()), 0});
    const double step = m_scale * 0.01 < 8 ? 0.05 : 0.01;
    for (double x = std::floor(a.x() / step) * step; x <= b.x(); x += step) {
        const bool major = std::abs(std::remainder(x, 0.05)) < 1e-9;
        p.setPen(QPen(mix(base, text, major ? 0.14 : 0.06), 1));
        p.drawLine(toScreen({x, a.y()}), toScreen({x, b.y()}));
    }
    for (double y = std::floor(a.y() / step) * step; y <= b.y(); y += step) {
        const bool major = std::abs(std::remainder(y, 0.05)) < 1e-9;
        p.setPen(QPen(mix(base, text, major ? 0.14 : 0.06), 1));
        p.drawLine(toScreen({a.x(), y}), toScreen({b.x(), y}));
    }
    p.setPen(QPen(mix(base, text, 0.6), 2));
    p.drawLine(QPointF(0, toScreen({0, 0}).y()), QPointF(width(), toScreen({0, 0}).y()));
}

void RobotView::drawWalk(QPainter& p) const
{
    if (!m_walk || m_walk->frames.empty())
        return;
    const std::vector<GaitFrame>& frames = m_walk->frames;
    const int cur = std::clamp(m_frame, 0, int(frames.size()) - 1);
    const GaitFrame& f = frames[size_t(cur)];
    const double floorY = toScreen({0, 0}).y();
    // The support polygon now, as a green band on the floor; the ZMP as a red mark on it.
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(60, 170, 80, 110));
    p.drawRect(QRectF(QPointF(toScreen({f.supportMin, 0}).x(), floorY - 4),
                      QPointF(toScreen({f.supportMax, 0}).x(), floorY + 4)));
    QPolygonF comRef, com, swing, swingRef, zmp;
    for (const GaitFrame& g : frames) {
        comRef << toScreen(g.comRef);
        com << toScreen(g.com);
        swing << toScreen(g.swing);
        swingRef << toScreen(g.swingRef);
        zmp << toScreen({g.zmp, 0.0});
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(90, 90, 255), 1.2, Qt::DashLine));
    p.drawPolyline(comRef);
    p.setPen(QPen(palette().color(QPalette::Text), 1.4));
    p.drawPolyline(com);
    p.setPen(QPen(QColor(240, 140, 20, 150), 1.2, Qt::DashLine));
    p.drawPolyline(swingRef);
    p.setPen(QPen(QColor(200, 40, 40, 150), 1));
    p.drawPolyline(zmp);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(200, 40, 40));
    p.drawEllipse(toScreen({f.zmp, 0.0}), 3.5, 3.5);
    // Frames that did not converge or are unstable: red marks on the COM path.
    p.setBrush(QColor(220, 30, 30));
    for (const GaitFrame& g : frames)
        if (g.status != StopReason::Converged || !g.stable())
            p.drawEllipse(toScreen(g.com), 2.5, 2.5);
}

void RobotView::drawSwarm(QPainter& p) const
{
    if (!m_swarm || m_swarm->pointsX.cols() == 0 || !m_model || m_swarm->pointsX.rows() != m_model->pointNames().size())
        return;
    const auto lines = skeleton();
    // 13% of the text colour over the background, opaque.
    const QColor ghost = plotstyle::mix(palette().color(QPalette::Text), palette().color(QPalette::Base), 0.87);
    // Every particle's segments in one opaque, 1 px drawLines() call: translucent ghosts made the raster engine blend
    // (and hand to its thread pool) span by span, 31 ms a frame for 200 particles against 5.7 ms now (BENCHMARKS.md).
    QVector<QLineF> segments;
    segments.reserve(qsizetype(m_swarm->pointsX.cols()) * 12);
    for (Eigen::Index i = 0; i < m_swarm->pointsX.cols(); ++i)
        for (const auto& line : lines)
            for (size_t k = 1; k < line.size(); ++k)
                if (line[k - 1] >= 0 && line[k] >= 0)
                    segments.push_back(
                        QLineF(toScreen({m_swarm->pointsX(line[k - 1], i), m_swarm->pointsY(line[k - 1], i)}),
                               toScreen({m_swarm->pointsX(line[k], i), m_swarm->pointsY(line[k], i)})));
    p.setPen(QPen(ghost, 0));
    p.setBrush(Qt::NoBrush);
    p.drawLines(segments);
    // The swarm's best, strong, in red (the paper's Fig. 5).
    if (m_swarm->bestPointsX.size() == m_swarm->pointsX.rows())
        for (const auto& line : lines) {
            QPolygonF poly;
            for (int r : line)
                if (r >= 0)
                    poly << toScreen({m_swarm->bestPointsX[r], m_swarm->bestPointsY[r]});
            p.setPen(QPen(QColor(215, 40, 40), 2.2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            p.drawPolyline(poly);
        }
}

void RobotView::drawRobot(QPainter& p, const KinematicModel::Pose& pose, const QColor& a, const QColor& b,
                          double width) const
{
    const auto lines = skeleton();
    for (size_t l = 0; l < lines.size(); ++l) {
        QPolygonF poly;
        for (int r : lines[l])
            if (r >= 0)
                poly << toScreen(pose.points[size_t(r)]);
        p.setPen(QPen(l == 0 ? a : b, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.drawPolyline(poly);
    }
}

void RobotView::drawJoints(QPainter& p) const
{
    const QColor text = palette().color(QPalette::Text);
    for (const JointMark& j : m_joints) {
        const QPointF c = toScreen(j.centre);
        const double r = 22.0;
        QPainterPath wedge(c);
        for (const Eigen::Vector2d& d : j.arc)
            wedge.lineTo(c + QPointF(d.x() * r, -d.y() * r));
        wedge.closeSubpath();
        QColor fill = palette().color(QPalette::Highlight);
        fill.setAlphaF(0.16f);
        p.setPen(Qt::NoPen);
        p.setBrush(fill);
        p.drawPath(wedge);
        // Near a limit (within 2 degrees): the mark turns red.
        const bool atLimit = j.angle <= j.minRad + degToRad(2) || j.angle >= j.maxRad - degToRad(2);
        p.setPen(QPen(atLimit ? QColor(220, 30, 30) : text, 1.4));
        p.drawLine(c, c + QPointF(j.now.x() * (r + 4), -j.now.y() * (r + 4)));
        p.setPen(QPen(text, 1.2));
        p.setBrush(palette().color(QPalette::Base));
        p.drawEllipse(c, 3.5, 3.5);
    }
}

void RobotView::drawHandles(QPainter& p) const
{
    const auto draw = [&](const std::optional<Eigen::Vector2d>& at, const QColor& c, const QString& label) {
        if (!at)
            return;
        const QPointF s = toScreen(*at);
        p.setPen(QPen(c, 2));
        p.setBrush(QColor(c.red(), c.green(), c.blue(), 60));
        p.drawEllipse(s, kHandleRadius, kHandleRadius);
        p.drawLine(s - QPointF(kHandleRadius + 4, 0), s + QPointF(kHandleRadius + 4, 0));
        p.drawLine(s - QPointF(0, kHandleRadius + 4), s + QPointF(0, kHandleRadius + 4));
        p.setPen(palette().color(QPalette::Text));
        p.drawText(
            s + QPointF(kHandleRadius + 6, -kHandleRadius),
            QStringLiteral("%1 (%2, %3) mm").arg(label).arg(at->x() * 1000, 0, 'f', 1).arg(at->y() * 1000, 0, 'f', 1));
    };
    draw(m_target, QColor(30, 160, 60), tr("target"));
    draw(m_com, QColor(150, 60, 200), tr("COM"));
}

void RobotView::drawScale(QPainter& p) const
{
    // A scale bar of a round length, bottom left, and the cursor's position in mm, bottom right.
    const QColor text = palette().color(QPalette::Text);
    double len = 0.001;
    for (double c : {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0})
        if (c * m_scale <= 120)
            len = c;
    const QPointF a(12, height() - 14), b(12 + len * m_scale, height() - 14);
    p.setPen(QPen(text, 2));
    p.drawLine(a, b);
    p.drawLine(a - QPointF(0, 4), a + QPointF(0, 4));
    p.drawLine(b - QPointF(0, 4), b + QPointF(0, 4));
    p.drawText(QPointF(a.x(), a.y() - 6), QStringLiteral("%1 mm").arg(len * 1000, 0, 'g', 3));
    const QString where =
        QStringLiteral("x %1 mm, y %2 mm").arg(m_cursor.x() * 1000, 0, 'f', 1).arg(m_cursor.y() * 1000, 0, 'f', 1);
    p.drawText(QRectF(0, height() - 22, width() - 10, 18), Qt::AlignRight | Qt::AlignVCenter, where);
}

// ---- interaction ----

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
                                   tr("%1: %2° (limits %3° … %4°)")
                                       .arg(j.name)
                                       .arg(radToDeg(j.angle), 0, 'f', 1)
                                       .arg(radToDeg(j.minRad), 0, 'f', 1)
                                       .arg(radToDeg(j.maxRad), 0, 'f', 1),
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
