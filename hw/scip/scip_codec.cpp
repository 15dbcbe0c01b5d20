// SCIP 2.0 encoding, checksums and framing (Hokuyo SCIP 2.0 specification: "Data encoding and
// decoding", "Sum", MD/GD command and response formats).
#include "hw/scip/scip_codec.hpp"

#include <charconv>

namespace mwf::scip {
namespace {

constexpr std::size_t kLineChars = 64;  // data characters per response line

std::optional<int> Digits(std::string_view s, std::size_t at, std::size_t n) {
  if (at + n > s.size()) return std::nullopt;
  int v = 0;
  auto [p, ec] = std::from_chars(s.data() + at, s.data() + at + n, v);
  if (ec != std::errc() || p != s.data() + at + n) return std::nullopt;
  return v;
}

std::string Fixed(int v, int width) {
  std::string s = std::to_string(v);
  return std::string(static_cast<std::size_t>(width) - s.size(), '0') + s;
}

}  // namespace

char Checksum(std::string_view data) {
  unsigned sum = 0;
  for (char c : data) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3f) + 0x30);
}

std::optional<std::string> Encode(std::uint32_t value, int chars) {
  if (chars < 1 || chars > 4 || value >= (1u << (6 * chars))) return std::nullopt;
  std::string s(static_cast<std::size_t>(chars), '0');
  for (int i = chars - 1; i >= 0; --i) {
    s[static_cast<std::size_t>(i)] = static_cast<char>((value & 0x3f) + 0x30);
    value >>= 6;
  }
  return s;
}

std::optional<std::uint32_t> Decode(std::string_view chars) {
  if (chars.empty() || chars.size() > 4) return std::nullopt;
  std::uint32_t v = 0;
  for (char c : chars) {
    if (c < 0x30 || c > 0x6f) return std::nullopt;
    v = (v << 6) | static_cast<std::uint32_t>(c - 0x30);
  }
  return v;
}

std::optional<std::string> FormatCommand(const MeasureCommand& c) {
  auto in = [](int v, int lo, int hi) { return v >= lo && v <= hi; };
  if (!in(c.start_step, 0, 9999) || !in(c.end_step, c.start_step, 9999) || !in(c.cluster, 0, 99) ||
      c.tag.size() > 16 || c.tag.find('\n') != std::string::npos) {
    return std::nullopt;
  }
  std::string s = std::string(1, c.continuous ? 'M' : 'G') + (c.intensity ? 'E' : 'D');
  s += Fixed(c.start_step, 4) + Fixed(c.end_step, 4) + Fixed(c.cluster, 2);
  if (c.continuous) {
    if (!in(c.skip, 0, 9) || !in(c.num_scans, 0, 99)) return std::nullopt;
    s += Fixed(c.skip, 1) + Fixed(c.num_scans, 2);
  }
  if (!c.tag.empty()) s += ";" + c.tag;
  return s + "\n";
}

std::optional<MeasureCommand> ParseMeasureCommand(std::string_view line, std::string* error) {
  MeasureCommand c;
  std::string_view body = line;
  if (const auto semi = line.find(';'); semi != std::string_view::npos) {
    c.tag = std::string(line.substr(semi + 1));
    body = line.substr(0, semi);
    if (c.tag.size() > 16) {
      *error = "command string longer than 16 characters";
      return std::nullopt;
    }
  }
  const std::string_view code = body.substr(0, 2);
  if (body.size() < 2 || (code != "MD" && code != "GD" && code != "ME" && code != "GE")) {
    *error = "expected an MD, GD, ME or GE command";
    return std::nullopt;
  }
  c.continuous = body[0] == 'M';
  c.intensity = body[1] == 'E';
  const std::size_t want = c.continuous ? 15 : 12;
  if (body.size() != want) {
    *error = std::string(body.substr(0, 2)) + " needs " + std::to_string(want) + " characters before ';', got " +
             std::to_string(body.size());
    return std::nullopt;
  }
  auto s = Digits(body, 2, 4), e = Digits(body, 6, 4), cl = Digits(body, 10, 2);
  if (!s || !e || !cl || *e < *s) {
    *error = "expected start step, end step >= start, cluster count as decimal digits";
    return std::nullopt;
  }
  c.start_step = *s;
  c.end_step = *e;
  c.cluster = *cl;
  if (c.continuous) {
    auto sk = Digits(body, 12, 1), n = Digits(body, 13, 2);
    if (!sk || !n) {
      *error = "expected scan interval (1 digit) and number of scans (2 digits)";
      return std::nullopt;
    }
    c.skip = *sk;
    c.num_scans = *n;
  }
  return c;
}

std::optional<Response> ParseResponse(std::string_view block, std::string* error) {
  std::vector<std::string_view> lines;
  std::size_t pos = 0;
  while (pos < block.size()) {
    const std::size_t end = block.find('\n', pos);
    if (end == std::string_view::npos) {
      *error = "response line " + std::to_string(lines.size() + 1) + " lacks its LF";
      return std::nullopt;
    }
    const std::string_view l = block.substr(pos, end - pos);
    pos = end + 1;
    if (l.empty()) break;  // the blank line ends the response
    lines.push_back(l);
  }
  if (lines.size() < 2) {
    *error = "expected an echo line and a status line";
    return std::nullopt;
  }
  Response r;
  r.echo = std::string(lines[0]);
  // Status: 2 characters and their checksum (some SCIP 1 style replies omit it: accept 2 bare chars).
  const std::string_view st = lines[1];
  if (st.size() == 3) {
    if (Checksum(st.substr(0, 2)) != st[2]) {
      *error = "status line '" + std::string(st) + "': checksum mismatch";
      return std::nullopt;
    }
  } else if (st.size() != 2) {
    *error = "status line '" + std::string(st) + "': expected 2 status characters and a checksum";
    return std::nullopt;
  }
  r.status = std::string(st.substr(0, 2));
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const std::string_view l = lines[i];
    // Info lines of VV/PP/II ("MODL:UTM-30LX;" + sum) checksum the text before the ';'.
    const bool info = l.size() >= 3 && l[l.size() - 2] == ';' && Checksum(l.substr(0, l.size() - 2)) == l.back();
    if (l.size() < 2 || (!info && Checksum(l.substr(0, l.size() - 1)) != l.back())) {
      *error = "data line " + std::to_string(i + 1) + ": checksum mismatch or empty line";
      return std::nullopt;
    }
    r.data.emplace_back(l.substr(0, l.size() - 1));
  }
  return r;
}

