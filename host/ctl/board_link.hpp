// Register reads and writes over the UART protocol (docs/slow-control.md): one request frame,
// one reply, paired by seq and address, checked by CRC; retried on no reply or a bad CRC. The frame layout,
// the commands, the status codes and the CRC come from the generated protocol header.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "serial_port.hpp"

namespace topo::host {

// No good reply after every try; kind says why (the last try's reason).
class LinkError : public std::runtime_error {
 public:
  enum class Kind { no_reply, bad_crc, board_status };
  LinkError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

class BoardLink {
 public:
  // timeout_ms: the longest wait for a reply byte; tries: attempts per request (>= 1).
  BoardLink(SerialPort& port, int timeout_ms, int tries);
  std::uint32_t read(std::uint32_t addr);
  // Returns the value the board reports written.
  std::uint32_t write(std::uint32_t addr, std::uint32_t data);

 private:
  std::uint32_t transact(std::uint8_t cmd, std::uint32_t addr, std::uint32_t data);
  SerialPort& port_;
  int timeout_ms_;
  int tries_;
  std::uint8_t seq_ = 0;
};

}  // namespace topo::host
