// SCIP 2.0 (Hokuyo "Communication Protocol Specification For SCIP2.0 Standard") codec: the 6-bit
// character encoding of 2/3/4-character values, the line checksum, MD/GD measurement commands and
// the framing of responses (echo line, status line, data lines each with a checksum, blank line).
// The reply formats and status codes implemented, with the specification sections they follow, are
// listed in hw/scip/README.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mwf::scip {

// Checksum character of a line: the sum of its bytes, lower 6 bits, plus 0x30 (SCIP 2.0 "Sum").
char Checksum(std::string_view data);

// `value` in `chars` characters of 6 bits each, most significant first, each + 0x30; nullopt when
// it does not fit (2 chars: < 4096, 3: < 262144, 4: < 16777216).
std::optional<std::string> Encode(std::uint32_t value, int chars);
// The value of 1..4 encoded characters; nullopt for a character outside 0x30..0x6f or a bad length.
std::optional<std::uint32_t> Decode(std::string_view chars);

// MD/ME (continuous) or GD/GE (single) acquisition: steps [start_step, end_step], `cluster`
// adjacent steps merged into one value (their minimum), for MD/ME every (skip + 1)-th scan,
// num_scans scans (0 = until QT). 3-character distance encoding (MD/GD; MS/GS would use 2); ME/GE
// send a 3-character distance and a 3-character intensity per cluster, interleaved.
struct MeasureCommand {
  bool continuous = false;  // MD/ME when true, GD/GE when false
  bool intensity = false;   // ME/GE (distance + intensity) when true, MD/GD when false
  int start_step = 0;
  int end_step = 1080;
  int cluster = 1;
  int skip = 0;       // MD only
  int num_scans = 0;  // MD only
  std::string tag;    // optional string echoed back (<= 16 chars)
};

// The command line including the trailing LF ("MD0000108001000;tag\n"); nullopt when a field is out
// of range for its fixed width.
std::optional<std::string> FormatCommand(const MeasureCommand& c);
// Parses a command line without its LF; nullopt with *error on a malformed one.
std::optional<MeasureCommand> ParseMeasureCommand(std::string_view line, std::string* error);

// A parsed response block: the echoed command, the 2-character status and the payload lines with
// their checksums verified and stripped.
struct Response {
  std::string echo;
  std::string status;
  std::vector<std::string> data;
};

// Parses one response (echo LF, status+sum LF, data lines+sum LF ..., LF). `block` may omit the final
// blank line. nullopt with *error naming the line and what was expected on a bad checksum or frame.
std::optional<Response> ParseResponse(std::string_view block, std::string* error);

// Frames a response: echo, status with its checksum, each data line with its checksum, blank line.
// Info lines ending in ';' ("MODL:UTM-30LX;") get the checksum of the text before the ';', as in
// VV/PP/II replies.
std::string FormatResponse(const std::string& echo, const std::string& status, const std::vector<std::string>& data);

// One measurement: sensor time stamp (ms, 24 bits) and one distance (mm) per cluster of steps; for
// ME/GE also one intensity per cluster (empty for MD/GD).
struct ScanData {
  std::uint32_t timestamp_ms = 0;
  std::vector<std::uint32_t> ranges_mm;
  std::vector<std::uint32_t> intensities;
};

// Distances of a measurement response (status "00" or "99"): first data line = 4-char time stamp, the
// rest the concatenated 3-char values (lines of at most 64 characters; a value may be split across
// two lines). An echo starting with ME or GE means distance/intensity pairs. nullopt with *error.
std::optional<ScanData> DecodeScan(const Response& r, std::string* error);
// The data lines of a measurement (time stamp line, then 64-character lines of 3-char distances, or
// of distance/intensity pairs when scan.intensities is not empty, missing intensities reading 0);
// values above 262143 are clamped.
std::vector<std::string> EncodeScan(const ScanData& scan);

// Milliseconds from sensor time stamp `from` to `to` on the 24-bit clock (wraps at 2^24).
inline std::uint32_t StampDelta(std::uint32_t from, std::uint32_t to) { return (to - from) & 0xffffffu; }

// The meaning of `status` in the reply to a command starting with `command` (e.g. "MD", "TM", "BM"),
// after the SCIP 2.0 specification; nullptr for a status the codec does not know for that command.
const char* StatusMeaning(std::string_view command, std::string_view status);

}  // namespace mwf::scip
