#include "bipedpainter.h"

#include "kinematics/bipedmodel.h"

#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace gs {

namespace {

QPointF at(const QTransform& t, const Eigen::Vector2d& v) { return t.map(QPointF(v.x(), v.y())); }

void polyline(QPainter& p, const QTransform& t, const KinematicModel& m, const KinematicModel::Pose& pose,
              std::initializer_list<const char*> names)
{
    QPolygonF line;
    for (const char* n : names)
        line << at(t, pose.point(m, QString::fromLatin1(n)));
    p.drawPolyline(line);
}
}  // namespace

QTransform worldToPixels(double pixelsPerMetre, double x0, double left, double groundY)
{
    QTransform t;
    t.translate(left, groundY);
    t.scale(pixelsPerMetre, -pixelsPerMetre);
    t.translate(-x0, 0.0);
    return t;
}

void paintPose(QPainter& p, const KinematicModel& model, const KinematicModel::Pose& pose, const QTransform& world,
               const QColor& stance, const QColor& swing)
{
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    if (model.pointIndex(QStringLiteral("torso_top")) >= 0) {
        p.setPen(QPen(stance, 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        polyline(p, world, model, pose,
                 {"stance_toe", "stance_heel", "stance_foot", "stance_ankle", "stance_knee", "hip", "torso_top"});
        p.setPen(QPen(swing, 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        polyline(p, world, model, pose, {"hip", "swing_knee", "swing_ankle", "swing_foot", "swing_toe"});
        polyline(p, world, model, pose, {"swing_foot", "swing_heel"});
    } else {  // a chain: base, joints, tip in order
        p.setPen(QPen(stance, 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        QPolygonF line;
        for (int k = 0; k < model.comIndex(); ++k)
            line << at(world, pose.points[size_t(k)]);
        p.drawPolyline(line);
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(20, 20, 20));
    p.drawEllipse(at(world, pose.com()), 3.0, 3.0);
    p.restore();
}

namespace {

/// The upper part: each drawn frame in its own slot, centred on its COM, one scale for all, standing on `groundY`.
void paintFilmStrip(QPainter& p, const Gait& gait, int every, int w, int figureH, double groundY)
{
    const BipedDescription& b = gait.robot.biped;
    const double height = b.torso.length + b.thigh.length + b.shank.length + b.foot.ankleHeight;
    p.setPen(QPen(QColor(120, 120, 120), 1));
    p.drawLine(0, int(groundY), w, int(groundY));
    const int step = std::max(1, every);
    std::vector<size_t> shown;
    for (size_t i = 0; i < gait.frames.size(); i += size_t(step))
        shown.push_back(i);
    if (shown.back() != gait.frames.size() - 1)
        shown.push_back(gait.frames.size() - 1);
    const double slot = double(w - 20) / double(shown.size());
    const double ppm = std::min((figureH - 40) / (height * 1.05),
                                2.2 * slot / std::max(1e-6, b.foot.heel + b.foot.toe + b.thigh.length));
    for (size_t s = 0; s < shown.size(); ++s) {
        const GaitFrame& f = gait.frames[shown[s]];
        if (!f.angles.allFinite())
            continue;
        const BipedModel model(b, f.stance, {f.stanceX, 0.0});
        const QTransform world = worldToPixels(ppm, f.com.x(), 10 + (double(s) + 0.5) * slot, groundY);
        const bool ok = f.status == StopReason::Converged;
        paintPose(p, model, model.pose(f.angles), world, ok ? QColor(30, 90, 200) : QColor(220, 30, 30),
                  ok ? QColor(240, 140, 20) : QColor(220, 30, 30));
        p.setPen(QColor(90, 90, 90));
        p.drawText(QRectF(10 + double(s) * slot, groundY + 1, slot, 14), Qt::AlignCenter,
                   QString::number(f.time, 'f', 1));
    }
}

/// The lower part: x over time in `panel` (support polygon band, COM reference and achieved, ZMP).
void paintXOverTime(QPainter& p, const Gait& gait, const QRectF& panel)
{
    double xmin = 1e9, xmax = -1e9;
    for (const GaitFrame& f : gait.frames) {
        xmin = std::min(xmin, f.supportMin);
        xmax = std::max(xmax, f.supportMax);
    }
    const double t0 = gait.frames.front().time, t1 = std::max(t0 + 1e-9, gait.frames.back().time);
    const auto P = [&](double t, double x) {
        return QPointF(panel.left() + (t - t0) / (t1 - t0) * panel.width(),
                       panel.bottom() - (x - xmin) / std::max(1e-9, xmax - xmin) * panel.height());
    };
    QPolygonF band, comRef, com, zmp;
    for (const GaitFrame& f : gait.frames)
        band << P(f.time, f.supportMax);
    for (auto it = gait.frames.rbegin(); it != gait.frames.rend(); ++it)
        band << P(it->time, it->supportMin);
    for (const GaitFrame& f : gait.frames) {
        comRef << P(f.time, f.comRef.x());
        com << P(f.time, f.com.x());
        zmp << P(f.time, f.zmp);
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(200, 225, 200));
    p.drawPolygon(band);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(200, 40, 40), 1.2));
    p.drawPolyline(zmp);
    p.setPen(QPen(QColor(20, 20, 20), 2));
    p.drawPolyline(com);
    p.setPen(QPen(QColor(90, 90, 255), 1, Qt::DashLine));
    p.drawPolyline(comRef);
    p.setPen(QColor(60, 60, 60));
    p.drawRect(panel);
    p.drawText(
        QRectF(panel.left(), panel.bottom() + 2, panel.width(), 16), Qt::AlignCenter,
        QStringLiteral("time %1 .. %2 s: support polygon (green), COM x (black), reference (blue, dashed), ZMP (red)")
            .arg(t0, 0, 'f', 1)
            .arg(t1, 0, 'f', 1));
}

}  // namespace

QImage renderGait(const Gait& gait, QSize size, int every)
{
    QImage img(size, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::white);
    if (gait.frames.empty())
        return img;
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    const int w = size.width(), h = size.height();
    const int figureH = int(h * 0.62);
    paintFilmStrip(p, gait, every, w, figureH, figureH - 10);
    paintXOverTime(p, gait, QRectF(50, figureH + 20, w - 70, h - figureH - 45));
    const QualityReport& q = gait.quality;
    p.drawText(QRectF(10, 4, w - 20, 18), Qt::AlignLeft,
               QStringLiteral("%1: %2 steps, %3 frames, %4 not converged, %5 unstable, min COM margin %6 mm")
                   .arg(gait.robot.name)
                   .arg(gait.parameters.steps)
                   .arg(q.frames)
                   .arg(q.framesNotConverged)
                   .arg(q.framesUnstable)
                   .arg(q.minComMargin * 1000.0, 0, 'f', 1));
    return img;
}

}  // namespace gs
