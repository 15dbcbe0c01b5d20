#include "hw/scip/scip_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace mwf::scip {

ScipTcpClient::ScipTcpClient(const std::string& host, std::uint16_t port, int timeout_ms)
    : endpoint_(host + ":" + std::to_string(port)), timeout_ms_(timeout_ms) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (::inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    throw std::runtime_error("scip: '" + host + "' is not an IPv4 address");
  }
  fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0 || ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    const std::string err = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("scip: cannot connect to " + endpoint_ + ": " + err);
  }
}

ScipTcpClient::~ScipTcpClient() {
  if (fd_ >= 0) ::close(fd_);
}

Response ScipTcpClient::ReadResponse() {
  while (buffer_.find("\n\n") == std::string::npos) {
    if (buffer_.size() > (1u << 20)) throw std::runtime_error("scip: " + endpoint_ + ": response over 1 MiB without end");
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, timeout_ms_);
    if (r == 0) throw std::runtime_error("scip: " + endpoint_ + ": no complete response within " + std::to_string(timeout_ms_) + " ms");
    char buf[4096];
    const ssize_t n = r > 0 ? ::recv(fd_, buf, sizeof(buf), 0) : -1;
    if (n <= 0) throw std::runtime_error("scip: " + endpoint_ + ": connection closed or failed");
    buffer_.append(buf, static_cast<std::size_t>(n));
  }
  const std::size_t end = buffer_.find("\n\n") + 2;
  const std::string block = buffer_.substr(0, end);
  buffer_.erase(0, end);
  std::string err;
  auto resp = ParseResponse(block, &err);
  if (!resp) throw std::runtime_error("scip: " + endpoint_ + ": " + err);
  return *resp;
}

Response ScipTcpClient::Command(const std::string& line) {
  const std::string out = line + "\n";
  if (::send(fd_, out.data(), out.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(out.size())) {
    throw std::runtime_error("scip: " + endpoint_ + ": send failed: " + std::strerror(errno));
  }
  Response r = ReadResponse();
  if (r.echo != line) throw std::runtime_error("scip: " + endpoint_ + ": echo '" + r.echo + "' for command '" + line + "'");
  return r;
}

SensorSpec ScipTcpClient::ReadSpec() {
  const Response r = Command("PP");
  if (r.status != "00") throw std::runtime_error("scip: " + endpoint_ + ": PP status " + r.status);
  SensorSpec s;
  for (const std::string& l : r.data) {
    const auto colon = l.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = l.substr(0, colon);
    const std::string value = l.substr(colon + 1, l.size() - colon - 1 - (l.back() == ';' ? 1 : 0));
    auto num = [&](int* out) {
      try {
        *out = std::stoi(value);
      } catch (const std::exception&) {
        throw std::runtime_error("scip: " + endpoint_ + ": PP " + key + " is not a number: " + value);
      }
    };
    if (key == "MODL") s.model = value;
    else if (key == "DMIN") num(&s.dmin_mm);
    else if (key == "DMAX") num(&s.dmax_mm);
    else if (key == "ARES") num(&s.ares);
    else if (key == "AMIN") num(&s.amin);
    else if (key == "AMAX") num(&s.amax);
    else if (key == "AFRT") num(&s.afrt);
    else if (key == "SCAN") num(&s.scan_rpm);
  }
  if (s.ares <= 0 || s.scan_rpm <= 0) throw std::runtime_error("scip: " + endpoint_ + ": PP gave ARES/SCAN <= 0");
  return s;
}

LaserScan ScipTcpClient::GrabScan(const MeasureCommand& cmd, double stamp_s, const SensorSpec& spec) {
  const Response bm = Command("BM");
  if (bm.status != "00" && bm.status != "02") throw std::runtime_error("scip: " + endpoint_ + ": BM status " + bm.status);
  MeasureCommand gd = cmd;
  gd.continuous = false;
  auto line = FormatCommand(gd);
  if (!line) throw std::runtime_error("scip: GD parameters out of range");
  line->pop_back();
  const Response r = Command(*line);
  std::string err;
  const auto data = DecodeScan(r, &err);
  if (!data) throw std::runtime_error("scip: " + endpoint_ + ": " + err);
  return ScanFromScip(*data, gd, stamp_s, spec);
}

}  // namespace mwf::scip