std::string FormatResponse(const std::string& echo, const std::string& status, const std::vector<std::string>& data) {
  std::string out = echo + "\n" + status + Checksum(status) + "\n";
  for (const std::string& d : data) {
    const bool info = d.size() >= 2 && d.back() == ';' && d.find(':') != std::string::npos;
    out += d + Checksum(info ? std::string_view(d).substr(0, d.size() - 1) : std::string_view(d)) + "\n";
  }
  return out + "\n";
}

std::optional<ScanData> DecodeScan(const Response& r, std::string* error) {
  if (r.status != "00" && r.status != "99") {
    *error = "measurement status '" + r.status + "' (expected 00 or 99)";
    return std::nullopt;
  }
  if (r.data.empty() || r.data[0].size() != 4) {
    *error = "expected a 4-character time stamp line";
    return std::nullopt;
  }
  ScanData s;
  const auto stamp = Decode(r.data[0]);
  if (!stamp) {
    *error = "time stamp '" + r.data[0] + "' has characters outside the SCIP code range";
    return std::nullopt;
  }
  s.timestamp_ms = *stamp;
  std::string joined;
  for (std::size_t i = 1; i < r.data.size(); ++i) {
    if (r.data[i].size() > kLineChars) {
      *error = "data line " + std::to_string(i + 3) + " longer than 64 characters";
      return std::nullopt;
    }
    joined += r.data[i];
  }
  const bool with_intensity = r.echo.rfind("ME", 0) == 0 || r.echo.rfind("GE", 0) == 0;
  const std::size_t unit = with_intensity ? 6 : 3;
  if (joined.size() % unit != 0) {
    *error = std::to_string(joined.size()) + " data characters, not a multiple of " + std::to_string(unit);
    return std::nullopt;
  }
  for (std::size_t i = 0; i < joined.size(); i += 3) {
    const auto v = Decode(std::string_view(joined).substr(i, 3));
    if (!v) {
      *error = "value " + std::to_string(i / 3) + " has characters outside the SCIP code range";
      return std::nullopt;
    }
    const bool is_intensity = with_intensity && (i / 3) % 2 == 1;
    (is_intensity ? s.intensities : s.ranges_mm).push_back(*v);
  }
  return s;
}

std::vector<std::string> EncodeScan(const ScanData& scan) {
  std::vector<std::string> lines{*Encode(scan.timestamp_ms & 0xffffffu, 4)};
  std::string all;
  auto put = [&all](std::uint32_t v) { all += *Encode(v > 262143u ? 262143u : v, 3); };
  const bool with_intensity = !scan.intensities.empty();
  for (std::size_t i = 0; i < scan.ranges_mm.size(); ++i) {
    put(scan.ranges_mm[i]);
    if (with_intensity) put(i < scan.intensities.size() ? scan.intensities[i] : 0u);
  }
  for (std::size_t i = 0; i < all.size(); i += kLineChars) lines.push_back(all.substr(i, kLineChars));
  return lines;
}

const char* StatusMeaning(std::string_view command, std::string_view status) {
  const std::string_view c = command.substr(0, 2);
  if (status == "00") return "command received without error";
  if (c == "MD" || c == "MS" || c == "ME" || c == "GD" || c == "GS" || c == "GE") {
    if (status == "99" && c[0] == 'M') return "measurement data follow";
    if (status == "01") return "starting step has a non-numeric value";
    if (status == "02") return "end step has a non-numeric value";
    if (status == "03") return "cluster count has a non-numeric value";
    if (status == "04") return "end step is out of range";
    if (status == "05") return "end step is smaller than starting step";
    if (c[0] == 'M' && status == "06") return "scan interval has a non-numeric value";
    if (c[0] == 'M' && status == "07") return "number of scans has a non-numeric value";
    if (c[0] == 'G' && status == "10") return "laser is off (send BM first)";
    if (status == "98") return "resumption of process after confirming normal laser operation";
    if (status.size() == 2 && status >= "21" && status <= "49") return "processing stopped to verify an error";
    if (status.size() == 2 && status >= "50" && status <= "97") return "hardware trouble";
  }
  if (c == "BM" && status == "01") return "unable to control the laser";
  if (c == "BM" && status == "02") return "laser is already on";
  if (c == "TM") {
    if (status == "01") return "invalid control code";
    if (status == "02") return "adjust mode on requested while already on";
    if (status == "03") return "adjust mode off requested while already off";
    if (status == "04") return "adjust mode is off when the time was requested";
  }
  if (status == "0C") return "abnormal command length or parameter";
  if (status == "0E") return "undefined command";
  return nullptr;
}

}  // namespace mwf::scip
