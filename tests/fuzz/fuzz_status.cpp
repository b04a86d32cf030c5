// libFuzzer target: the servo status-packet parsers behind the reply splitter (Dynamixel 1.0 and 2.0, Maestro).
// The first byte picks the protocol, the second the ID asked, the third how the rest is cut into reads. Every
// reply accepted is encoded again by the protocol's own packet writer and must parse to the same reply.

#include "fuzzsupport.h"
#include "link/dynamixel1.h"
#include "link/dynamixel2.h"
#include "link/maestro.h"
#include "link/replysplitter.h"

namespace {

void same(const gs::StatusReply& a, const gs::StatusReply& b, const char* protocol)
{
    if (!b.ok() || a.id != b.id || a.servoError != b.servoError || a.parameters != b.parameters || a.value != b.value)
        gs::fuzz::finding(protocol, QStringLiteral("a re-encoded reply parses differently: %1").arg(b.error));
}

void check(gs::LinkProtocol protocol, const QByteArray& packet, int id, bool position)
{
    using gs::LinkProtocol;
    if (protocol == LinkProtocol::Dxl1) {
        const gs::StatusReply r =
            position ? gs::dxl1::parsePresentPosition(packet, id) : gs::dxl1::parseStatus(packet, id);
        if (!r.ok())
            return;
        // A 1.0 status packet is an instruction packet whose instruction byte is the error byte.
        const QByteArray again = gs::dxl1::instruction(quint8(r.id), quint8(r.servoError), r.parameters);
        same(r, position ? gs::dxl1::parsePresentPosition(again, id) : gs::dxl1::parseStatus(again, id), "dxl1");
    } else if (protocol == LinkProtocol::Dxl2) {
        const gs::StatusReply r =
            position ? gs::dxl2::parsePresentPosition(packet, id) : gs::dxl2::parseStatus(packet, id);
        if (!r.ok())
            return;
        // A 2.0 status packet: instruction 0x55, its first parameter the error byte (stuffed like any packet).
        const QByteArray again =
            gs::dxl2::instruction(quint8(r.id), gs::dxl2::kStatus, QByteArray(1, char(r.servoError)) + r.parameters);
        same(r, position ? gs::dxl2::parsePresentPosition(again, id) : gs::dxl2::parseStatus(again, id), "dxl2");
    } else {
        const gs::StatusReply r = gs::maestro::parsePosition(packet, id);
        if (!r.ok())
            return;
        QByteArray again;  // the reply is the position, low byte first
        again.append(char(r.value & 0xFF)).append(char((r.value >> 8) & 0xFF));
        same(r, gs::maestro::parsePosition(again, id), "maestro");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size < 3)
        return 0;
    const gs::LinkProtocol protocol = data[0] % 3 == 0   ? gs::LinkProtocol::Dxl1
                                      : data[0] % 3 == 1 ? gs::LinkProtocol::Dxl2
                                                         : gs::LinkProtocol::Maestro;
    const bool position = data[0] & 0x80;
    const int id = data[1];
    const size_t chunk = 1 + data[2] % 16;
    gs::ReplySplitter splitter(protocol);
    size_t fed = 0;
    qsizetype packetsBytes = 0;
    for (size_t at = 3; at < size; at += chunk) {
        const size_t n = std::min(chunk, size - at);
        splitter.feed(QByteArrayView(reinterpret_cast<const char*>(data + at), qsizetype(n)));
        fed += n;
        while (const std::optional<QByteArray> packet = splitter.next()) {
            packetsBytes += packet->size();
            check(protocol, *packet, id, position);
        }
        // Every byte fed is in a packet, dropped, or still buffered: none invented, none lost.
        if (packetsBytes + splitter.discarded() + splitter.buffered() != qsizetype(fed))
            gs::fuzz::finding("splitter", QStringLiteral("bytes in packets + dropped + buffered != bytes fed"));
    }
    return 0;
}
