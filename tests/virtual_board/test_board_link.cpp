// host/ctl's BoardLink against a scripted board on a pseudo-terminal: a good reply, a late
// reply of an earlier request skipped (another seq, or the same seq and another address), every reply with a bad CRC (a CRC error after the
// tries), no reply (no reply after the tries), an error status.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cstdlib>
#include <functional>
#include <string>
#include <thread>

#include "board_link.hpp"
#include "serial_port.hpp"
#include "topo/uart_frame.hpp"
#include "topo_veto_board_uart_proto.hpp"

namespace {

namespace proto = topo::uart_proto;
using topo::host::BoardLink;
using topo::host::LinkError;

// The master end of a pty and a thread that answers each request frame by `answer`.
class ScriptedBoard {
 public:
  using Answer = std::function<std::vector<topo::host::Frame>(const topo::host::Frame&)>;
  explicit ScriptedBoard(Answer answer) : answer_(std::move(answer)) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    ::grantpt(master_);
    ::unlockpt(master_);
    name_ = ::ptsname(master_);
    thread_ = std::thread([this] { serve(); });
  }
  ~ScriptedBoard() {
    stop_ = true;
    thread_.join();
    ::close(master_);
  }
  const std::string& name() const { return name_; }
  int requests() const { return requests_; }

 private:
  void serve() {
    topo::host::Frame f{};
    std::size_t have = 0;
    while (!stop_) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 10) <= 0 || !(p.revents & POLLIN)) continue;
      std::uint8_t b = 0;
      if (::read(master_, &b, 1) != 1) continue;
      if (have == 0 && b != proto::request::sync) continue;
      f[have++] = b;
      if (have < f.size()) continue;
      have = 0;
      ++requests_;
      for (const auto& reply : answer_(f)) ::write(master_, reply.data(), reply.size());
    }
  }
  Answer answer_;
  int master_ = -1;
  std::string name_;
  std::thread thread_;
  volatile bool stop_ = false;
  volatile int requests_ = 0;
};

topo::host::Reply reply_to(const topo::host::Frame& req, std::uint32_t data,
                           proto::Status status = proto::Status::ok) {
  topo::host::Reply r;
  r.status = static_cast<std::uint8_t>(status);
  r.seq = req[proto::request::seq_byte];
  r.addr = req[proto::request::addr_byte];
  r.data = data;
  return r;
}

TEST(BoardLink, ReadsTheReplysDataAndSkipsALateReplyOfAnotherSeq) {
  ScriptedBoard board([](const topo::host::Frame& req) {
    topo::host::Reply late = reply_to(req, 0xdead);
    late.seq = static_cast<std::uint8_t>(late.seq + 1);
    return std::vector{topo::host::encode_reply(late),
                       topo::host::encode_reply(reply_to(req, 0x12345))};
  });
  topo::host::SerialPort port(board.name(), proto::baud);
  BoardLink link(port, 200, 1);
  EXPECT_EQ(link.read(0x04), 0x12345u);
}

// A late reply with our seq to a request of another address (the first seq of a run equals
// another run's, or a frame another program wrote): skipped, not taken as ours. Its status is
// an error, so that taking it would throw.
TEST(BoardLink, SkipsALateReplyOfTheSameSeqAndAnotherAddress) {
  ScriptedBoard board([](const topo::host::Frame& req) {
    topo::host::Reply late = reply_to(req, 0xdead, proto::Status::unknown_addr);
    late.addr = static_cast<std::uint8_t>(late.addr ^ 0x12);
    return std::vector{topo::host::encode_reply(late),
                       topo::host::encode_reply(reply_to(req, 0x2a))};
  });
  topo::host::SerialPort port(board.name(), proto::baud);
  BoardLink link(port, 200, 1);
  EXPECT_EQ(link.read(0x0d), 0x2au);
}

TEST(BoardLink, ACrcErrorOnEveryTryIsACrcErrorAfterTheTries) {
  ScriptedBoard board([](const topo::host::Frame& req) {
    auto f = topo::host::encode_reply(reply_to(req, 7));
    f[proto::reply::crc_byte] ^= 0x01;
    return std::vector{f};
  });
  topo::host::SerialPort port(board.name(), proto::baud);
  BoardLink link(port, 200, 3);
  try {
    link.read(0x01);
    FAIL() << "no error";
  } catch (const LinkError& e) {
    EXPECT_EQ(e.kind(), LinkError::Kind::bad_crc);
    EXPECT_NE(std::string(e.what()).find(board.name() + ": CRC error after 3 tries"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(board.requests(), 3);
}

TEST(BoardLink, NoReplyIsNoReplyAfterTheTries) {
  ScriptedBoard board([](const topo::host::Frame&) { return std::vector<topo::host::Frame>{}; });
  topo::host::SerialPort port(board.name(), proto::baud);
  BoardLink link(port, 50, 2);
  try {
    link.write(0x01, 2);
    FAIL() << "no error";
  } catch (const LinkError& e) {
    EXPECT_EQ(e.kind(), LinkError::Kind::no_reply);
    EXPECT_NE(std::string(e.what()).find("no reply after 2 tries of 50 ms"), std::string::npos)
        << e.what();
  }
}

TEST(BoardLink, AnErrorStatusIsReportedByName) {
  ScriptedBoard board([](const topo::host::Frame& req) {
    return std::vector{topo::host::encode_reply(reply_to(req, 0, proto::Status::read_only))};
  });
  topo::host::SerialPort port(board.name(), proto::baud);
  BoardLink link(port, 200, 3);
  try {
    link.write(0x04, 0);
    FAIL() << "no error";
  } catch (const LinkError& e) {
    EXPECT_EQ(e.kind(), LinkError::Kind::board_status);
    EXPECT_NE(std::string(e.what()).find("read_only"), std::string::npos) << e.what();
  }
  EXPECT_EQ(board.requests(), 1);  // an error status is not retried
}

TEST(SerialPort, AMissingPortIsNamed) {
  try {
    topo::host::SerialPort port("/nonexistent/tty", proto::baud);
    FAIL() << "no error";
  } catch (const topo::host::PortError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/tty: no such port");
  }
}

}  // namespace
