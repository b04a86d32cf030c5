// Randomized walks: 200 random valid projects (robot dimensions and limits, gait parameters, PSO settings drawn
// inside their documented ranges, seeded), each generated under a time bound and checked against independent
// truth: every frame marked converged is within tolerance by an independent forward kinematics
// (support/bipedfk.h), the stored report equals evaluateFrames()'s recomputation, and the files written read back
// identical. A failure prints the seed and the project file, so `gaitswarm-cli gait --project FILE` reproduces it.
//
// The draws cover the documented ranges where the work stays small (a handful of steps at up to 120 Hz, tens of
// particles): the full ranges of the work-making fields are measured apart (RELIABILITY.md).

#include "io/gaitfile.h"
#include "io/projectfile.h"
#include "io/robotfile.h"
#include "kinematics/modelfactory.h"
#include "kinematics/robotvalidation.h"
#include "support/bipedfk.h"

#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <chrono>
#include <random>
#include <thread>

using namespace gs;

namespace {

constexpr int kWalks = 200;
constexpr int kBatches = 8;
constexpr std::uint64_t kBaseSeed = 20261213;
constexpr double kWalkSeconds = 30.0;  ///< a walk taking longer is a hang

struct Draw {
    std::mt19937_64 rng;
    double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
    double logReal(double lo, double hi) { return std::exp(real(std::log(lo), std::log(hi))); }
    bool coin(double p = 0.5) { return real(0, 1) < p; }
};

constexpr double kDeg = M_PI / 180.0;

Project randomProject(Draw& d)
{
    Project p = defaultProject();
    p.name = QStringLiteral("random walk");
    BipedDescription& b = p.robot.biped;
    const double legScale = d.real(0.6, 2.0);
    b.thigh.length *= legScale * d.real(0.85, 1.15);
    b.shank.length *= legScale * d.real(0.85, 1.15);
    b.thigh.comOffset = b.thigh.length * d.real(0.2, 0.8);
    b.shank.comOffset = b.shank.length * d.real(0.2, 0.8);
    b.torso.length *= d.real(0.6, 1.5);
    b.torso.comOffset = b.torso.length * d.real(0.2, 0.8);
    for (Segment* s : {&b.torso, &b.thigh, &b.shank})
        s->mass *= d.real(0.5, 2.0);
    b.foot.mass *= d.real(0.5, 2.0);
    b.hip.minRad = d.real(-90, -30) * kDeg;
    b.hip.maxRad = d.real(45, 120) * kDeg;
    b.knee.minRad = d.real(-150, -100) * kDeg;
    b.knee.maxRad = d.real(0, 5) * kDeg;
    b.ankle.minRad = -d.real(30, 80) * kDeg;
    b.ankle.maxRad = d.real(30, 80) * kDeg;
    p.robot.name = QStringLiteral("random biped");
    p.robot.calibration.clear();  // servo ranges belong to a real robot; these limits are drawn

    GaitParameters& g = p.gait;
    g.steps = d.integer(1, 3);
    g.period = d.real(0.3, 1.2);
    g.stepLength = d.real(-0.3, 1.0) * 0.05 * legScale;
    g.doubleSupportRatio = d.real(0.1, 0.5);
    g.settle = d.real(0.1, 0.5);
    g.liftHeight = d.real(0.0, 0.02) * legScale;
    g.apexPhase = d.real(0.2, 0.8);
    g.rate = d.real(50, 120);
    g.torsoPitch = d.real(-8, 8) * kDeg;
    const auto model = makeModel(p.robot);
    const double standing = model->pose(Eigen::VectorXd::Zero(6)).com().y();
    g.comHeight = standing * d.real(0.8, 0.95);

    IkSettings& ik = g.ik;
    ik.tolerance = d.logReal(1e-6, 1e-3);
    ik.angleTolerance = d.logReal(1e-3, 0.5) * kDeg;
    ik.refine = d.coin(0.85);
    PsoSettings& s = ik.pso;
    s.particles = d.integer(6, 30);
    s.maxIterations = ik.refine ? d.integer(50, 1000) : d.integer(20, 200);
    s.topology = Topology(d.integer(0, 2));
    s.bounds = BoundHandling(d.integer(0, 2));
    switch (d.integer(0, 2)) {
    case 0:
        s.inertia = InertiaMode::Constant;
        s.w = d.real(0.3, 0.9);
        break;
    case 1: s.inertia = InertiaMode::Linear; break;
    default: s.useConstriction(); break;
    }
    s.ringNeighbours = d.integer(1, 4);
    s.seed = d.rng() >> 12;  // under 2^53
    s.warmFraction = d.real(0.0, 1.0);
    s.warmSpread = d.real(0.0, 0.3);
    s.excludeSelf = d.coin();
    s.localSearch = d.coin(0.3) ? d.real(0.0, 0.3) : 0.0;  // the swarm's own local search, now and then
    return p;
}

QString describe(std::uint64_t seed, const Project& p)
{
    return QStringLiteral("seed %1; reproduce with gaitswarm-cli gait --project FILE --out walk.json, FILE:\n%2")
        .arg(seed)
        .arg(QString::fromUtf8(QJsonDocument(projectToJson(p)).toJson(QJsonDocument::Indented)));
}

}  // namespace

