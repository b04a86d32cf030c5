// The robot view's drawing (robotview.h): the grid, the walk's footprints and trails, the swarm, the robot and its
// ghosts, the joint ranges, the handles and the scale, in that order, each in world coordinates through toScreen().

#include "robotview.h"

#include "plotstyle.h"

#include <QPainter>
#include <QPainterPath>

#include <cmath>

namespace gs {

using plotstyle::mix;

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
    // A blue of the swarm's own, opaque: it stands out from the grid (grey) and the best (red).
    const QColor ghost = mix(QColor(40, 100, 220), palette().color(QPalette::Base), 0.45);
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

}  // namespace gs
