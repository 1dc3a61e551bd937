#include "board_link.hpp"

#include <unistd.h>

#include <array>
#include <optional>
#include <sstream>

#include "topo/uart_frame.hpp"
#include "topo_veto_board_uart_proto.hpp"

namespace topo::host {

namespace proto = topo::uart_proto;

namespace {

std::string hex2(unsigned v) {
  std::ostringstream o;
  o << "0x" << std::hex << v;
  return o.str();
}

}  // namespace

BoardLink::BoardLink(SerialPort& port, int timeout_ms, int tries)
    : port_(port),
      timeout_ms_(timeout_ms),
      tries_(tries < 1 ? 1 : tries),
      // Not 0 every run: a late reply to another run's request is less likely to pass for ours.
      seq_(static_cast<std::uint8_t>(::getpid())) {}

std::uint32_t BoardLink::read(std::uint32_t addr) {
  return transact(static_cast<std::uint8_t>(proto::Cmd::read), addr, 0);
}

std::uint32_t BoardLink::write(std::uint32_t addr, std::uint32_t data) {
  return transact(static_cast<std::uint8_t>(proto::Cmd::write), addr, data);
}

std::uint32_t BoardLink::transact(std::uint8_t cmd, std::uint32_t addr, std::uint32_t data) {
  LinkError::Kind last = LinkError::Kind::no_reply;
  for (int attempt = 0; attempt < tries_; ++attempt) {
    const std::uint8_t seq = seq_++;
    const Frame req = encode_request(cmd, seq, static_cast<std::uint8_t>(addr), data);
    port_.discard_input();  // a late reply of an earlier try is not this one's
    port_.write_all(req.data(), req.size());

    // The reply: skip anything before its sync, then the rest of the frame; a whole frame of
    // another seq or address is a late reply to an earlier request (of this run, of another
    // run, or of a frame another program wrote to the line): skipped. The seq alone does not
    // pair: every run starts from its own, and 1 run in 256 starts where another left off.
    Frame rep{};
    std::optional<Reply> reply;
    bool got = false;
    bool crc_error = false;
    for (;;) {
      bool synced = false;
      while (!synced) {
        if (port_.read(rep.data(), 1, timeout_ms_) != 1) break;
        synced = rep[0] == proto::reply::sync;
      }
      if (!synced || port_.read(rep.data() + 1, rep.size() - 1, timeout_ms_) != rep.size() - 1)
        break;
      reply = decode_reply(rep);
      if (!reply) {
        crc_error = true;
        break;
      }
      if (reply->seq == seq && reply->addr == static_cast<std::uint8_t>(addr)) {
        got = true;
        break;
      }
    }
    if (!got) {
      last = crc_error ? LinkError::Kind::bad_crc : LinkError::Kind::no_reply;
      continue;
    }
    const std::uint8_t status = reply->status;
    if (status == static_cast<std::uint8_t>(proto::Status::bad_crc)) {
      last = LinkError::Kind::bad_crc;  // the request was damaged on the way: send it again
      continue;
    }
    if (!reply->ok())
      throw LinkError(LinkError::Kind::board_status,
                      port_.path() + ": the board answered " + status_text(status) + " to " +
                          (proto::cmd_name(cmd) ? proto::cmd_name(cmd) : "?") + " of address " +
                          hex2(addr));
    return reply->data;
  }
  const std::string tries = std::to_string(tries_) + (tries_ == 1 ? " try" : " tries");
  if (last == LinkError::Kind::bad_crc)
    throw LinkError(last, port_.path() + ": CRC error after " + tries + " (address " +
                              hex2(addr) + ")");
  throw LinkError(last, port_.path() + ": no reply after " + tries + " of " +
                            std::to_string(timeout_ms_) + " ms (address " + hex2(addr) + ")");
}

}  // namespace topo::host
