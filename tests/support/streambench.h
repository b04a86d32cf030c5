#pragma once
// The set-up every streamer test on a real pseudo-terminal starts from (tst_streamer, tst_streamer_safety): the pty,
// a FakeServo on its master answering as the protocol's servos, and the link with a spy on its `finished`.
//     StreamBench bench(LinkProtocol::Dxl2, robot, pose);   // the servos stand at `pose` (read at connect)
//     auto& [pty, fake, link, done] = bench;
//     fake.setAnswer(...);                                  // anything the fake or the link needs before connecting
//     QVERIFY(bench.start(robot, 115200));

#include "link/gaitstreamer.h"
#include "support/fakeservo.h"
#include "support/linktest.h"
#include "support/pty.h"

#include <QSignalSpy>
#include <QTest>

#include <optional>

namespace gs::test {

class StreamBench {
public:
    /// The fake answers as `protocol`'s servos of `robot`, standing at `present` (joint angles) when given.
    StreamBench(LinkProtocol protocol, const RobotDescription& robot,
                const std::optional<Eigen::VectorXd>& present = std::nullopt)
        : fake(pty, protocol)
    {
        if (present)
            presentAt(fake, robot, protocol, *present);
    }
    /// Starts the fake and connects the link to the pty at `baud` (0: the protocol's default); true when idle.
    bool start(const RobotDescription& robot, qint32 baud = 0)
    {
        fake.start();
        return connectTo(link, pty, fake.protocol(), robot, baud);
    }

    /// Plays `track`, waits up to `timeoutMs` for the end, lets the last bytes arrive (`settleMs`), stops the fake;
    /// false when the play did not end in time.
    bool playToTheEnd(const LinkTrack& track, const PlayOptions& options = {}, int timeoutMs = 5000, int settleMs = 30)
    {
        link.play(track, options);
        const bool ended = done.wait(timeoutMs);
        QTest::qWait(settleMs);
        fake.stop();
        return ended;
    }

    Pty pty;
    FakeServo fake;
    GaitStreamer link;
    QSignalSpy done{&link, &GaitStreamer::finished};
};

}  // namespace gs::test
