// SCIP 2.0 emulator (command set and reply formats after the Hokuyo SCIP 2.0 specification).
#include "hw/scip/scip_emulator.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace mwf::scip {
namespace {

// 6 upper-case hex digits (II TIME).
std::string Hex6(std::uint32_t v) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string s(6, '0');
  for (int i = 5; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = kDigits[v & 0xfu];
  return s;
}

bool SendAll(int fd, const std::string& s) {
  std::size_t sent = 0;
  while (sent < s.size()) {
    const ssize_t n = ::send(fd, s.data() + sent, s.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

// MD, ME, GD or GE.
bool IsMeasureCode(const std::string& line) {
  return line.size() >= 2 && (line[0] == 'M' || line[0] == 'G') && (line[1] == 'D' || line[1] == 'E');
}

// The SCIP 2.0 status of an MD/ME/GD/GE command line (without LF) whose first two characters are
// the command code: the first field that is not numeric (01 start, 02 end, 03 cluster, 06 interval,
// 07 number of scans), 0C for a wrong length, 04 for an end step out of [amin, amax], 05 for end < start.
std::string MeasureStatus(const std::string& line, const SensorSpec& spec) {
  const std::string body = line.substr(0, line.find(';'));
  const bool continuous = body[0] == 'M';
  if (body.size() != (continuous ? 15u : 12u) || line.size() - body.size() > 17) return "0C";
  auto numeric = [&body](std::size_t at, std::size_t n) {
    for (std::size_t i = at; i < at + n; ++i) {
      if (body[i] < '0' || body[i] > '9') return false;
    }
    return true;
  };
  if (!numeric(2, 4)) return "01";
  if (!numeric(6, 4)) return "02";
  if (!numeric(10, 2)) return "03";
  if (continuous && !numeric(12, 1)) return "06";
  if (continuous && !numeric(13, 2)) return "07";
  const int start = std::stoi(body.substr(2, 4)), end = std::stoi(body.substr(6, 4));
  if (end > spec.amax || start < spec.amin || start > spec.amax) return "04";
  if (end < start) return "05";
  return "00";
}

}  // namespace

ScipEmulator::ScipEmulator(ScanSource source, SensorSpec spec) : source_(std::move(source)), spec_(std::move(spec)) {}

ScipEmulator::~ScipEmulator() { Stop(); }

std::uint32_t ScipEmulator::TimeStampLocked() const {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - epoch_).count();
  return (time_offset_ms_ + static_cast<std::uint32_t>(ms)) & 0xffffffu;
}

std::uint32_t ScipEmulator::TimeStamp() {
  std::lock_guard<std::mutex> lock(mutex_);
  return TimeStampLocked();
}

void ScipEmulator::SetTimeStamp(std::uint32_t ms) {
  std::lock_guard<std::mutex> lock(mutex_);
  epoch_ = std::chrono::steady_clock::now();
  time_offset_ms_ = ms & 0xffffffu;
}

std::string ScipEmulator::MeasurementReply(const MeasureCommand& cmd, const std::string& echo, const std::string& status) {
  const LaserScan scan = source_();
  return FormatResponse(echo, status, EncodeScan(ScipFromScan(scan, cmd, TimeStampLocked(), spec_)));
}

std::string ScipEmulator::Respond(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string cmd = line.substr(0, line.find(';'));
  if (cmd == "VV") {
    return FormatResponse(line, "00", {"VEND:mwf emulator;", "PROD:SOKUIKI Sensor " + spec_.model + ";",
                                       "FIRM:1.0.0(25/Dec./2026) mwf emulator;", "PROT:SCIP 2.0;", "SERI:H0000000;"});
  }
  if (cmd == "PP") {
    return FormatResponse(line, "00",
                          {"MODL:" + spec_.model + ";", "DMIN:" + std::to_string(spec_.dmin_mm) + ";",
                           "DMAX:" + std::to_string(spec_.dmax_mm) + ";", "ARES:" + std::to_string(spec_.ares) + ";",
                           "AMIN:" + std::to_string(spec_.amin) + ";", "AMAX:" + std::to_string(spec_.amax) + ";",
                           "AFRT:" + std::to_string(spec_.afrt) + ";", "SCAN:" + std::to_string(spec_.scan_rpm) + ";"});
  }
  if (cmd == "II") {
    return FormatResponse(line, "00",
                          {"MODL:" + spec_.model + ";", std::string("LASR:") + (laser_on_ ? "ON" : "OFF") + ";",
                           "SCSP:" + std::to_string(spec_.scan_rpm) + ";", "MESM:Measuring by Sensitive Mode;",
                           "SBPS:Ethernet 100 [Mbps];", "TIME:" + Hex6(TimeStampLocked()) + ";", "STAT:Stable 000 no error.;"});
  }
  if (cmd.size() == 3 && cmd.rfind("TM", 0) == 0) {
    // TM0 adjust mode on (laser off), TM1 time request (in adjust mode only), TM2 adjust mode off.
    if (cmd[2] == '0') {
      if (adjust_mode_) return FormatResponse(line, "02", {});
      adjust_mode_ = true;
      laser_on_ = false;
      return FormatResponse(line, "00", {});
    }
    if (cmd[2] == '1') {
      if (!adjust_mode_) return FormatResponse(line, "04", {});
      return FormatResponse(line, "00", {*Encode(TimeStampLocked(), 4)});
    }
    if (cmd[2] == '2') {
      if (!adjust_mode_) return FormatResponse(line, "03", {});
      adjust_mode_ = false;
      return FormatResponse(line, "00", {});
    }
    return FormatResponse(line, "01", {});
  }
  if (cmd == "BM") {
    const bool was_on = laser_on_;
    laser_on_ = true;
    return FormatResponse(line, was_on ? "02" : "00", {});
  }
  if (cmd == "QT" || cmd == "RS" || cmd == "SCIP2.0") {
    laser_on_ = false;
    if (cmd == "RS") adjust_mode_ = false;
    return FormatResponse(line, "00", {});
  }
  if (IsMeasureCode(cmd)) {
    const std::string status = MeasureStatus(line, spec_);
    std::string error;
    const auto m = status == "00" ? ParseMeasureCommand(line, &error) : std::nullopt;
    if (!m) return FormatResponse(line, status == "00" ? "0C" : status, {});
    if (!m->continuous) {
      if (!laser_on_) return FormatResponse(line, "10", {});  // GD needs BM first (laser off)
      return MeasurementReply(*m, line, "00");
    }
    laser_on_ = true;
    std::string out = FormatResponse(line, "00", {});
    for (int left = m->num_scans - 1; left >= 0; --left) {
      MeasureCommand echo_cmd = *m;
      echo_cmd.num_scans = left;
      std::string echo = *FormatCommand(echo_cmd);
      echo.pop_back();  // the LF
      out += MeasurementReply(*m, echo, "99");
    }
    return out;
  }
  return FormatResponse(line, "0E", {});  // unknown command
}

void ScipEmulator::Start(std::uint16_t port) {
  if (thread_.joinable()) return;
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("scip emulator: socket: ") + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || ::listen(listen_fd_, 1) != 0) {
    const std::string err = std::strerror(errno);
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw std::runtime_error("scip emulator: cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + err);
  }
  socklen_t len = sizeof(addr);
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  stop_ = false;
  thread_ = std::thread([this] { Serve(); });
}

void ScipEmulator::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  listen_fd_ = -1;
}

void ScipEmulator::Serve() {
  while (!stop_) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const int fd = ::accept(listen_fd_, nullptr, nullptr);
    if (fd < 0) continue;
    ServeClient(fd);
    ::close(fd);
  }
}

