#include "timeline.h"

#include "plaintext.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace gs {

namespace {
constexpr int kTickBand = 9;  // px above the slider for the ticks
}

Timeline::Timeline(QWidget* parent)
    : QWidget(parent)
    , m_slider(new QSlider(Qt::Horizontal))
    , m_play(new QToolButton)
    , m_back(new QToolButton)
    , m_forward(new QToolButton)
    , m_speed(new QComboBox)
    , m_loop(new QCheckBox(tr("Loop")))
    , m_label(plainLabel())
{
    auto* row = new QHBoxLayout;
    m_back->setIcon(style()->standardIcon(QStyle::SP_MediaSeekBackward));
    m_back->setToolTip(tr("Previous frame (,)"));
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_play->setToolTip(tr("Play / pause (P)"));
    m_forward->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
    m_forward->setToolTip(tr("Next frame (.)"));
    for (const double s : {0.1, 0.25, 0.5, 1.0, 2.0, 4.0})
        m_speed->addItem(QStringLiteral("%1x").arg(s), s);
    m_speed->setCurrentIndex(3);
    m_speed->setToolTip(tr("Playback speed"));
    m_label->setMinimumWidth(60);
    m_label->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);  // shrinks to 60 px in a narrow window
    m_slider->setMinimumWidth(60);
    m_slider->setObjectName(QStringLiteral("frameSlider"));
    row->addWidget(m_back);
    row->addWidget(m_play);
    row->addWidget(m_forward);
    row->addWidget(m_slider, 1);
    row->addWidget(m_speed);
    row->addWidget(m_loop);
    row->addWidget(m_label);
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(6, kTickBand + 2, 6, 4);
    box->addLayout(row);
    connect(m_play, &QToolButton::clicked, this, &Timeline::togglePlay);
    connect(m_back, &QToolButton::clicked, this, &Timeline::stepBack);
    connect(m_forward, &QToolButton::clicked, this, &Timeline::stepForward);
    connect(m_slider, &QSlider::valueChanged, this, [this](int f) {
        updateLabel();
        update();
        Q_EMIT frameChanged(f);
    });
    connect(m_speed, &QComboBox::currentIndexChanged, this, [this] {
        if (playing()) {  // keep the frame, restart the clock at the new speed
            m_startFrame = frame();
            m_clock.restart();
        }
    });
    m_timer.setInterval(16);  // one screen frame
    connect(&m_timer, &QTimer::timeout, this, &Timeline::tick);
    setFrames(0, 100.0);
}

void Timeline::setFrames(int count, double rate)
{
    m_rate = rate > 0 ? rate : 100.0;
    const QSignalBlocker block(m_slider);
    m_slider->setRange(0, std::max(0, count - 1));
    setEnabled(count > 0);
    if (count == 0)
        pause();
    updateLabel();
    update();
}

int Timeline::frame() const { return m_slider->value(); }
void Timeline::setFrame(int f) { m_slider->setValue(f); }
double Timeline::speed() const { return m_speed->currentData().toDouble(); }

void Timeline::setSpeed(double factor)
{
    const int i = m_speed->findData(factor);
    if (i >= 0)
        m_speed->setCurrentIndex(i);
}

bool Timeline::loop() const { return m_loop->isChecked(); }
void Timeline::setLoop(bool on) { m_loop->setChecked(on); }

void Timeline::setKeyframeFrames(std::vector<int> frames)
{
    m_keyframes = std::move(frames);
    update();
}

void Timeline::setFlaggedFrames(std::vector<int> frames)
{
    m_flagged = std::move(frames);
    update();
}

void Timeline::setDepartedFrames(std::vector<int> frames)
{
    m_departed = std::move(frames);
    update();
}

void Timeline::play()
{
    if (m_slider->maximum() <= 0)
        return;
    if (frame() >= m_slider->maximum())
        setFrame(0);
    m_startFrame = frame();
    m_clock.start();
    m_timer.start();
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
}

void Timeline::pause()
{
    m_timer.stop();
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
}

void Timeline::togglePlay() { playing() ? pause() : play(); }

void Timeline::stepForward()
{
    pause();
    setFrame(frame() + 1);
}

void Timeline::stepBack()
{
    pause();
    setFrame(frame() - 1);
}

void Timeline::tick()
{
    // The frame is due at the elapsed real time times the speed: lateness never accumulates.
    const int n = m_slider->maximum() + 1;
    const double elapsed = m_clock.nsecsElapsed() * 1e-9 * speed();
    int f = m_startFrame + int(std::floor(elapsed * m_rate));
    if (f >= n) {
        if (loop()) {
            f %= n;
        } else {
            setFrame(n - 1);
            pause();
            return;
        }
    }
    setFrame(f);
}

void Timeline::updateLabel()
{
    const int n = m_slider->maximum() + 1;
    m_label->setText(isEnabled() ? tr("%1 s / %2 s  (frame %3 / %4)")
                                       .arg(frame() / m_rate, 0, 'f', 2)
                                       .arg((n - 1) / m_rate, 0, 'f', 2)
                                       .arg(frame() + 1)
                                       .arg(n)
                                 : tr("no walk"));
}

double Timeline::tickX(int f) const
{
    QStyleOptionSlider opt;
    opt.initFrom(m_slider);
    opt.minimum = m_slider->minimum();
    opt.maximum = m_slider->maximum();
    const QRect groove = m_slider->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, m_slider);
    const int handle = m_slider->style()->pixelMetric(QStyle::PM_SliderLength, &opt, m_slider);
    const double span = std::max(1, m_slider->maximum());
    return m_slider->x() + groove.x() + handle / 2.0 + (groove.width() - handle) * f / span;
}

void Timeline::paintEvent(QPaintEvent* e)
{
    QWidget::paintEvent(e);
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const double y = m_slider->y() - 2;
    p.setPen(QPen(QColor(40, 160, 90), 1));
    for (int f : m_departed)
        p.drawLine(QPointF(tickX(f), y - 6), QPointF(tickX(f), y - 3));
    p.setPen(QPen(QColor(220, 30, 30), 1));
    for (int f : m_flagged)
        p.drawLine(QPointF(tickX(f), y - 3), QPointF(tickX(f), y));
    p.setPen(Qt::NoPen);
    p.setBrush(palette().color(QPalette::Highlight));
    for (int f : m_keyframes) {  // a small diamond per keyframe
        const double x = tickX(f);
        p.drawPolygon(
            QPolygonF{QPointF(x, y - kTickBand + 1), QPointF(x + 4, y - 4), QPointF(x, y), QPointF(x - 4, y - 4)});
    }
}

void Timeline::mousePressEvent(QMouseEvent* e)
{
    const double y = m_slider->y() - 2;
    if (e->position().y() <= y + 1)
        for (size_t k = 0; k < m_keyframes.size(); ++k)
            if (std::abs(e->position().x() - tickX(m_keyframes[k])) <= 5) {
                setFrame(m_keyframes[k]);
                Q_EMIT keyframeSelected(int(k));
                return;
            }
    QWidget::mousePressEvent(e);
}

}  // namespace gs
