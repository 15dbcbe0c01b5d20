// The ROS 1 message md5sum (genmsg's algorithm): comments and blank lines dropped, constants first as
// "type name=value", then fields as "type name", where a field of a message type (or an array of one)
// is written as "<md5 of that type> name"; lines joined by '\n'; MD5 (RFC 1321) of that text.
#pragma once

#include <string>
#include <string_view>

namespace mwf::ros_msgs {

// Lower-case hex MD5 (RFC 1321) of `data`.
std::string Md5Hex(std::string_view data);

// md5sum of `type_name` ("pkg/Name") given its full definition text as stored in a bag connection
// (main text, then "MSG: pkg/Name" sections after lines of '='). Throws std::invalid_argument naming
// the type when a dependency is missing or a line does not parse.
std::string RosMd5(const std::string& type_name, const std::string& full_definition);

}  // namespace mwf::ros_msgs
