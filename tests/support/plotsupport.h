#pragma once
// Helpers of tst_plots: the walk and the solves the plots are tested on, data and pixel access.

#include "convergenceplot.h"
#include "gaitplots.h"
#include "ik/iksolver.h"
#include "io/projectfile.h"
#include "kinematics/chainmodel.h"
#include "qcustomplotinclude.h"

#include <QApplication>
#include <QImage>
#include <QSaveFile>

#include <cmath>

namespace gs::plotsupport {

inline const Gait& defaultWalk()
{
    static const Gait gait = [] {
        const Project p = defaultProject();
        GaitOutcome out = generateGait(p.robot, p.gait);
        if (!out.gait)
            qFatal("default walk: %s", qPrintable(out.error));
        return *out.gait;
    }();
    return gait;
}

/// `plots` at `size`, shown, holding `gait`, laid out (coordToPixel needs a replot's layout).
inline void showWalk(GaitPlots& plots, QSize size, const Gait& gait = defaultWalk())
{
    plots.resize(size);
    plots.show();
    plots.setGait(gait);
    plots.customPlot()->replot();
}

inline QVector<double> keysOf(const QCPGraph* g)
{
    QVector<double> k;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
        k.push_back(it->key);
    return k;
}

inline QVector<double> valuesOf(const QCPGraph* g)
{
    QVector<double> v;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
        v.push_back(it->value);
    return v;
}

/// Pixels of `image` within `tolerance` (per channel) of `colour`.
inline int countNear(const QImage& image, const QColor& colour, int tolerance = 24)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int y = 0; y < img.height(); ++y) {
        const QRgb* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x)
            if (std::abs(qRed(row[x]) - colour.red()) <= tolerance &&
                std::abs(qGreen(row[x]) - colour.green()) <= tolerance &&
                std::abs(qBlue(row[x]) - colour.blue()) <= tolerance)
                ++n;
    }
    return n;
}

inline QImage grabbed(QWidget& w)
{
    QApplication::processEvents();
    return w.grab().toImage();
}

/// The colour at a logical point of a grabbed widget (the image may be at a higher device pixel ratio).
inline QColor pixelAt(const QImage& image, QPointF logical)
{
    const double dpr = image.devicePixelRatio();
    return image.pixelColor(int(logical.x() * dpr), int(logical.y() * dpr));
}

inline QString save(const QImage& image, const QString& path)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return f.errorString();
    if (!image.save(&f, "PNG"))
        return QStringLiteral("PNG encoding failed");
    if (!f.commit())
        return f.errorString();
    return {};
}

inline QPalette darkPalette()
{
    QPalette p;
    p.setColor(QPalette::Window, QColor(32, 32, 32));
    p.setColor(QPalette::WindowText, QColor(230, 230, 230));
    p.setColor(QPalette::Base, QColor(30, 30, 30));
    p.setColor(QPalette::Text, QColor(225, 225, 225));
    p.setColor(QPalette::Button, QColor(45, 45, 45));
    p.setColor(QPalette::ButtonText, QColor(230, 230, 230));
    return p;
}

/// A solve of an arm's tip with every iteration's snapshot recorded, and where its swarm restarted.
struct RestartingSolve {
    IkResult result;
    std::vector<SwarmSnapshot> snapshots;  // every iteration's
    QVector<int> restartIterations;        // truth: where SwarmSnapshot::restarts increments
};

/// Arm links (length, mass, centre of mass offset, joint limits in radians): 0.3 m, 0.2 m and, with a wrist, 0.1 m.
inline RestartingSolve solveArm(double shoulderLo, double shoulderHi, double elbowLo, double elbowHi,
                                const IkSettings& s, Eigen::Vector2d target, bool wrist = false)
{
    ChainDescription c;
    c.links.push_back({0.3, 0.1, 0.15, {QStringLiteral("shoulder"), shoulderLo, shoulderHi}});
    c.links.push_back({0.2, 0.1, 0.10, {QStringLiteral("elbow"), elbowLo, elbowHi}});
    if (wrist)
        c.links.push_back({0.1, 0.05, 0.05, {QStringLiteral("wrist"), -0.5, 0.5}});
    IkSolver solver(std::make_shared<ChainModel>(c), s);
    IkGoal goal;
    goal.points.push_back({QStringLiteral("tip"), target});
    RestartingSolve out;
    PsoControl control;
    control.recordHistory = true;
    control.snapshotIntervalMs = 0.0;  // every iteration
    control.onSnapshot = [&](const SwarmSnapshot& snap) { out.snapshots.push_back(snap); };
    out.result = solver.solve(goal, control);
    int restarts = 0;
    for (const SwarmSnapshot& snap : out.snapshots) {
        if (snap.restarts > restarts)
            out.restartIterations.push_back(snap.iteration);
        restarts = snap.restarts;
    }
    return out;
}

/// Out of the limits' reach, short stalls: two restarts, never converges. The target (-0.45, 0) m is inside the
/// three-link arm's ring (0.45 m from its base, reach 0.6 m) but behind it, where a shoulder within +-2 rad cannot
/// turn the arm: nothing the solver proves up front (it proves out-of-reach goals of two joints exactly, and would
/// stop at once), so the swarm searches, stalls and restarts.
inline RestartingSolve restartingSolve()
{
    IkSettings s;
    s.refine = false;
    s.pso.particles = 12;
    s.pso.maxIterations = 160;
    s.pso.stallIterations = 12;
    s.pso.restarts = 4;
    s.pso.seed = 7;
    return solveArm(-2.0, 2.0, -2.5, 2.5, s, {-0.45, 0.0}, true);
}

/// Within reach, the elbow limited to one side: the IK defaults without refinement (ring, 50-iteration stalls,
/// 4 restarts) stall once in a limit corner, restart and converge (seed found by search).
inline RestartingSolve convergingSolve()
{
    IkSettings s;
    s.refine = false;
    s.pso.maxIterations = 800;
    s.pso.seed = 5;
    return solveArm(-1.6, 1.6, 0.0, 2.6, s, {0.4, 0.3});
}
}  // namespace gs::plotsupport
