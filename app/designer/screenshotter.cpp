#include "screenshotter.h"

#include "mainwindow.h"
#include "pngfile.h"
#include "terminal/terminal.h"

#include <QCoreApplication>
#include <QDockWidget>
#include <QTextStream>

namespace gs {

Screenshotter::Screenshotter(MainWindow* window, const DesignerOptions& options, QObject* parent)
    : QObject(parent)
    , m_window(window)
    , m_options(options)
{
    m_limit.setSingleShot(true);
    connect(&m_limit, &QTimer::timeout, this, [this] {
        switch (m_stage) {
        case Stage::FirstResult: fail(tr("the first result did not come within 2 minutes")); break;
        case Stage::Swarm: fail(tr("the stepped swarm stopped moving (no iteration in 10 s)")); break;
        case Stage::Physics: fail(tr("the physics run did not end within 2 minutes")); break;
        default: break;
        }
    });
    IkController* ik = window->ik();
    WalkController* walk = window->walk();
    for (auto signal : {&IkController::solveFinished, &IkController::snapshotChanged})
        connect(ik, signal, this, &Screenshotter::advance);
    for (auto signal : {&WalkController::gaitFinished, &WalkController::simulationFinished})
        connect(walk, signal, this, &Screenshotter::advance);
}

void Screenshotter::start()
{
    m_window->resize(m_options.size);
    m_window->show();        // the first show lays the mode's docks out at this size
    if (m_options.viewOnly)  // the view takes the whole window: no docks beside it
        for (QDockWidget* d : m_window->findChildren<QDockWidget*>())
            d->hide();
    enter(Stage::FirstResult);
}

bool Screenshotter::firstResultReady() const
{
    const IkController* ik = m_window->ik();
    const WalkController* walk = m_window->walk();
    const bool walkDone = !walk->generating() && (walk->gait() || !walk->gaitError().isEmpty());
    const bool solveDone = !ik->solving() && (ik->result() || !ik->model());
    return walkDone && (solveDone || m_window->model()->mode() == DesignMode::Gait);
}

void Screenshotter::enter(Stage stage)
{
    m_stage = stage;
    switch (stage) {
    case Stage::FirstResult: m_limit.start(120000); break;
    case Stage::Swarm:
        m_limit.start(10000);
        m_window->ik()->startStepping();  // the initial swarm is iteration 0
        break;
    case Stage::Physics:
        m_limit.start(120000);
        m_window->walk()->simulate();
        break;
    case Stage::Render:
        m_limit.stop();
        if (m_options.frame >= 0)
            m_window->walk()->setCurrentFrame(m_options.frame);
        // The layouts of what changed (hidden docks, new results) are posted events: sent now, then one turn of the
        // event loop for the plots' queued replots, then the fit to the view's final size.
        QCoreApplication::sendPostedEvents();
        QTimer::singleShot(0, this, [this] {
            QCoreApplication::sendPostedEvents();
            m_window->view()->fit();
            QTimer::singleShot(0, this, &Screenshotter::render);
        });
        return;
    case Stage::Done: m_limit.stop(); return;
    }
    advance();
}

void Screenshotter::advance()
{
    switch (m_stage) {
    case Stage::FirstResult:
        if (firstResultReady())
            enter(m_options.swarm >= 0 ? Stage::Swarm : m_options.physics ? Stage::Physics : Stage::Render);
        return;
    case Stage::Swarm: {
        IkController* ik = m_window->ik();
        const std::vector<SwarmSnapshot>& seen = ik->snapshots();  // of this stepped solve alone
        const bool reached = !seen.empty() && seen.back().iteration >= m_options.swarm;
        if (reached || !ik->stepping()) {  // there, or converged before N iterations
            enter(m_options.physics ? Stage::Physics : Stage::Render);
        } else if (seen.size() > m_stepsAsked) {  // iteration k shown: ask for k + 1, once
            m_stepsAsked = seen.size();
            m_limit.start(10000);
            ik->step();
        }
        return;
    }
    case Stage::Physics:
        if (!m_window->walk()->simulating())
            enter(Stage::Render);
        return;
    default: return;
    }
}

void Screenshotter::render()
{
    const QImage image = (m_options.viewOnly ? m_window->view()->grab() : m_window->grab()).toImage();
    if (const QString e = savePngFile(image, m_options.screenshot); !e.isEmpty())  // the system's reason, old kept
        return fail(e);
    QTextStream(gs::terminal(stdout)) << "written     " << m_options.screenshot << " (" << image.width() << "x"
                                      << image.height() << ")\n";
    m_stage = Stage::Done;
    Q_EMIT finished(0);
}

void Screenshotter::fail(const QString& why)
{
    enter(Stage::Done);
    QTextStream(gs::terminal(stderr)) << "gaitswarm: " << why << '\n';
    Q_EMIT finished(2);
}

}  // namespace gs