class TestRandomWalks : public QObject {
    Q_OBJECT
private Q_SLOTS:
    /// Eight batches of 25 walks (each test function stays well inside Qt Test's 300 s watchdog under ASan).
    void randomValidProjectsWalkHonestly_data()
    {
        QTest::addColumn<int>("batch");
        for (int b = 0; b < kBatches; ++b)
            QTest::addRow("walks %d-%d", b * kWalks / kBatches, (b + 1) * kWalks / kBatches - 1) << b;
    }
    void randomValidProjectsWalkHonestly()
    {
        QFETCH(int, batch);
        QTemporaryDir dir;
        int walks = 0, redraws = 0, framesChecked = 0, converged = 0;
        double slowest = 0.0;
        // Seeds kBaseSeed + 1000 * batch + k: each batch draws its own walks, each walk its own generator.
        for (std::uint64_t seed = kBaseSeed + 1000 * std::uint64_t(batch); walks < kWalks / kBatches; ++seed) {
            Draw d{std::mt19937_64(seed)};
            const Project p = randomProject(d);
            if (!validate(p.robot).empty() || !p.gait.validateFor(p.robot).empty()) {
                ++redraws;  // a draw outside a cross-field rule: drawn again, counted
                if (redraws <= 3)
                    qInfo("redrawn: %s", qPrintable(formatErrors(validate(p.robot)) + u' ' +
                                                    formatErrors(p.gait.validateFor(p.robot))));
                QVERIFY2(redraws < kWalks / kBatches, "most draws are invalid: the generator is wrong");
                continue;
            }
            ++walks;
            const QString where = describe(seed, p);
            // The project file itself reads back to the same project.
            const ProjectLoad pl = parseProject(QJsonDocument(projectToJson(p)).toJson(), QStringLiteral("p.json"));
            QVERIFY2(pl.project && *pl.project == p, qPrintable(pl.error + u'\n' + where));

            std::stop_source stop;
            GaitControl control;
            control.stop = stop.get_token();
            const auto t0 = std::chrono::steady_clock::now();
            std::jthread watchdog([&](std::stop_token done) {
                while (!done.stop_requested()) {
                    if (std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(kWalkSeconds)) {
                        stop.request_stop();
                        return;
                    }
                    std::this_thread::sleep_for(std::chrono::milliseconds(20));
                }
            });
            const GaitOutcome o = generateGait(p.robot, p.gait, control);
            watchdog.request_stop();
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            slowest = std::max(slowest, seconds);
            QVERIFY2(o.gait, qPrintable(o.error + u'\n' + where));
            const Gait& g = *o.gait;
            QVERIFY2(!g.cancelled, qPrintable(QStringLiteral("over %1 s: a hang\n").arg(kWalkSeconds) + where));

            // Every converged frame within tolerance by the independent FK.
            const double tol = p.gait.ik.tolerance * (1 + 1e-9) + 1e-15;
            const double angleTol = p.gait.ik.angleTolerance * (1 + 1e-9) + 1e-15;
            for (size_t i = 0; i < g.frames.size(); ++i) {
                const GaitFrame& f = g.frames[i];
                ++framesChecked;
                if (f.status != StopReason::Converged)
                    continue;
                ++converged;
                const test::BipedPoints fk = test::bipedFk(p.robot.biped, f.stance == Side::Left, f.stanceX, f.angles);
                const double comErr = (fk.com - f.comRef).norm(), swingErr = (fk.swingFoot - f.swingRef).norm();
                const double torsoErr = std::abs(std::remainder(fk.torsoPitch - p.gait.torsoPitch, 2 * M_PI));
                const double soleErr = std::abs(fk.swingSole);
                QVERIFY2(comErr <= tol && swingErr <= tol && torsoErr <= angleTol && soleErr <= angleTol,
                         qPrintable(QStringLiteral("frame %1 marked converged: COM %2 m, swing %3 m off (tolerance %4 "
                                                   "m), torso %5, sole %6 rad off (tolerance %7)\n")
                                        .arg(i)
                                        .arg(comErr)
                                        .arg(swingErr)
                                        .arg(p.gait.ik.tolerance)
                                        .arg(torsoErr)
                                        .arg(soleErr)
                                        .arg(p.gait.ik.angleTolerance) +
                                    where));
            }
            // The stored report is evaluateFrames()'s, bit for bit (its wall time aside).
            std::vector<GaitFrame> again = g.frames;
            QualityReport report;
            evaluateFrames(g.robot, g.parameters, again, report);
            QualityReport stored = g.quality;
            stored.timeMs = 0.0;
            QVERIFY2(qualityToJson(report) == qualityToJson(stored), qPrintable(where));

            // Written and read back identical: the JSON (cross-checked on read), the CSV and its report, the project.
            const QString json = dir.filePath(QStringLiteral("walk.json")),
                          csv = dir.filePath(QStringLiteral("walk.csv"));
            QVERIFY2(saveGait(g, json).isEmpty() && saveGait(g, csv).isEmpty(), qPrintable(where));
            const GaitLoad l = loadGaitJson(json);
            QVERIFY2(l.gait, qPrintable(l.error.left(2000) + u'\n' + where));
            QVERIFY2(gaitToJson(*l.gait) == gaitToJson(g), qPrintable(QStringLiteral("JSON round trip\n") + where));
            QVERIFY2(gaitToCsv(*l.gait) == gaitToCsv(g), qPrintable(QStringLiteral("CSV of the read gait\n") + where));
            const QString projectPath = dir.filePath(QStringLiteral("walk.project.json"));
            QVERIFY(saveProjectFile(p, projectPath).isEmpty());
            const ProjectLoad back = loadProjectFile(projectPath);
            QVERIFY2(back.project && *back.project == p, qPrintable(back.error + u'\n' + where));
        }
        qInfo("%d walks (%d redrawn), %d frames, %d converged and checked by FK; slowest walk %.2f s", walks, redraws,
              framesChecked, converged, slowest);
        QVERIFY(converged > framesChecked / 2);  // the check checked something
    }
};

QTEST_GUILESS_MAIN(TestRandomWalks)
#include "tst_randomwalks.moc"
