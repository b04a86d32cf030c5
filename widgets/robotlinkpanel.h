#pragma once
// The robot panel: a serial link to the real robot (core/link/gaitstreamer.h). Port (editable: pseudo-terminals are
// not listed), baud, protocol; connect / disconnect; play / pause / stop the walk; a big emergency stop; live mode
// (the pose is sent as the user drags, rate-limited, with the same safety rules); capture the present pose; and a
// log of what was sent and of every clamp, slow-down and error. The log and the state line say what happened; the
// only dialogs are the two questions a person must answer: play a flagged walk, close while the robot moves.

#include "link/gaitstreamer.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;

namespace gs {

class WalkController;

class RobotLinkPanel : public QWidget {
    Q_OBJECT
public:
    /// The walk to play is `walk`'s; the robot whose limits bound every command is its project's.
    explicit RobotLinkPanel(WalkController* walk, QWidget* parent = nullptr);

    GaitStreamer* streamer() { return &m_link; }
    QComboBox* port() const { return m_port; }
    QComboBox* protocol() const { return m_protocol; }
    QPushButton* connectButton() const { return m_connect; }
    QPushButton* playButton() const { return m_play; }
    QPushButton* stopButton() const { return m_stop; }
    QPushButton* emergencyButton() const { return m_estop; }
    QCheckBox* liveBox() const { return m_live; }
    QPlainTextEdit* log() const { return m_log; }
    QString stateText() const;
    /// The robot is being moved (reading, ramping, playing, paused, live).
    bool isStreaming() const { return m_link.isMoving(); }
    /// For the window's close: true when nothing moves. While streaming it asks; on yes the link does the normal stop
    /// (ramp to the exit pose), disconnects, and then closes the window itself; either way false (close later).
    bool confirmClose();

public Q_SLOTS:
    void connectOrDisconnect();
    void play();
    void pauseOrResume();
    void stop();
    void emergencyStop();
    void capture();
    /// The pose to send in live mode (the view's current pose); ignored unless live.
    void setLivePose(const Eigen::VectorXd& q);

Q_SIGNALS:
    /// Capture read the robot's present pose (dof radians of the robot's model).
    void poseCaptured(const Eigen::VectorXd& q);

private:
    void configureWidgets();
    void layOutWidgets();
    void connectSignals();
    void onState(LinkState s);
    void append(const QString& line);
    void refreshPorts();

    WalkController* m_walk;
    GaitStreamer m_link;
    bool m_closeWindowWhenClosed = false;
    QComboBox *m_port, *m_baud, *m_protocol;
    QPushButton *m_connect, *m_play, *m_pause, *m_stop, *m_estop, *m_capture, *m_refresh;
    QDoubleSpinBox* m_speed;
    QSpinBox* m_loops;
    QCheckBox* m_live;
    QLabel* m_state;
    QPlainTextEdit* m_log;
};

}  // namespace gs