void ScipEmulator::ServeClient(int fd) {
  std::string buffer;
  bool streaming = false;
  MeasureCommand stream_cmd;
  std::string stream_line;
  auto next = std::chrono::steady_clock::now();
  const auto period = std::chrono::microseconds(60000000 / spec_.scan_rpm);
  while (!stop_) {
    pollfd p{fd, POLLIN, 0};
    const int wait_ms = streaming ? 1 : 50;
    const int r = ::poll(&p, 1, wait_ms);
    if (r < 0) return;
    if (r > 0) {
      char chunk[512];
      const ssize_t n = ::recv(fd, chunk, sizeof(chunk), 0);
      if (n <= 0) return;  // client gone
      buffer.append(chunk, static_cast<std::size_t>(n));
      if (buffer.size() > 4096) return;  // no LF in 4 KiB: not a SCIP client
      std::size_t lf = 0;
      while ((lf = buffer.find('\n')) != std::string::npos) {
        std::string line = buffer.substr(0, lf);
        buffer.erase(0, lf + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        std::string error;
        const bool continuous = IsMeasureCode(line) && line[0] == 'M' && MeasureStatus(line, spec_) == "00";
        const auto m = continuous ? ParseMeasureCommand(line, &error) : std::nullopt;
        if (m && m->num_scans == 0) {
          // Endless MD: acknowledge, then stream at the scan period until QT.
          if (!SendAll(fd, Respond(line))) return;
          streaming = true;
          stream_cmd = *m;
          stream_line = line;
          next = std::chrono::steady_clock::now();
          continue;
        }
        if (line.rfind("QT", 0) == 0) streaming = false;
        if (!SendAll(fd, Respond(line))) return;
      }
    }
    if (streaming && std::chrono::steady_clock::now() >= next) {
      std::string reply;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        reply = MeasurementReply(stream_cmd, stream_line, "99");
      }
      if (!SendAll(fd, reply)) return;
      next += period * (stream_cmd.skip + 1);  // every (interval + 1)-th scan
    }
  }
}

}  // namespace mwf::scip
