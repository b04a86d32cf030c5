#include "robotlinkpanel.h"

#include "link/linkprotocol.h"
#include "plaintext.h"
#include "walkcontroller.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTime>
#include <QVBoxLayout>

namespace gs {

RobotLinkPanel::RobotLinkPanel(WalkController* walk, QWidget* parent)
    : QWidget(parent)
    , m_walk(walk)
    , m_port(new QComboBox)
    , m_baud(new QComboBox)
    , m_protocol(new QComboBox)
    , m_connect(new QPushButton(tr("Connect")))
    , m_play(new QPushButton(tr("Play")))
    , m_pause(new QPushButton(tr("Pause")))
    , m_stop(new QPushButton(tr("Stop")))
    , m_estop(new QPushButton(tr("EMERGENCY STOP")))
    , m_capture(new QPushButton(tr("Capture pose")))
    , m_refresh(new QPushButton(tr("↻")))
    , m_speed(new QDoubleSpinBox)
    , m_loops(new QSpinBox)
    , m_live(new QCheckBox(tr("Live: send the pose as it is dragged")))
    , m_state(plainLabel())
    , m_log(new QPlainTextEdit)
{
    configureWidgets();
    layOutWidgets();
    connectSignals();
    refreshPorts();
    onState(LinkState::Closed);
}

void RobotLinkPanel::configureWidgets()
{
    m_port->setEditable(true);
    m_port->setToolTip(tr("The serial port: pick one, or type a path (/dev/ttyUSB0, COM3, a pseudo-terminal)"));
    m_port->setObjectName(QStringLiteral("linkPort"));
    m_refresh->setToolTip(tr("List the serial ports again"));
    m_refresh->setMaximumWidth(32);
    for (const QString& name : protocolNames())
        m_protocol->addItem(name);
    m_protocol->setCurrentText(QStringLiteral("dxl1"));  // the built-in robot's AX-12A servos
    m_baud->setEditable(true);
    m_baud->addItems({tr("default"), QStringLiteral("9600"), QStringLiteral("57600"), QStringLiteral("115200"),
                      QStringLiteral("1000000")});
    m_baud->setToolTip(tr("Baud rate; 'default' is the protocol's factory setting"));
    m_speed->setRange(0.1, 10.0);
    m_speed->setValue(1.0);
    m_speed->setSuffix(QStringLiteral("x"));
    m_speed->setSingleStep(0.1);
    m_loops->setRange(1, 1000);
    m_estop->setObjectName(QStringLiteral("emergencyStop"));
    m_estop->setMinimumHeight(48);
    m_estop->setStyleSheet(QStringLiteral("QPushButton { background: #c81e1e; color: white; font-weight: bold; }"));
    m_estop->setToolTip(
        tr("Ahead of anything queued: torque off (Dynamixel) or the last pose held (Shift+Esc). Keep a hardware "
           "cut-off within reach too"));
    m_log->setReadOnly(true);
    m_log->setMaximumBlockCount(2000);
    m_log->setObjectName(QStringLiteral("linkLog"));
}

void RobotLinkPanel::layOutWidgets()
{
    auto* portRow = new QHBoxLayout;
    portRow->addWidget(m_port, 1);
    portRow->addWidget(m_refresh);
    auto* form = new QFormLayout;
    form->addRow(tr("Port"), portRow);
    form->addRow(tr("Baud"), m_baud);
    form->addRow(tr("Protocol"), m_protocol);
    auto* playRow = new QHBoxLayout;
    playRow->addWidget(m_play);
    playRow->addWidget(m_pause);
    playRow->addWidget(m_stop);
    auto* optRow = new QHBoxLayout;
    optRow->addWidget(new QLabel(tr("Speed")));
    optRow->addWidget(m_speed);
    optRow->addWidget(new QLabel(tr("Loops")));
    optRow->addWidget(m_loops);
    auto* box = new QVBoxLayout(this);
    box->addLayout(form);
    box->addWidget(m_connect);
    box->addWidget(m_state);
    box->addLayout(optRow);
    box->addLayout(playRow);
    box->addWidget(m_live);
    box->addWidget(m_capture);
    box->addWidget(m_estop);
    box->addWidget(m_log, 1);
}

void RobotLinkPanel::connectSignals()
{
    connect(m_refresh, &QPushButton::clicked, this, &RobotLinkPanel::refreshPorts);
    connect(m_connect, &QPushButton::clicked, this, &RobotLinkPanel::connectOrDisconnect);
    connect(m_play, &QPushButton::clicked, this, &RobotLinkPanel::play);
    connect(m_pause, &QPushButton::clicked, this, &RobotLinkPanel::pauseOrResume);
    connect(m_stop, &QPushButton::clicked, this, &RobotLinkPanel::stop);
    connect(m_estop, &QPushButton::clicked, this, &RobotLinkPanel::emergencyStop);
    connect(m_capture, &QPushButton::clicked, this, &RobotLinkPanel::capture);
    connect(m_live, &QCheckBox::toggled, this, [this](bool on) {
        if (on)
            m_link.startLive(PlayOptions{});
        else
            m_link.stopLive();
    });
    connect(&m_link, &GaitStreamer::stateChanged, this, &RobotLinkPanel::onState);
    connect(&m_link, &GaitStreamer::logLine, this, &RobotLinkPanel::append);
    connect(&m_link, &GaitStreamer::linkError, this, [this](const QString& r) { append(tr("error: %1").arg(r)); });
    connect(&m_link, &GaitStreamer::captureFailed, this,
            [this](const QString& r) { append(tr("capture failed: %1").arg(r)); });
    connect(&m_link, &GaitStreamer::captured, this, [this](const Eigen::VectorXd& q) {
        append(tr("captured the present pose"));
        Q_EMIT poseCaptured(q);
    });
    connect(&m_link, &GaitStreamer::finished, this, [this](const StreamReport& r) {
        append(tr("stream ended: %1 of %2 frames sent, %3 held, %4 slowed, %5 skipped, %6 late; p99 lateness %7 ms%8")
                   .arg(r.framesSent)
                   .arg(r.framesTotal)
                   .arg(r.framesHeld)
                   .arg(r.framesSlowed)
                   .arg(r.framesSkipped)
                   .arg(r.framesLate)
                   .arg(r.latenessP99Ms, 0, 'f', 2)
                   .arg(r.reason.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(r.reason)));
    });
}

QString RobotLinkPanel::stateText() const { return m_state->text(); }

void RobotLinkPanel::refreshPorts()
{
    const QString typed = m_port->currentText();
    m_port->clear();
    m_port->addItems(GaitStreamer::availablePorts());
    m_port->setCurrentText(typed);
}

void RobotLinkPanel::append(const QString& line)
{
    m_log->appendPlainText(
        QStringLiteral("%1  %2").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz")), line));
}

bool RobotLinkPanel::confirmClose()
{
    if (!isStreaming())
        return true;
    const auto answer = QMessageBox::question(
        this, tr("The robot is moving"),
        tr("The robot is moving. Stop it (ramp to the exit pose, torque stays on), disconnect and close?"),
        QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer == QMessageBox::Yes) {
        append(tr("closing: the normal stop first, then disconnect"));
        m_closeWindowWhenClosed = true;
        m_link.disconnectPort();
    }
    return false;
}

void RobotLinkPanel::onState(LinkState s)
{
    if (m_closeWindowWhenClosed && (s == LinkState::Closed || s == LinkState::Failed)) {
        m_closeWindowWhenClosed = false;
        if (QWidget* w = window(); w && w != this)
            QMetaObject::invokeMethod(w, &QWidget::close, Qt::QueuedConnection);
    }
    m_state->setText(tr("Link: %1").arg(linkStateName(s)));
    const bool open = s != LinkState::Closed && s != LinkState::Failed;
    const bool busy = s == LinkState::Reading || s == LinkState::RampingIn || s == LinkState::Playing ||
                      s == LinkState::Paused || s == LinkState::RampingOut || s == LinkState::Live;
    m_connect->setText(open ? tr("Disconnect") : tr("Connect"));
    m_play->setEnabled(open && !busy);
    m_pause->setEnabled(s == LinkState::Playing || s == LinkState::Paused);
    m_pause->setText(s == LinkState::Paused ? tr("Resume") : tr("Pause"));
    m_stop->setEnabled(busy);
    m_capture->setEnabled(open && !busy);
    m_live->setEnabled(open && (s == LinkState::Idle || s == LinkState::Live || s == LinkState::EmergencyStopped));
    for (QWidget* w : std::initializer_list<QWidget*>{m_port, m_baud, m_protocol, m_refresh})
        w->setEnabled(!open);
    if (s != LinkState::Live && m_live->isChecked()) {
        const QSignalBlocker block(m_live);
        m_live->setChecked(false);
    }
}

void RobotLinkPanel::connectOrDisconnect()
{
    const LinkState s = m_link.state();
    if (s != LinkState::Closed && s != LinkState::Failed) {
        if (m_link.isMoving())
            append(tr("disconnect: the normal stop first (ramp to the exit pose), then the port closes"));
        m_link.disconnectPort();
        return;
    }
    LinkSettings settings;
    settings.portName = m_port->currentText().trimmed();
    if (settings.portName.isEmpty()) {
        append(tr("no port: pick one or type its path"));
        return;
    }
    bool ok = false;
    const int baud = m_baud->currentText().toInt(&ok);
    settings.baud = ok ? baud : 0;
    settings.protocol = protocolFromName(m_protocol->currentText()).value_or(LinkProtocol::Text);
    settings.robot = m_walk->projectModel()->project().robot;
    append(tr("connecting to %1 (%2)").arg(settings.portName, m_protocol->currentText()));
    m_link.connectPort(settings);
}

void RobotLinkPanel::play()
{
    if (!m_walk->gait() || m_walk->gait()->frames.empty()) {
        append(tr("no walk to play: %1")
                   .arg(m_walk->gaitError().isEmpty() ? tr("not generated yet") : m_walk->gaitError()));
        return;
    }
    if (const QualityReport& q = m_walk->gait()->quality; !q.ok()) {
        const auto answer = QMessageBox::warning(
            this, tr("Flagged walk"),
            tr("This walk is flagged: %1 of %2 frames did not converge, %3 are unstable (the centre of mass leaves "
               "the support polygon): the robot may fall. Stream it anyway?")
                .arg(q.framesNotConverged)
                .arg(m_walk->gait()->frames.size())
                .arg(q.framesUnstable),
            QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
        if (answer != QMessageBox::Yes) {
            append(tr("not played: the walk is flagged (%1 frames not converged, %2 unstable)")
                       .arg(q.framesNotConverged)
                       .arg(q.framesUnstable));
            return;
        }
        append(tr("playing a flagged walk (confirmed)"));
    }
    PlayOptions options;
    options.speed = m_speed->value();
    options.loops = m_loops->value();
    m_link.play(trackFromGait(*m_walk->gait()), options);
}

void RobotLinkPanel::pauseOrResume()
{
    if (m_link.state() == LinkState::Paused)
        m_link.resume();
    else
        m_link.pause();
}

void RobotLinkPanel::stop() { m_link.stop(); }

void RobotLinkPanel::emergencyStop()
{
    m_link.emergencyStop();
    append(tr("EMERGENCY STOP"));
}

void RobotLinkPanel::capture() { m_link.capture(); }

void RobotLinkPanel::setLivePose(const Eigen::VectorXd& q)
{
    if (m_link.state() == LinkState::Live && q.size() > 0)
        m_link.setLivePose(q);
}

}  // namespace gs
